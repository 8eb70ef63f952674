#include "lq/smooth/laplacian_smoothing.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "lq/util/errors.h"

namespace lq {
namespace {

// Connectivity flattened once: the smoothing loop then touches plain arrays only.
struct Topology {
  std::vector<std::array<int, 2>> edges;         // vertex pair of each OpenMesh edge
  std::vector<std::array<int, 3>> corners;       // vertices of each face
  std::vector<std::array<int, 3>> opposite_edge; // edge opposite corner k of each face
  std::vector<char> fixed;                       // per vertex
};

Topology flatten(const TriMesh& mesh, bool fix_boundary) {
  Topology t;
  t.edges.resize(mesh.n_edges());
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    t.edges[e.idx()] = {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()};
  }
  t.corners.resize(mesh.n_faces());
  t.opposite_edge.resize(mesh.n_faces());
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const auto h : mesh.fh_range(f)) {
      // Halfedge k runs corner k -> corner k+1, so it lies opposite corner k+2.
      t.corners[f.idx()][k] = mesh.from_vertex_handle(h).idx();
      t.opposite_edge[f.idx()][(k + 2) % 3] = mesh.edge_handle(h).idx();
      ++k;
    }
  }
  t.fixed.assign(mesh.n_vertices(), 0);
  if (fix_boundary)
    for (const auto v : mesh.vertices())
      if (mesh.is_boundary(v)) t.fixed[v.idx()] = 1;
  return t;
}

// Cotangent weights (cot α + cot β)/2 per edge from the current positions, clamped at 0.
void cotan_weights(const Topology& t, const Eigen::MatrixX3d& X, std::vector<double>& w) {
  std::fill(w.begin(), w.end(), 0.0);
  for (size_t f = 0; f < t.corners.size(); ++f) {
    const auto& c = t.corners[f];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = X.row(c[k]), b = X.row(c[(k + 1) % 3]), d = X.row(c[(k + 2) % 3]);
      const Eigen::Vector3d u = b - a, v = d - a;
      const double cross = u.cross(v).norm();
      // A zero-area triangle has no meaningful angle: it contributes nothing.
      if (cross > 1e-300) w[t.opposite_edge[f][k]] += 0.5 * u.dot(v) / cross;
    }
  }
  for (double& x : w) x = std::max(x, 0.0);
}

}  // namespace

Eigen::MatrixX3d laplacian_smoothing(const TriMesh& mesh, const LaplacianSmoothingOptions& options,
                                     const Progress& progress, LaplacianSmoothingStats* stats) {
  if (options.iterations < 0) throw InputError("smoothing iterations must be >= 0");
  if (!(options.lambda > 0 && options.lambda <= 1)) throw InputError("smoothing step lambda must be in (0, 1]");
  if (mesh.n_faces() == 0) throw InputError("mesh has no faces");
  const auto start = std::chrono::steady_clock::now();

  const Topology t = flatten(mesh, options.fix_boundary);
  const int nv = int(mesh.n_vertices());
  Eigen::MatrixX3d X(nv, 3);
  for (const auto v : mesh.vertices()) X.row(v.idx()) = to_eigen(mesh.point(v)).transpose();
  const Eigen::MatrixX3d X0 = X;

  const bool cotan = options.weights == LaplacianSmoothingOptions::Weights::Cotan;
  std::vector<double> w(t.edges.size(), 1.0);
  Eigen::MatrixX3d sum(nv, 3), usum(nv, 3);
  Eigen::VectorXd wsum(nv), count(nv);
  for (int it = 0; it < options.iterations; ++it) {
    if (cotan) cotan_weights(t, X, w);
    sum.setZero();
    usum.setZero();
    wsum.setZero();
    count.setZero();
    for (size_t e = 0; e < t.edges.size(); ++e) {
      const int i = t.edges[e][0], j = t.edges[e][1];
      sum.row(i) += w[e] * X.row(j);
      sum.row(j) += w[e] * X.row(i);
      wsum[i] += w[e];
      wsum[j] += w[e];
      usum.row(i) += X.row(j);
      usum.row(j) += X.row(i);
      count[i] += 1;
      count[j] += 1;
    }
    for (int i = 0; i < nv; ++i) {
      if (t.fixed[i] || count[i] == 0) continue;
      // Relative threshold: weights are dimensionless, a sum this small means all angles are
      // (nearly) right or obtuse around i, where the clamped cotan operator is undefined.
      const Eigen::RowVector3d mean =
          wsum[i] > 1e-12 * count[i] ? Eigen::RowVector3d(sum.row(i) / wsum[i]) : Eigen::RowVector3d(usum.row(i) / count[i]);
      X.row(i) += options.lambda * (mean - X.row(i));
    }
    report(progress, double(it + 1) / options.iterations, "smoothing");
  }

  if (stats) {
    stats->iterations = options.iterations;
    stats->fixed_vertices = int(std::count(t.fixed.begin(), t.fixed.end(), 1));
    const Eigen::VectorXd d = (X - X0).rowwise().norm();
    stats->max_displacement = nv ? d.maxCoeff() : 0.0;
    stats->mean_displacement = nv ? d.mean() : 0.0;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return X;
}

}  // namespace lq
