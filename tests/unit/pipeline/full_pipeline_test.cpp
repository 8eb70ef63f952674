// The four stages in process, on meshes with known answers (issue 5's end-to-end checks): what
// comes out must be a closed, manifold, all-quad mesh of the right genus and valences.
#include <sstream>

#include <gtest/gtest.h>

#include "../field/field_test_meshes.h"
#include "lq/extract/extract_quads.h"
#include "lq/field/compute_cross_field.h"
#include "lq/mesh/face_geometry.h"
#include "lq/metrics/mesh_topology.h"
#include "lq/normals/filter_normals.h"
#include "lq/param/compute_parametrization.h"
#include "test_meshes.h"

namespace lq {
namespace {

struct PipelineRun {
  QuadMesh quads;
  MeshTopology topology;
  FieldStats field;
  ParamStats param;
};

PipelineRun run_pipeline(const TriMesh& mesh, double s, double sigma, bool diffusion = false,
                         FieldAlignment alignment = FieldAlignment::None) {
  NormalFilterOptions no;
  no.sigma = sigma;
  if (diffusion) {
    no.method = NormalFilterOptions::Method::Diffusion;
    no.diffusion_steps = 4;
  }
  const Eigen::MatrixX3d normals = sigma > 0 ? filter_normals(mesh, no) : face_normals(mesh);
  PipelineRun r;
  FieldOptions fo;
  fo.sigma = sigma;
  fo.alignment.mode = alignment;
  const CrossField field = compute_cross_field(mesh, normals, fo, {}, &r.field);
  ParamOptions po;
  po.edge_length = s;
  const Parametrization param = compute_parametrization(mesh, field, po, {}, &r.param);
  r.quads = extract_quads(mesh, param);
  r.topology = mesh_topology(r.quads);
  return r;
}

std::string describe(const PipelineRun& r) {
  std::ostringstream os;
  os << r.topology.faces << " faces (";
  for (const auto& [n, c] : r.topology.face_sizes) os << c << "x" << n << " ";
  os << "), genus " << r.topology.genus << ", manifold " << r.topology.manifold << ", closed " << r.topology.closed
     << ", valences {";
  for (const auto& [v, c] : r.topology.valence) os << v << ":" << c << " ";
  os << "}, field singularities " << r.field.singularities << ", flipped " << r.param.flipped;
  return os.str();
}

TEST(FullPipeline, SphereGivesClosedAllQuadGenusZeroWithEightValenceThree) {
  const TriMesh mesh = test::make_icosphere(4, 1.0);
  const double s = 0.1 * bounding_box_diagonal(mesh);
  const PipelineRun r = run_pipeline(mesh, s, s / 2);
  EXPECT_EQ(r.field.singularities, 8) << describe(r);
  EXPECT_EQ(r.topology.face_sizes.size(), 1u) << describe(r);
  EXPECT_GT(r.topology.face_sizes.count(4), 0u) << describe(r);
  EXPECT_TRUE(r.topology.manifold) << describe(r);
  EXPECT_TRUE(r.topology.closed) << describe(r);
  EXPECT_EQ(r.topology.components, 1) << describe(r);
  EXPECT_EQ(r.topology.genus, 0) << describe(r);
  EXPECT_EQ(r.topology.valence.count(3) ? r.topology.valence.at(3) : 0, 8) << describe(r);
  EXPECT_EQ(r.topology.irregular_vertices, 8) << describe(r);
}

TEST(FullPipeline, TorusGivesGenusOneAllValenceFour) {
  const TriMesh mesh = test::make_torus(1.0, 0.4, 64, 26);
  // Aligned to its principal curvature directions (meridians and parallels) the torus's cross
  // field needs no singularity, and the quad mesh is the regular grid of a torus.
  const double s = 0.15;
  const PipelineRun r = run_pipeline(mesh, s, s / 2, false, FieldAlignment::Curvature);
  EXPECT_EQ(r.field.singularities, 0) << describe(r);
  EXPECT_EQ(r.topology.face_sizes.size(), 1u) << describe(r);
  EXPECT_GT(r.topology.face_sizes.count(4), 0u) << describe(r);
  EXPECT_TRUE(r.topology.manifold) << describe(r);
  EXPECT_TRUE(r.topology.closed) << describe(r);
  EXPECT_EQ(r.topology.genus, 1) << describe(r);
  EXPECT_EQ(r.topology.irregular_vertices, 0) << describe(r);
}

TEST(FullPipeline, SmallHandleLeavesNoTraceAtLargeScale) {
  // Paper Fig. 12: a sphere with a small handle (genus 1), meshed at an edge length several
  // times the handle's size, gives the quad mesh of a sphere: genus 0.
  test::HandleInfo handle;
  const TriMesh mesh = test::make_sphere_with_handle(4, 0.28, 0.06, &handle);
  const double s = 3 * handle.size;
  const PipelineRun r = run_pipeline(mesh, s, s / 2, /*diffusion=*/true);
  EXPECT_EQ(r.field.index_sum_quarters, 8) << describe(r);
  EXPECT_TRUE(r.topology.manifold) << describe(r);
  EXPECT_TRUE(r.topology.closed) << describe(r);
  EXPECT_EQ(r.topology.genus, 0) << describe(r);
  EXPECT_EQ(r.topology.face_sizes.size(), 1u) << describe(r);
  EXPECT_GT(r.topology.face_sizes.count(4), 0u) << describe(r);
}

}  // namespace
}  // namespace lq
