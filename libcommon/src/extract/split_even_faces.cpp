#include "lq/extract/split_even_faces.h"

#include <algorithm>
#include <array>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace lq {
namespace {

using Edge = std::pair<int, int>;

// Cost of a (partial) split, compared lexicographically: folded quad corners first, then chords.
struct Cost {
  int concave = 0;
  double chords = 0.0;
  bool operator<(const Cost& o) const { return concave != o.concave ? concave < o.concave : chords < o.chords; }
  Cost operator+(const Cost& o) const { return {concave + o.concave, chords + o.chords}; }
};

// Splits one polygon (corners in order, positions p) into quads by dynamic programming over its
// sub-polygons: the sub-polygon i..j (closed by the segment j-i) is one quad i a b j plus the
// sub-polygons i..a, a..b and b..j, each an edge or itself split.
class PolygonSplit {
 public:
  PolygonSplit(const std::vector<Eigen::Vector3d>& p, const std::vector<int>& ids, const std::set<Edge>& edges)
      : p_(p), ids_(ids), edges_(edges), n_(int(p.size())), best_(size_t(n_ * n_)), arg_(size_t(n_ * n_), {-1, -1}),
        known_(size_t(n_ * n_), 0) {
    for (int i = 0; i < n_; ++i) normal_ += p_[i].cross(p_[(i + 1) % n_]);
  }

  //! The quads (corner indices into the polygon), empty if no split avoids the existing edges.
  std::vector<std::array<int, 4>> quads() {
    if (!solve(0, n_ - 1)) return {};
    std::vector<std::array<int, 4>> out;
    collect(0, n_ - 1, out);
    return out;
  }

  std::vector<Edge> chords(const std::vector<std::array<int, 4>>& quads) const {
    std::vector<Edge> c;
    for (const auto& q : quads)
      for (int k = 0; k < 4; ++k)
        if (is_chord(q[k], q[(k + 1) % 4])) c.push_back(std::minmax(ids_[q[k]], ids_[q[(k + 1) % 4]]));
    return c;
  }

 private:
  const std::vector<Eigen::Vector3d>& p_;
  const std::vector<int>& ids_;
  const std::set<Edge>& edges_;
  int n_;
  Eigen::Vector3d normal_ = Eigen::Vector3d::Zero();
  std::vector<Cost> best_;
  std::vector<std::pair<int, int>> arg_;
  std::vector<char> known_;  // 0 unknown, 1 solvable, 2 not solvable

  bool is_chord(int i, int j) const {
    if (i > j) std::swap(i, j);
    return j != i + 1 && !(i == 0 && j == n_ - 1);
  }
  // Cost of segment i-j as a side of a quad; false if it is a chord that duplicates an edge.
  bool segment(int i, int j, Cost& c) const {
    if (!is_chord(i, j)) return true;
    if (edges_.count(std::minmax(ids_[i], ids_[j]))) return false;
    c.chords += (p_[i] - p_[j]).squaredNorm();
    return true;
  }
  int concave_corners(const std::array<int, 4>& q) const {
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& c = p_[q[k]];
      if ((p_[q[(k + 1) % 4]] - c).cross(p_[q[(k + 3) % 4]] - c).dot(normal_) <= 0) ++n;
    }
    return n;
  }

  bool solve(int i, int j) {
    if (j == i + 1) return true;
    const size_t key = size_t(i * n_ + j);
    if (known_[key]) return known_[key] == 1;
    known_[key] = 2;
    for (int a = i + 1; a < j; a += 2)
      for (int b = a + 1; b < j; b += 2) {
        Cost c;
        c.concave = concave_corners({i, a, b, j});
        if (!segment(i, a, c) || !segment(a, b, c) || !segment(b, j, c)) continue;
        if (!solve(i, a) || !solve(a, b) || !solve(b, j)) continue;
        c = c + sub(i, a) + sub(a, b) + sub(b, j);
        if (known_[key] == 2 || c < best_[key]) best_[key] = c, arg_[key] = {a, b}, known_[key] = 1;
      }
    return known_[key] == 1;
  }
  Cost sub(int i, int j) const { return j == i + 1 ? Cost{} : best_[size_t(i * n_ + j)]; }

  void collect(int i, int j, std::vector<std::array<int, 4>>& out) const {
    if (j == i + 1) return;
    const auto [a, b] = arg_[size_t(i * n_ + j)];
    out.push_back({i, a, b, j});
    collect(i, a, out);
    collect(a, b, out);
    collect(b, j, out);
  }
};

bool repeats_a_vertex(std::vector<int> f) {
  std::sort(f.begin(), f.end());
  return std::adjacent_find(f.begin(), f.end()) != f.end();
}

}  // namespace

int split_even_faces(QuadMesh& mesh, int max_corners) {
  std::set<Edge> edges;
  for (const auto& f : mesh.faces)
    for (size_t i = 0; i < f.size(); ++i) edges.insert(std::minmax(f[i], f[(i + 1) % f.size()]));
  int split = 0;
  const size_t nf = mesh.faces.size();
  for (size_t fi = 0; fi < nf; ++fi) {
    const std::vector<int> f = mesh.faces[fi];
    const int n = int(f.size());
    if (n < 6 || n % 2 != 0 || n > max_corners || repeats_a_vertex(f)) continue;
    std::vector<Eigen::Vector3d> p;
    for (int v : f) p.push_back(mesh.vertices.row(v).transpose());
    PolygonSplit ps(p, f, edges);
    const auto quads = ps.quads();
    if (quads.empty()) continue;
    for (const Edge& c : ps.chords(quads)) edges.insert(c);
    for (size_t q = 0; q < quads.size(); ++q) {
      std::vector<int> face{f[quads[q][0]], f[quads[q][1]], f[quads[q][2]], f[quads[q][3]]};
      if (q == 0) mesh.faces[fi] = std::move(face);
      else mesh.faces.push_back(std::move(face));
    }
    ++split;
  }
  return split;
}

}  // namespace lq
