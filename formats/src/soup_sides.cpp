// The edge grouping and corner classes of soup_sides.h.
#include "soup_sides.h"

#include <algorithm>
#include <utility>

namespace lq::formats::soup {

// Counting sort by the smaller vertex, then a short insertion sort per bucket (a vertex has a
// handful of edges to larger vertices): linear time, where std::sort dominated the profile.
std::vector<Side> sorted_sides(const std::vector<Tri>& T, std::size_t n_vertices) {
  std::vector<std::size_t> start(n_vertices + 1, 0);
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  for (std::size_t v = 0; v < n_vertices; ++v) start[v + 1] += start[v];
  std::vector<Side> s(3 * T.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = static_cast<std::uint32_t>(T[t][k]),
                          b = static_cast<std::uint32_t>(T[t][(k + 1) % 3]);
      s[fill[std::min(a, b)]++] = {std::min(a, b) << 32 | std::max(a, b), static_cast<int>(t), k};
    }
  for (std::size_t v = 0; v < n_vertices; ++v)
    for (std::size_t i = start[v] + 1; i < start[v + 1]; ++i)
      for (std::size_t j = i; j > start[v] && s[j] < s[j - 1]; --j) std::swap(s[j], s[j - 1]);
  return s;
}

UnionFind corner_classes(const std::vector<Tri>& T, const std::vector<Side>& s) {
  UnionFind uf(3 * T.size());
  auto corner_at = [&](int t, int vertex) {
    for (int k = 0; k < 3; ++k)
      if (T[t][k] == vertex) return 3 * t + k;
    return -1;
  };
  for_each_edge(s, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    const int t0 = s[i].tri, t1 = s[i + 1].tri;
    for (int e = 0; e < 2; ++e) {
      const int vertex = T[t0][(s[i].k + e) % 3];
      uf.unite_keep_smallest(corner_at(t0, vertex), corner_at(t1, vertex));
    }
  });
  return uf;
}

}  // namespace lq::formats::soup
