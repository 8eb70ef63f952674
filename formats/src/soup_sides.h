#pragma once
// Private to formats/src/soup_*.cpp: the sides of a triangle soup grouped by undirected edge,
// and the corner classes they induce (the fans around each vertex), all before OpenMesh sees
// the triangles.

#include <cstdint>
#include <vector>

#include "lq/util/union_find.h"
#include "soup_steps.h"

namespace lq::formats::soup {

//! One record per face side; sorting by key groups the faces of each undirected edge.
struct Side {
  std::uint64_t key;
  int tri;
  int k;  //!< side k runs from corner k to corner k+1
  bool operator<(const Side& o) const {
    return key != o.key ? key < o.key : tri != o.tri ? tri < o.tri : k < o.k;
  }
};

//! The sides of T sorted by (key, tri, k).
std::vector<Side> sorted_sides(const std::vector<Tri>& T, std::size_t n_vertices);

//! Calls f(begin, end) for each group [begin, end) of sides sharing an edge.
template <class F>
void for_each_edge(const std::vector<Side>& s, F f) {
  for (std::size_t i = 0; i < s.size();) {
    std::size_t j = i + 1;
    while (j < s.size() && s[j].key == s[i].key) ++j;
    f(i, j);
    i = j;
  }
}

//! Corner classes: corners 3t+k of the faces around a vertex, joined across edges with exactly
//! two faces; each class's root is its smallest corner. More than one class at a vertex = more
//! than one fan = a non-manifold vertex.
UnionFind corner_classes(const std::vector<Tri>& T, const std::vector<Side>& s);

}  // namespace lq::formats::soup
