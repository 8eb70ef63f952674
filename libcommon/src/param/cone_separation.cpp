#include "lq/param/cone_separation.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace lq {
namespace {

bool same_point(double ua, double va, double ub, double vb) {
  return std::abs(ua - ub) < 0.5 && std::abs(va - vb) < 0.5;
}

//! Faces around each copy (the cut mesh's vertex-face incidence).
std::vector<std::vector<int>> faces_of_copies(const CutMesh& cut) {
  std::vector<std::vector<int>> faces(cut.copies());
  for (size_t k = 0; k < cut.corner_copy.size(); ++k) faces[cut.corner_copy[k]].push_back(int(k / 3));
  return faces;
}

}  // namespace

std::vector<std::pair<int, int>> nearby_cone_copies(const TriMesh& mesh, const CutMesh& cut,
                                                    const std::vector<char>& singular,
                                                    const Eigen::VectorXd& target_length,
                                                    double radius_in_s) {
  const std::vector<std::vector<int>> faces = faces_of_copies(cut);
  std::set<std::pair<int, int>> pairs;
  std::vector<int> seen_face(mesh.n_faces(), -1), frontier;
  int stamp = 0;
  for (int c = 0; c < cut.copies(); ++c) {
    const int v = cut.copy_vertex[c];
    if (!singular[v]) continue;
    double S = 0;
    for (auto f : mesh.vf_range(VertexHandle(v))) S = std::max(S, target_length[f.idx()]);
    const double r2 = std::pow(radius_in_s * S, 2);
    const Eigen::Vector3d p = to_eigen(mesh.point(VertexHandle(v)));
    auto inside = [&](int copy) { return (to_eigen(mesh.point(VertexHandle(cut.copy_vertex[copy]))) - p).squaredNorm() < r2; };
    // Breadth-first over the faces of the cut mesh (faces sharing a copy), staying in the ball.
    ++stamp;
    frontier.clear();
    for (int f : faces[c]) {
      seen_face[f] = stamp;
      frontier.push_back(f);
    }
    while (!frontier.empty()) {
      const int f = frontier.back();
      frontier.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int d = cut.corner_copy[3 * f + k];
        if (!inside(d)) continue;
        const int w = cut.copy_vertex[d];
        if (singular[w] && w != v) pairs.emplace(std::min(c, d), std::max(c, d));
        for (int g : faces[d])
          if (seen_face[g] != stamp) {
            seen_face[g] = stamp;
            frontier.push_back(g);
          }
      }
    }
  }
  return {pairs.begin(), pairs.end()};
}

RoundingCheck cone_separation_check(const std::vector<std::pair<int, int>>& pairs) {
  RoundingCheck check;
  // Forms 2k, 2k+1: u_a − u_b and v_a − v_b of pair k (decided before the positions are).
  for (const auto& [a, b] : pairs) {
    check.apart.emplace_back(int(check.watched.size()), int(check.watched.size()) + 1);
    for (int axis = 0; axis < 2; ++axis) check.watched.push_back({{2 * a + axis, 1.0}, {2 * b + axis, -1.0}});
  }
  if (pairs.empty()) return check;
  check.violations = [](const std::vector<double>& d) {
    int n = 0;
    for (size_t k = 0; k + 1 < d.size(); k += 2)  // NaN (undecided) compares false
      n += std::abs(d[k]) < 0.5 && std::abs(d[k + 1]) < 0.5;
    return n;
  };
  return check;
}

int cones_on_one_point(const std::vector<std::pair<int, int>>& pairs, const Eigen::VectorXd& x) {
  int n = 0;
  for (const auto& [a, b] : pairs) n += same_point(x[2 * a], x[2 * a + 1], x[2 * b], x[2 * b + 1]);
  return n;
}

}  // namespace lq
