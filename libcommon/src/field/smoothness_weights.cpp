#include "lq/field/smoothness_weights.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace lq {
namespace {
// cot of the projected angle at the corner opposite halfedge h, in face(h), plane of n.
double projected_cot(const TriMesh& mesh, HalfedgeHandle h, const Eigen::Vector3d& n) {
  const Eigen::Vector3d p = to_eigen(mesh.point(mesh.from_vertex_handle(h)));
  const Eigen::Vector3d q = to_eigen(mesh.point(mesh.to_vertex_handle(h)));
  const Eigen::Vector3d o = to_eigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))));
  Eigen::Vector3d a = p - o, b = q - o;
  a -= n.dot(a) * n;
  b -= n.dot(b) * n;
  const double s = a.cross(b).norm();
  if (s <= 1e-300) return 1e6;  // degenerate corner: treat as a vanishing angle
  return a.dot(b) / s;
}
}  // namespace

const char* to_string(FieldWeights weights) {
  switch (weights) {
    case FieldWeights::Uniform: return "uniform";
    case FieldWeights::Cotan: return "cotan";
  }
  return "?";
}

Eigen::VectorXd smoothness_weights(const TriMesh& mesh, const Eigen::MatrixX3d& normals,
                                   FieldWeights weights) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(mesh.n_edges());
  double sum = 0;
  int count = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    double value = 1.0;
    if (weights == FieldWeights::Cotan) {
      const HalfedgeHandle h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
      const double cot_sum =
          projected_cot(mesh, h0, normals.row(mesh.face_handle(h0).idx()).transpose()) +
          projected_cot(mesh, h1, normals.row(mesh.face_handle(h1).idx()).transpose());
      value = 1.0 / std::max(cot_sum, 0.05);
    }
    w[e.idx()] = value;
    sum += value;
    ++count;
  }
  if (weights == FieldWeights::Cotan && count > 0 && sum > 0) w *= count / sum;
  return w;
}

}  // namespace lq
