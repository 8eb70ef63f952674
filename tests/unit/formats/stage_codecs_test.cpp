// Round trips of the four stage codecs (normals, field, param, quads) through PLY bytes, and
// the codecs' refusals of data that breaks a stage's contract.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/formats/field_stage.h"
#include "lq/formats/normals_stage.h"
#include "lq/formats/param_stage.h"
#include "lq/formats/quads_stage.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/stage_properties.h"
#include "lq/mesh/face_geometry.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq::formats {
namespace {

// What a stage file becomes after writing it to bytes and parsing them again.
StageFile through_bytes(const StageFile& file, bool ascii) {
  return StageFile::from_ply(parse_ply(serialize_ply(file.ply(), ascii), "mem"), "mem");
}

// Unit normals that are not the face normals (so a codec that recomputed them would fail).
Eigen::MatrixX3d tilted_normals(const TriMesh& mesh) {
  Eigen::MatrixX3d n = face_normals(mesh);
  for (Eigen::Index f = 0; f < n.rows(); ++f) {
    n.row(f) += 0.3 * Eigen::RowVector3d(std::sin(double(f)), std::cos(2.0 * double(f)), 0.1);
    n.row(f).normalize();
  }
  return n;
}

Eigen::VectorXd ramp(Eigen::Index n, double scale) {
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k) v[k] = scale * (1.0 + double(k) / 7.0);
  return v;
}

// A field whose values are all distinct: cross ⟂ normal, jumps in [-5, 5], every third face
// constrained, every fifth edge a feature, two singular vertices.
CrossField sample_field(const TriMesh& mesh, const Eigen::MatrixX3d& normals) {
  CrossField field;
  field.normals = normals;
  field.reference.resize(normals.rows(), 3);
  for (Eigen::Index f = 0; f < normals.rows(); ++f) {
    const Eigen::Vector3d n = normals.row(f);
    Eigen::Vector3d a = n.unitOrthogonal();
    const double t = 0.37 * double(f);
    field.reference.row(f) = (std::cos(t) * a + std::sin(t) * n.cross(a)).normalized();
  }
  field.theta = Eigen::VectorXd::Zero(normals.rows());
  for (size_t e = 0; e < mesh.n_edges(); ++e) field.period_jump.push_back(int(e % 11) - 5);
  field.constrained.resize(mesh.n_faces());
  for (size_t f = 0; f < mesh.n_faces(); ++f) field.constrained[f] = f % 3 == 0;
  field.feature_edge.resize(mesh.n_edges());
  for (size_t e = 0; e < mesh.n_edges(); ++e) field.feature_edge[e] = e % 5 == 0;
  field.singularities = {{2, 1}, {7, -1}};
  return field;
}

TEST(NormalsStage, RoundTripKeepsMeshNormalsAndSizing) {
  const TriMesh mesh = test::make_icosphere(1);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  const Eigen::VectorXd sizing = ramp(Eigen::Index(mesh.n_faces()), 0.1);
  for (bool ascii : {false, true}) {
    const StageFile file = through_bytes(normals_stage_file(mesh, n, sizing), ascii);
    EXPECT_EQ(file.schema(), "lq.normals/1");
    const NormalsStage back = normals_stage(file);
    EXPECT_EQ(vertex_positions(back.mesh), vertex_positions(mesh)) << "ascii " << ascii;
    EXPECT_EQ(face_indices(back.mesh), face_indices(mesh)) << "ascii " << ascii;
    EXPECT_EQ(back.normals, n) << "ascii " << ascii;
    EXPECT_EQ(back.sizing, sizing) << "ascii " << ascii;
  }
}

TEST(NormalsStage, WithoutSizingReadsNone) {
  const TriMesh mesh = test::make_icosphere(1);
  const StageFile file = normals_stage_file(mesh, tilted_normals(mesh), {});
  EXPECT_FALSE(file.has(Element::Face, property::sizing));
  EXPECT_EQ(normals_stage(through_bytes(file, false)).sizing.size(), 0);
}

TEST(NormalsStage, NonUnitNormalIsRefusedNamingTheFace) {
  const TriMesh mesh = test::make_icosphere(1);
  Eigen::MatrixX3d n = tilted_normals(mesh);
  n.row(4) *= 1.5;
  try {
    normals_stage(through_bytes(normals_stage_file(mesh, n, {}), false));
    FAIL() << "a normal of length 1.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 4"), std::string::npos) << e.what();
  }
}

TEST(FieldStage, RoundTripKeepsEveryProperty) {
  const TriMesh mesh = test::make_torus(2.0, 0.7, 12, 8);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  const CrossField field = sample_field(mesh, n);
  const Eigen::VectorXd sizing = ramp(Eigen::Index(mesh.n_faces()), 0.2);
  const StageFile file = through_bytes(field_stage_file(mesh, n, sizing, field), false);
  EXPECT_EQ(file.schema(), "lq.field/1");
  const FieldStage back = field_stage(file);
  EXPECT_EQ(back.field.normals, n);
  EXPECT_EQ(back.field.reference, field.direction());
  EXPECT_EQ(back.field.period_jump, field.period_jump);
  EXPECT_EQ(back.field.constrained, field.constrained);
  EXPECT_EQ(back.field.feature_edge, field.feature_edge);
  ASSERT_EQ(back.field.singularities.size(), 2u);
  EXPECT_EQ(back.field.singularities[0].vertex, 2);
  EXPECT_EQ(back.field.singularities[0].quarters, 1);
  EXPECT_EQ(back.field.singularities[1].vertex, 7);
  EXPECT_EQ(back.field.singularities[1].quarters, -1);
  EXPECT_EQ(back.sizing, sizing);
  EXPECT_EQ(back.field.theta, Eigen::VectorXd::Zero(Eigen::Index(mesh.n_faces())));
}

TEST(FieldStage, EdgeNamedAgainstHalfedgeZeroNegatesItsJump) {
  const TriMesh mesh = test::make_icosphere(1);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  const CrossField field = sample_field(mesh, n);
  StageFile file = field_stage_file(mesh, n, {}, field);
  // Name edge 3 by (to, from): by the convention its jump must read back negated.
  Eigen::MatrixX2i pairs = edge_vertex_pairs(mesh);
  std::swap(pairs(3, 0), pairs(3, 1));
  const Eigen::MatrixXd jumps = file.columns(Element::Edge, {property::period_jump});
  const Eigen::MatrixXd feature = file.columns(Element::Edge, {property::feature});
  file.set_edges(pairs);
  file.add_columns(Element::Edge, {property::period_jump}, jumps, PlyType::Int8);
  file.add_columns(Element::Edge, {property::feature}, feature, PlyType::UInt8);
  const FieldStage back = field_stage(through_bytes(file, false));
  ASSERT_NE(field.period_jump[3], 0);
  EXPECT_EQ(back.field.period_jump[3], -field.period_jump[3]);
  EXPECT_EQ(back.field.period_jump[4], field.period_jump[4]);
}

TEST(FieldStage, CrossOutsideTheTangentPlaneIsRefused) {
  const TriMesh mesh = test::make_icosphere(1);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  CrossField field = sample_field(mesh, n);
  field.reference.row(6) = n.row(6);
  try {
    field_stage(through_bytes(field_stage_file(mesh, n, {}, field), false));
    FAIL() << "a cross along the normal was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 6"), std::string::npos) << e.what();
  }
}

TEST(FieldStage, JumpBeyondInt8IsASolverError) {
  const TriMesh mesh = test::make_icosphere(1);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  CrossField field = sample_field(mesh, n);
  field.period_jump[1] = 200;
  EXPECT_THROW(field_stage_file(mesh, n, {}, field), SolverError);
}

TEST(ParamStage, RoundTripKeepsUvFlipsSeamsAndSizing) {
  const TriMesh mesh = test::make_grid(4, 3);
  const Eigen::MatrixX3d n = tilted_normals(mesh);
  Parametrization param;
  param.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
  for (Eigen::Index k = 0; k < param.corner_uv.size(); ++k) param.corner_uv(k) = 1e3 * std::cos(1.3 * double(k)) / 3.0;
  for (size_t f = 0; f < mesh.n_faces(); ++f) param.flipped.push_back(f % 4 == 1);
  for (size_t e = 0; e < mesh.n_edges(); ++e) param.seam.push_back(e % 3 == 2);
  const Eigen::VectorXd sizing = ramp(Eigen::Index(mesh.n_faces()), 0.05);
  for (bool ascii : {false, true}) {
    const StageFile file = through_bytes(param_stage_file(mesh, n, param, sizing), ascii);
    EXPECT_EQ(file.schema(), "lq.param/1");
    const ParamStage back = param_stage(file);
    EXPECT_EQ(back.param.corner_uv, param.corner_uv) << "ascii " << ascii;
    EXPECT_EQ(back.param.flipped, param.flipped) << "ascii " << ascii;
    EXPECT_EQ(back.param.seam, param.seam) << "ascii " << ascii;
    EXPECT_EQ(back.sizing, sizing) << "ascii " << ascii;
    EXPECT_EQ(file.columns(Element::Face, property::normal), Eigen::MatrixXd(n)) << "ascii " << ascii;
  }
}

TEST(ParamStage, NonFiniteUvIsRefused) {
  const TriMesh mesh = test::make_grid(2, 2);
  Parametrization param;
  param.corner_uv = Eigen::MatrixXd::Zero(Eigen::Index(mesh.n_faces()), 6);
  param.corner_uv(1, 3) = std::nan("");
  param.flipped.assign(mesh.n_faces(), 0);
  param.seam.assign(mesh.n_edges(), 0);
  EXPECT_THROW(param_stage(through_bytes(param_stage_file(mesh, face_normals(mesh), param, {}), false)), InputError);
}

TEST(QuadsStage, WritesObjPlyAndSidecarThatReadBackAsTheMesh) {
  QuadMesh quads;
  quads.vertices.resize(6, 3);
  quads.vertices << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1.0 / 3.0, 0;
  quads.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  const std::string dir = test::temp_dir("quads_stage");
  const std::string obj = dir + "/x.quads.obj";
  nlohmann::json side = new_sidecar(kQuadsSchema.text(), "test", {"test"}, nlohmann::json::object());
  write_quads_stage(obj, quads, side, false, "test mesh", {"a warning"});
  const QuadsPaths paths = quads_paths(obj);
  for (const std::string& p : {paths.obj, paths.ply}) {
    const PolygonSoup soup = read_polygon_soup(p);
    ASSERT_EQ(soup.points.size(), 6u) << p;
    EXPECT_EQ(soup.points[5].y(), 1.0 / 3.0) << p << ": coordinates must round-trip exactly";
    EXPECT_EQ(soup.n_faces(), 2u) << p;
  }
  std::ifstream in(paths.json);
  const nlohmann::json back = nlohmann::json::parse(in);
  ASSERT_EQ(back["outputs"].size(), 2u);
  EXPECT_EQ(back["outputs"][0]["path"], "x.quads.obj");
  EXPECT_EQ(back["outputs"][1]["path"], "x.quads.ply");
  EXPECT_EQ(back["warnings"], nlohmann::json::array({"a warning"}));
  EXPECT_THROW(quads_paths(dir + "/x.quads.ply"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lq::formats
