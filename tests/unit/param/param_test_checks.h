#pragma once
//! \file param_test_checks.h
//! \brief Shared helpers of the parametrization tests: reading corners, the integer-grid-map check
//! on the output alone, and generated meshes with known fields (cube sphere, strips).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lq/mesh/face_geometry.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/param/cut_mesh.h"
#include "lq/mesh/parametrization.h"
#include "param_test_fields.h"
#include "test_meshes.h"

namespace lq::test {

inline Eigen::Vector2d corner(const Parametrization& p, const TriMesh& mesh, FaceHandle f, VertexHandle v) {
  const int k = corner_index(mesh, f, v);
  return {p.corner_uv(f.idx(), 2 * k), p.corner_uv(f.idx(), 2 * k + 1)};
}

inline Eigen::Vector2d rot(const Eigen::Vector2d& x, int q) {
  Eigen::Vector2d y = x;
  for (int i = 0; i < q; ++i) y = Eigen::Vector2d(-y.y(), y.x());
  return y;
}

//! Checks the integer-grid-map conditions on the output alone (what lq-extract relies on):
//! off the seams both sides agree; across a seam (u,v) -> R^q (u,v) + t with t integer; the
//! singular vertices sit at integer positions. Collects the seam translations.
inline ::testing::AssertionResult is_seamless(const TriMesh& mesh, const CrossField& cf, const Parametrization& p,
                                       double tol, std::vector<std::pair<int, Eigen::Vector2d>>* transitions = nullptr) {
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    const FaceHandle L = mesh.face_handle(h), R = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    const VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
    const Eigen::Vector2d la = corner(p, mesh, L, a), lb = corner(p, mesh, L, b);
    const Eigen::Vector2d ra = corner(p, mesh, R, a), rb = corner(p, mesh, R, b);
    if (!p.seam[e.idx()]) {
      if ((la - ra).norm() > tol || (lb - rb).norm() > tol)
        return ::testing::AssertionFailure() << "edge " << e.idx() << " is not a seam but its sides differ by "
                                             << std::max((la - ra).norm(), (lb - rb).norm());
      continue;
    }
    int best = 0;
    double err = 1e300;
    for (int q = 0; q < 4; ++q) {
      const double d = (rb - ra - rot(lb - la, q)).norm();
      if (d < err) err = d, best = q;
    }
    const Eigen::Vector2d t = ra - rot(la, best);
    const double frac = (t - t.array().round().matrix()).cwiseAbs().maxCoeff();
    if (err > tol || frac > tol)
      return ::testing::AssertionFailure() << "seam edge " << e.idx() << ": rotation residual " << err
                                           << ", translation (" << t.transpose() << ") not integer";
    if (transitions) transitions->emplace_back(best, t);
  }
  for (const auto& s : cf.singularities)
    for (auto f : mesh.vf_range(VertexHandle(s.vertex))) {
      const Eigen::Vector2d g = corner(p, mesh, f, VertexHandle(s.vertex));
      if ((g - g.array().round().matrix()).cwiseAbs().maxCoeff() > tol)
        return ::testing::AssertionFailure() << "singular vertex " << s.vertex << " at (" << g.transpose() << ")";
    }
  return ::testing::AssertionSuccess();
}

//! A cube projected onto the sphere, with the cube's cross field: 8 singularities of index 1/4.
struct CubeSphere {
  TriMesh mesh;
  CrossField field;
};
inline CubeSphere cube_sphere(int n, double radius) {
  CubeSphere cs;
  cs.mesh = make_cube(n);
  const Eigen::MatrixX3d N = face_normals(cs.mesh);
  Eigen::MatrixX3d dir(N.rows(), 3);
  for (Eigen::Index f = 0; f < N.rows(); ++f) {
    Eigen::Index axis;
    N.row(f).cwiseAbs().maxCoeff(&axis);
    dir.row(f) = Eigen::RowVector3d::Unit((axis + 1) % 3);
  }
  for (auto v : cs.mesh.vertices()) {
    const Eigen::Vector3d p = to_eigen(cs.mesh.point(v)) - Eigen::Vector3d::Constant(0.5);
    cs.mesh.set_point(v, to_om(radius * p.normalized()));
  }
  cs.field = field_from_directions(cs.mesh, dir);
  return cs;
}

//! A strip of width W along y swept along a polyline in the xz plane (one vertex column per
//! polyline point), ny quads across.
inline TriMesh make_strip(const std::vector<Eigen::Vector2d>& xz, double width, int ny) {
  const int nx = int(xz.size());
  Eigen::MatrixX3d V(nx * (ny + 1), 3);
  Eigen::MatrixX3i F(2 * (nx - 1) * ny, 3);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j <= ny; ++j) V.row(i * (ny + 1) + j) << xz[i].x(), width * j / ny, xz[i].y();
  int k = 0;
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int a = i * (ny + 1) + j, b = (i + 1) * (ny + 1) + j;
      F.row(k++) << a, b, b + 1;
      F.row(k++) << a, b + 1, a + 1;
    }
  return mesh_from_soup(V, F);
}

//! Fig. 9 accordion: flat on [0,1] and [3,4], a zig-zag of period lambda and amplitude a between.
inline std::vector<Eigen::Vector2d> accordion(double lambda, double a) {
  std::vector<Eigen::Vector2d> xz;
  for (int i = 0; i < 10; ++i) xz.emplace_back(0.1 * i, 0);
  const int steps = int(std::lround(2.0 / (lambda / 2)));
  for (int i = 0; i < steps; ++i) xz.emplace_back(1 + i * lambda / 2, (i % 2) ? a : 0.0);
  for (int i = 0; i <= 10; ++i) xz.emplace_back(3 + 0.1 * i, 0);
  return xz;
}

inline double parametrized_length(const Parametrization& p) {
  double lo = 1e300, hi = -1e300;
  for (Eigen::Index f = 0; f < p.corner_uv.rows(); ++f)
    for (int k = 0; k < 3; ++k) lo = std::min(lo, p.corner_uv(f, 2 * k)), hi = std::max(hi, p.corner_uv(f, 2 * k));
  return hi - lo;
}

}  // namespace lq::test
