// End-to-end tests of lq-relax: a real pipeline output relaxed with the input found through the
// sidecars, a planted inverted quad untangled, and bad inputs refused with nothing written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "lq/formats/read_mesh.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

std::string relax() { return lq::test::tool_path("lq-relax"); }

// The face lines of an OBJ, in order.
std::vector<std::string> obj_faces(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> faces;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("f ", 0) == 0) faces.push_back(line);
  return faces;
}

// In `dir`: plane.obj (the unit square as 2 triangles), grid.quads.obj (n by n quads of side
// 1/n, vertex `moved` displaced by (dx, dy)) and, unless schema is empty, its sidecar.
void write_grid_case(const std::string& dir, int n, double dx, double dy, const std::string& schema,
                     bool with_triangle = false) {
  std::ofstream(dir + "/plane.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  std::ofstream q(dir + "/grid.quads.obj");
  const int moved = (n / 2) * (n + 1) + n / 2;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int v = j * (n + 1) + i;
      q << "v " << double(i) / n + (v == moved ? dx : 0) << " " << double(j) / n + (v == moved ? dy : 0) << " 0\n";
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      if (with_triangle && i == 0 && j == 0) {
        q << "f " << a << " " << a + 1 << " " << a + n + 2 << "\nf " << a << " " << a + n + 2 << " " << a + n + 1 << "\n";
        continue;
      }
      q << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
    }
  q.close();
  if (schema.empty()) return;
  const nlohmann::json side = {{"schema", schema},
                               {"parameters", {{"target_edge_length", 1.0 / n}}},
                               {"inputs", {{{"path", dir + "/grid.param.ply"}}}}};
  std::ofstream(dir + "/grid.quads.json") << side.dump(2);
  std::ofstream(dir + "/grid.param.json") << nlohmann::json({{"schema", "lq.param/1"}, {"inputs", {{{"path", dir + "/grid.normals.ply"}}}}}).dump();
  std::ofstream(dir + "/grid.normals.json") << nlohmann::json({{"schema", "lq.normals/1"}, {"inputs", {{{"path", dir + "/plane.obj"}}}}}).dump();
}

TEST(Relax, RealPipelineOutputIsRelaxedWithTheInputFoundThroughTheSidecars) {
  const std::string dir = lq::test::temp_dir("relax-pipeline");
  const std::string in = lq::test::test_data("bumpy_small_2k.off");
  const std::string bin = fs::path(relax()).parent_path().string();
  const std::string makefile = fs::canonical(lq::test::test_data("../../Makefile.pipeline")).string();
  const auto made = run_command("make --no-print-directory -f " + makefile + " BIN=" + bin + " OUT=" + dir + " IN=" + in + " S=5%");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string quads = dir + "/bumpy_small_2k.quads.obj", out = dir + "/bumpy_small_2k.relaxed.obj";
  const auto r = run_command(relax() + " -q " + quads + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(obj_faces(out), obj_faces(quads)) << "connectivity changed";
  ASSERT_TRUE(fs::exists(dir + "/bumpy_small_2k.relaxed.ply"));
  const nlohmann::json side = lq::test::read_json(dir + "/bumpy_small_2k.relaxed.json");
  EXPECT_EQ(side["schema"], "lq.relax/1");
  EXPECT_EQ(side["inputs"][1]["path"], in) << "the input mesh, through quads -> param -> field -> normals";
  const nlohmann::json& st = side["stats"];
  EXPECT_GE(st["scaled_jacobian_min"].get<double>(), st["before"]["scaled_jacobian_min"].get<double>());
  EXPECT_LE(st["inverted_quads"].get<int>(), st["before"]["inverted_quads"].get<int>());
  EXPECT_LT(st["angle_deviation_mean_deg"].get<double>(), st["before"]["angle_deviation_mean_deg"].get<double>());
  EXPECT_LE(st["relaxation"]["max_displacement_over_s"].get<double>(),
            side["parameters"]["relax"]["max_displacement"].get<double>() + 1e-9);
  EXPECT_TRUE(st["warnings"].is_array());
  for (const char* key : {"scaled_jacobian_p1", "angle_deviation_p99_deg", "edge_length_std_over_s", "hausdorff"})
    EXPECT_TRUE(st.contains(key) && st["before"].contains(key)) << key;
  EXPECT_FALSE(st.contains("edge_length_by_sizing")) << "no sizing field in this pipeline";
}

TEST(Relax, InputToQuadsDistanceGrowsAtMostByTheHausdorffGrowth) {
  // The raw quads of the real pipeline, relaxed with the bound at 0 (not farther than the raw at
  // any of lq-stats' input samples) and at 0.2; the shape iterations and the sweeps both run.
  const std::string dir = lq::test::temp_dir("relax-hausdorff");
  const std::string in = lq::test::test_data("bumpy_small_2k.off");
  const std::string bin = fs::path(relax()).parent_path().string();
  const std::string makefile = fs::canonical(lq::test::test_data("../../Makefile.pipeline")).string();
  const auto made = run_command("make --no-print-directory -f " + makefile + " BIN=" + bin + " OUT=" + dir + " IN=" + in +
                                " S=10% RELAX=0");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string quads = dir + "/bumpy_small_2k.quads.obj";
  for (double growth : {0.0, 0.2}) {
    const std::string out = dir + "/g" + std::to_string(int(growth * 10)) + ".relaxed.obj";
    const auto r = run_command(relax() + " -q " + quads + " -o " + out + " --hausdorff-growth " + std::to_string(growth));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json st = lq::test::read_json(fs::path(out).replace_extension(".json").string())["stats"];
    const double before = st["before"]["hausdorff"]["input_to_output"].get<double>();
    const double after = st["hausdorff"]["input_to_output"].get<double>();
    EXPECT_LE(after, (1 + growth) * before * (1 + 1e-9) + 1e-12) << "growth " << growth;
    EXPECT_GT(st["relaxation"]["shape_iterations"].get<int>(), 0);
    EXPECT_GT(st["relaxation"]["watched_input_samples"].get<int>(), 0);
    EXPECT_LT(st["angle_deviation_mean_deg"].get<double>(), st["before"]["angle_deviation_mean_deg"].get<double>());
    EXPECT_EQ(obj_faces(out), obj_faces(quads));
  }
}

TEST(Relax, SizingFieldOfTheParamStageIsReportedAgainstTheRelaxedEdges) {
  const std::string dir = lq::test::temp_dir("relax-sizing");
  const std::string in = lq::test::test_data("bumpy_small_2k.off");
  const lq::formats::InputMesh mesh = lq::formats::read_mesh(in, {});
  // Per-vertex S: 4% of the diagonal on the low-x half, 8% on the other.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (auto v : mesh.mesh.vertices()) {
    lo = lo.cwiseMin(lq::to_eigen(mesh.mesh.point(v)));
    hi = hi.cwiseMax(lq::to_eigen(mesh.mesh.point(v)));
  }
  const double diag = (hi - lo).norm(), mid = 0.5 * (lo.x() + hi.x());
  {
    std::ofstream sizing(dir + "/S.txt");
    sizing.precision(17);
    for (auto v : mesh.mesh.vertices()) sizing << (mesh.mesh.point(v)[0] < mid ? 0.04 : 0.08) * diag << "\n";
  }
  const std::string bin = fs::path(relax()).parent_path().string() + "/", b = dir + "/b";
  for (const std::string& cmd :
       {bin + "lq-normals -q " + in + " -o " + b + ".normals.ply --sizing " + dir + "/S.txt",
        bin + "lq-field -q " + b + ".normals.ply -o " + b + ".field.ply",
        bin + "lq-param -q " + b + ".field.ply -o " + b + ".param.ply",
        bin + "lq-extract -q " + b + ".param.ply -o " + b + ".quads.obj", relax() + " -q " + b + ".quads.obj -o " + b + ".relaxed.obj"}) {
    const auto r = run_command(cmd);
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
  }
  const nlohmann::json quads = lq::test::read_json(b + ".quads.json"), relaxed = lq::test::read_json(b + ".relaxed.json");
  ASSERT_TRUE(quads["stats"].contains("edge_length_by_sizing"));
  ASSERT_TRUE(relaxed["stats"].contains("edge_length_by_sizing")) << "the relaxed sidecar reports the sizing field too";
  const nlohmann::json& regions = relaxed["stats"]["edge_length_by_sizing"];
  ASSERT_EQ(regions.size(), quads["stats"]["edge_length_by_sizing"].size());
  ASSERT_GE(regions.size(), 2u);
  EXPECT_NEAR(regions[0]["asked"].get<double>(), 0.04 * diag, 0.04 * diag * 1e-6);
  EXPECT_NEAR(regions.back()["asked"].get<double>(), 0.08 * diag, 0.08 * diag * 1e-6);
  // The relaxation keeps the small region's edges shorter than the large region's.
  EXPECT_LT(regions[0]["achieved_mean"].get<double>(), regions.back()["achieved_mean"].get<double>());
  for (const auto& w : relaxed["stats"]["warnings"]) EXPECT_EQ(w.get<std::string>().find("sizing"), std::string::npos) << w;
}

TEST(Relax, PlantedInvertedQuadIsUntangled) {
  const std::string dir = lq::test::temp_dir("relax-inverted");
  write_grid_case(dir, 6, 0.7 / 6, 0.3 / 6, "lq.quads/1");
  const auto r = run_command(relax() + " " + dir + "/grid.quads.obj -o " + dir + "/grid.relaxed.obj --max-displacement 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json side = lq::test::read_json(dir + "/grid.relaxed.json");
  EXPECT_GT(side["stats"]["before"]["inverted_quads"].get<int>(), 0);
  EXPECT_EQ(side["stats"]["inverted_quads"].get<int>(), 0);
  EXPECT_GE(side["stats"]["scaled_jacobian_min"].get<double>(), 0.9);
  EXPECT_EQ(side["stats"]["warnings"], nlohmann::json::array()) << "no warning when all is fine";
  EXPECT_EQ(side["inputs"][1]["path"], dir + "/plane.obj");
}

TEST(Relax, NonQuadFacesAreKeptWithAWarningEvenWhenQuiet) {
  const std::string dir = lq::test::temp_dir("relax-triangles");
  write_grid_case(dir, 4, 0.05, 0.0, "lq.quads/1", true);
  const auto r = run_command(relax() + " -q " + dir + "/grid.quads.obj -o " + dir + "/grid.relaxed.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 2 faces are not quads"), std::string::npos) << r.err;
  EXPECT_EQ(obj_faces(dir + "/grid.relaxed.obj"), obj_faces(dir + "/grid.quads.obj"));
  const nlohmann::json side = lq::test::read_json(dir + "/grid.relaxed.json");
  ASSERT_EQ(side["stats"]["warnings"].size(), 1u);
}

// Input edges with a dihedral angle above `deg`, as segments.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> sharp_segments(const lq::TriMesh& m, double deg) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  auto normal = [&](lq::FaceHandle f) {
    auto h = m.halfedge_handle(f);
    const Eigen::Vector3d a = lq::to_eigen(m.point(m.from_vertex_handle(h))), b = lq::to_eigen(m.point(m.to_vertex_handle(h))),
                          c = lq::to_eigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(h))));
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  for (auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    const auto h = m.halfedge_handle(e, 0);
    const double c = normal(m.face_handle(h)).dot(normal(m.opposite_face_handle(h)));
    if (std::acos(std::clamp(c, -1.0, 1.0)) > deg * M_PI / 180)
      out.push_back({lq::to_eigen(m.point(m.from_vertex_handle(h))), lq::to_eigen(m.point(m.to_vertex_handle(h)))});
  }
  return out;
}

double distance_to_segments(const Eigen::Vector3d& p, const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segs) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segs) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(Relax, FandiskVerticesOnSharpEdgesStayOnSharpEdges) {
  const std::string in = lq::test::shared_data("fandisk.off");
  if (!fs::exists(in)) GTEST_FAIL() << in << " missing (../shared/data)";
  const std::string dir = lq::test::temp_dir("relax-fandisk");
  const std::string bin = fs::path(relax()).parent_path().string();
  const std::string makefile = fs::canonical(lq::test::test_data("../../Makefile.pipeline")).string();
  const auto made = run_command("make --no-print-directory -f " + makefile + " BIN=" + bin + " OUT=" + dir + " IN=" + in + " S=5%");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string quads = dir + "/fandisk.quads.obj", out = dir + "/fandisk.relaxed.obj";
  const auto r = run_command(relax() + " -q " + quads + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const lq::TriMesh mesh = lq::formats::read_mesh(in).mesh;
  const auto segs = sharp_segments(mesh, 40);  // lq-field's default --feature-angle, recorded in the sidecar
  ASSERT_FALSE(segs.empty());
  const double s = lq::test::read_json(dir + "/fandisk.relaxed.json")["parameters"]["target_edge_length"].get<double>();
  const auto before = lq::formats::read_polygon_soup(quads), after = lq::formats::read_polygon_soup(out);
  ASSERT_EQ(before.points.size(), after.points.size());
  int on_features = 0, moved_along = 0;
  for (size_t v = 0; v < before.points.size(); ++v) {
    if (distance_to_segments(before.points[v], segs) > 1e-9 * s) continue;
    ++on_features;
    EXPECT_LE(distance_to_segments(after.points[v], segs), 1e-9 * s) << "vertex " << v << " left its feature curve";
    moved_along += (after.points[v] - before.points[v]).norm() > 1e-6 * s;
  }
  EXPECT_GT(on_features, 0);
  EXPECT_GT(moved_along, 0) << "feature vertices slide, they are not frozen";
}

struct BadCase {
  std::string name, schema, extra, expect_file, expect_text;
};

// The case's name, not a byte dump, in test listings and failure messages.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class RelaxBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RelaxBadInput, ExitsThreeNamingTheFileAndWritesNothing) {
  const BadCase& c = GetParam();
  const std::string dir = lq::test::temp_dir("relax-bad-" + c.name);
  write_grid_case(dir, 4, 0.0, 0.0, c.schema);
  if (c.name == "broken_chain") fs::remove(dir + "/grid.param.json");
  const std::string out_dir = dir + "/out";
  fs::create_directories(out_dir);
  const auto r = run_command(relax() + " " + dir + "/grid.quads.obj -o " + out_dir + "/grid.relaxed.obj " + c.extra);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string file = c.expect_file[0] == '/' ? c.expect_file : dir + "/" + c.expect_file;
  EXPECT_NE(r.err.find("lq-relax: error: " + file + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.expect_text), std::string::npos) << r.err;
  EXPECT_TRUE(lq::test::directory_empty(out_dir));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RelaxBadInput,
    ::testing::Values(BadCase{"missing_sidecar", "", "", "grid.quads.obj", "sidecar"},
                      BadCase{"wrong_schema", "lq.param/1", "", "grid.quads.json", "not lq.quads/1"},
                      BadCase{"broken_chain", "lq.quads/1", "", "grid.quads.json", "grid.param.json not found"},
                      BadCase{"missing_input", "lq.quads/1", "--input /nonexistent/mesh.obj", "/nonexistent/mesh.obj", "cannot open"}),
    [](const auto& info) { return info.param.name; });

class RelaxOptionOutOfRange : public ::testing::TestWithParam<std::string> {};

// A flag out of its range is a usage error, found before any file is read.
TEST_P(RelaxOptionOutOfRange, ExitsTwoNamingTheFlagAndWritesNothing) {
  const std::string dir = lq::test::temp_dir("relax-range");
  write_grid_case(dir, 4, 0.0, 0.0, "lq.quads/1");
  const std::string out_dir = dir + "/out";
  fs::create_directories(out_dir);
  const std::string flag = GetParam().substr(0, GetParam().find(' '));
  const auto r = run_command(relax() + " " + dir + "/grid.quads.obj -o " + out_dir + "/grid.relaxed.obj " + GetParam());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("lq-relax: error: " + flag), std::string::npos) << r.err;
  EXPECT_TRUE(lq::test::directory_empty(out_dir));
}

INSTANTIATE_TEST_SUITE_P(Flags, RelaxOptionOutOfRange,
                         ::testing::Values("--max-displacement -0.1", "--smoothing-displacement -1",
                                           "--shape-iterations -1", "--shape-damping 0", "--shape-size-weight 1.5",
                                           "--max-sweeps -1", "--keep-jacobian 1.5", "--keep-jacobian -2",
                                           "--size-weight -1", "--smoothing-size-weight -1", "--aspect-weight 2",
                                           "--deviation-share -1", "--hausdorff-growth -0.01",
                                           "--hausdorff-growth nan", "--feature-angle 0", "--feature-angle 190",
                                           "--reference-length -1", "--full-sweeps -1", "--over-relaxation 2",
                                           "--over-relaxation 0.9"));

TEST(Relax, HelpExplainsEveryFlagWithItsDefault) {
  const auto r = run_command(relax() + " --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* flag : {"--max-displacement", "--max-sweeps", "--keep-jacobian", "--size-weight", "--aspect-weight",
                           "--deviation-share", "--feature-angle", "--reference-length", "--input", "--shape-iterations",
                           "--shape-damping", "--shape-size-weight", "--hausdorff-growth", "--full-sweeps",
                           "--over-relaxation", "Exit status"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  EXPECT_NE(r.out.find("fraction of s"), std::string::npos);
}

}  // namespace
