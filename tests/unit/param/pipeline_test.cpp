// The parametrization fed by the real upstream stages (lq/normals filter_normals, lq/field
// compute_cross_field), as lq-param will see it.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include "lq/field/compute_cross_field.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/param/compute_parametrization.h"
#include "param_test_checks.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

struct PipelineRun {
  CrossField field;
  Parametrization param;
  ParamStats stats;
};

PipelineRun pipeline(const TriMesh& mesh, double s, double sigma) {
  NormalFilterOptions no;
  no.sigma = sigma;
  const Eigen::MatrixX3d normals = filter_normals(mesh, no);
  FieldOptions fo;
  fo.sigma = sigma;
  PipelineRun r;
  r.field = compute_cross_field(mesh, normals, fo);
  ParamOptions po;
  po.edge_length = s;
  r.param = compute_parametrization(mesh, r.field, po, {}, &r.stats);
  return r;
}

TEST(ParamPipeline, SphereFieldGivesIntegerSingularitiesAndSeamlessTransitions) {
  const TriMesh mesh = make_icosphere(3, 1.0);
  const double s = 0.25;
  const PipelineRun r = pipeline(mesh, s, s / 2);
  int quarters = 0;
  for (const auto& x : r.field.singularities) quarters += x.quarters;
  ASSERT_EQ(quarters, 8) << "sphere: indices sum to chi = 2";
  EXPECT_TRUE(is_seamless(mesh, r.field, r.param, 1e-9)) << "icosphere pipeline";
  EXPECT_LT(r.stats.max_constraint_residual, 1e-9);
  EXPECT_EQ(r.stats.flipped_intended, 0) << "no folds on a sphere";
  EXPECT_LT(r.stats.flipped_other, int(mesh.n_faces() / 50)) << "few least-squares fold-overs";
  std::printf("icosphere(3), s=%g: %zu singularities, %d chains, %d integers, flipped other %d, "
              "relative energy %.4f, %.2f s\n", s, r.field.singularities.size(), r.stats.seam_chains,
              r.stats.integer_variables, r.stats.flipped_other, r.stats.relative_energy, r.stats.seconds);
}

TEST(ParamPipeline, TorusIsSeamless) {
  const TriMesh mesh = make_torus(2.0, 0.7, 48, 16);
  const PipelineRun r = pipeline(mesh, 0.3, 0.15);
  int quarters = 0;
  for (const auto& x : r.field.singularities) quarters += x.quarters;
  EXPECT_EQ(quarters, 0) << "torus: chi = 0";
  EXPECT_TRUE(is_seamless(mesh, r.field, r.param, 1e-9)) << "torus pipeline";
  EXPECT_LT(r.stats.max_constraint_residual, 1e-9);
}

TEST(ParamPipeline, AccordionLengthFollowsTheLargeScaleAtSigmaHalfS) {
  const double s = 0.5, lambda = 0.1, amplitude = 0.05, large_scale = 4.0;
  const TriMesh mesh = make_strip(accordion(lambda, amplitude), 1.0, 8);
  const PipelineRun filtered = pipeline(mesh, s, s / 2);
  const PipelineRun raw = pipeline(mesh, s, 0);
  const double lf = parametrized_length(filtered.param) * s, lr = parametrized_length(raw.param) * s;
  std::printf("accordion: large-scale length %g, sigma=s/2: %g, sigma=0: %g\n", large_scale, lf, lr);
  EXPECT_NEAR(lf, large_scale, 0.05 * large_scale) << "sigma = s/2: the fold adds no length";
  EXPECT_GT(lr, 1.2 * large_scale) << "sigma = 0: the fold's arc length shows";
  EXPECT_TRUE(is_seamless(mesh, filtered.field, filtered.param, 1e-9));
}

}  // namespace
}  // namespace lq

namespace lq {
namespace {
using namespace lq::test;

}  // namespace
}  // namespace lq

namespace lq {
namespace {
using namespace lq::test;

TEST(ParamPipeline, BumpyDiskAndCylinderWithBoundariesAreSeamless) {
  TriMesh bump = make_grid(30, 30, 2.0, 2.0);
  for (auto v : bump.vertices()) {
    auto p = bump.point(v);
    const double r2 = (p[0] - 1) * (p[0] - 1) + (p[1] - 1) * (p[1] - 1);
    p[2] = 0.4 * std::exp(-4 * r2);
    bump.set_point(v, p);
  }
  for (const auto& [name, mesh, s] : {std::make_tuple("bump", bump, 0.2),
                                      std::make_tuple("cylinder", make_cylinder(1.0, 2.0, 40, 12), 0.25)}) {
    const PipelineRun r = pipeline(mesh, s, s / 2);
    EXPECT_TRUE(is_seamless(mesh, r.field, r.param, 1e-9)) << name;
    EXPECT_LT(r.stats.max_constraint_residual, 1e-9) << name;
    EXPECT_EQ(r.stats.flipped, 0) << name;
    // Boundary edges lie on integer iso-lines: one coordinate constant and integer along each.
    int off_grid = 0;
    for (auto e : mesh.edges()) {
      if (!mesh.is_boundary(e)) continue;
      HalfedgeHandle h = mesh.halfedge_handle(e, 0);
      if (mesh.is_boundary(h)) h = mesh.opposite_halfedge_handle(h);
      const FaceHandle f = mesh.face_handle(h);
      const Eigen::Vector2d a = corner(r.param, mesh, f, mesh.from_vertex_handle(h));
      const Eigen::Vector2d b = corner(r.param, mesh, f, mesh.to_vertex_handle(h));
      const bool on_u = std::abs(a.x() - b.x()) < 1e-9 && std::abs(a.x() - std::round(a.x())) < 1e-9;
      const bool on_v = std::abs(a.y() - b.y()) < 1e-9 && std::abs(a.y() - std::round(a.y())) < 1e-9;
      off_grid += !(on_u || on_v);
    }
    EXPECT_EQ(off_grid, 0) << name << ": boundary edges off the integer iso-lines";
  }
}

}  // namespace
}  // namespace lq

namespace lq {
namespace {
using namespace lq::test;

TEST(ParamPipeline, TwelveConeTorusSolves) {
  // The torus of the issue report's dimensions (centre radius 0.55, tube 0.25, 18.6k faces,
  // s = 0.15), meshed so that its field has 12 cones: the solve must end without an unbounded
  // null direction, seamless.
  const TriMesh mesh = make_torus(0.55, 0.25, 60, 155);
  const PipelineRun r = pipeline(mesh, 0.15, 0.075);
  EXPECT_EQ(r.field.singularities.size(), 12u);
  EXPECT_TRUE(is_seamless(mesh, r.field, r.param, 1e-9));
  EXPECT_LT(r.stats.max_constraint_residual, 1e-9);
  EXPECT_EQ(r.stats.pinned_variables, 0);
}

TEST(ParamPipeline, VerticesOnlyZeroAreaFacesTouchFollowTheirNeighbours) {
  // The thin plate's rims: three coincident rings joined by zero-area triangles; the middle
  // ring touches no face with an area. Without energy there, those vertices had no (u,v) of
  // their own (the solver set them to 0, grid units away from their neighbours).
  const double thickness = 0.1;
  const TriangleSoup soup = thin_plate_with_coincident_rim(1.0, thickness, 20, 2);
  const TriMesh mesh = soup_mesh(soup);
  for (double s : {2 * thickness, thickness / 2}) {
    const PipelineRun r = pipeline(mesh, s, s / 2);
    EXPECT_EQ(r.stats.degenerate_faces, 4 * 2 * 4 * 20) << "four bands of 2 triangles per rim edge";
    EXPECT_EQ(r.stats.pinned_variables, 0) << "s = " << s;
    for (const std::string& w : r.stats.warnings)
      EXPECT_EQ(w.find("no energy"), std::string::npos) << w;
    // Coincident vertices are one point of the surface: their (u,v) must agree on every
    // zero-area face (corners of one face share a chart).
    double worst = 0;
    for (auto f : mesh.faces()) {
      Eigen::Vector2d uv[3];
      Eigen::Vector3d p[3];
      int k = 0;
      for (auto v : mesh.fv_range(f)) {
        uv[k] = corner(r.param, mesh, f, v);
        p[k++] = to_eigen(mesh.point(v));
      }
      for (int a = 0; a < 3; ++a)
        if (p[a] == p[(a + 1) % 3]) worst = std::max(worst, (uv[a] - uv[(a + 1) % 3]).norm());
    }
    EXPECT_LT(worst, 1e-3) << "s = " << s << ": coincident corners apart in (u,v) (grid units)";
    EXPECT_TRUE(is_seamless(mesh, r.field, r.param, 1e-9)) << "s = " << s;
  }
}

}  // namespace
}  // namespace lq
