// End-to-end tests of lq-normals: the real executable on real and malformed meshes.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lq/formats/stage_io.h"
#include "lq/mesh/face_geometry.h"
#include "lq/mesh/mesh_from_soup.h"
#include "e2e_support.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

std::string tool() { return lq::test::tool_path("lq-normals"); }

using lq::test::directory_empty;
using lq::test::read_json;

TEST(LqNormals, HelpExplainsEveryFlagAndExitsZero) {
  const auto r = run_command(tool() + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--target-edge-length", "--sigma", "--sizing", "--method", "--threads", "--quiet",
                           "--cluster-radius",
                           "--relative-edge-length", "--target-quads", "Exit status"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag << " missing from --help";
}

TEST(LqNormals, UsageErrorsExitTwo) {
  EXPECT_EQ(run_command(tool()).exit_code, 2);
  EXPECT_EQ(run_command(tool() + " a.obj -o x.normals.ply --method magic -s 1").exit_code, 2);
  EXPECT_EQ(run_command(tool() + " a.obj -o x.normals.ply --no-such-flag").exit_code, 2);
  EXPECT_EQ(run_command(tool() + " a.obj -o x.normals.ply -s 1 --cluster-radius 3").exit_code, 2);
}

TEST(LqNormals, SharedChartsAgreeWithOneBallPerFaceOnARealScan) {
  // The lion scan at s = 3%: balls of about 300 faces, so the default shares charts.
  const std::string dir = lq::test::temp_dir("normals-e2e");
  const std::string in = lq::test::shared_data("lionstatue_scan.obj");
  const std::string flags = " --relative-edge-length 0.03 -q";
  ASSERT_EQ(run_command(tool() + " " + in + " -o " + dir + "/charts.normals.ply" + flags).exit_code, 0);
  ASSERT_EQ(run_command(tool() + " " + in + " -o " + dir + "/balls.normals.ply" + flags +
                        " --cluster-radius 0").exit_code, 0);
  const auto charts = read_json(dir + "/charts.normals.json");
  const auto balls = read_json(dir + "/balls.normals.json");
  EXPECT_EQ(charts["parameters"]["cluster_radius"].get<double>(), 1.0);
  EXPECT_GT(charts["stats"]["mean_cluster_faces"].get<double>(), 10);
  EXPECT_EQ(balls["stats"]["mean_cluster_faces"].get<double>(), 0);
  EXPECT_EQ(balls["stats"]["exact_ball_faces"].get<int>(), 0);
  const auto a = lq::formats::read_stage(dir + "/charts.normals.ply", "lq.normals", 1);
  const auto b = lq::formats::read_stage(dir + "/balls.normals.ply", "lq.normals", 1);
  const Eigen::MatrixXd na = a.file.columns(lq::formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
  const Eigen::MatrixXd nb = b.file.columns(lq::formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
  ASSERT_EQ(na.rows(), nb.rows());
  double sum = 0;
  for (Eigen::Index f = 0; f < na.rows(); ++f)
    sum += std::acos(std::min(1.0, na.row(f).dot(nb.row(f)))) * 180 / M_PI;
  EXPECT_LT(sum / na.rows(), 0.1) << "mean angle between the two, degrees";
  EXPECT_EQ(charts["stats"]["flipped_faces"], balls["stats"]["flipped_faces"]);
}

TEST(LqNormals, WritesStageFileAndSidecar) {
  const std::string dir = lq::test::temp_dir("normals-e2e");
  const std::string out = dir + "/bumpy.normals.ply";
  const auto r = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") + " -o " + out +
                             " --relative-edge-length 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "-q must print nothing: " << r.err;
  const auto stage = lq::formats::read_stage(out, "lq.normals", 1);
  EXPECT_EQ(stage.file.count(lq::formats::Element::Face), 2496u);
  const Eigen::MatrixXd n = stage.file.columns(lq::formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
  for (Eigen::Index f = 0; f < n.rows(); ++f) ASSERT_NEAR(n.row(f).norm(), 1.0, 1e-9) << "face " << f;
  const auto side = read_json(dir + "/bumpy.normals.json");
  EXPECT_EQ(side["schema"], "lq.normals/1");
  EXPECT_EQ(side["stats"]["faces"], 2496);
  EXPECT_GT(side["parameters"]["sigma"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(side["parameters"]["radius"].get<double>(), 2 * side["parameters"]["sigma"].get<double>());
  EXPECT_EQ(side["inputs"][0]["sha256"].get<std::string>().size(), 64u);
  for (const char* key : {"flipped_faces", "mean_angle_deg", "max_angle_deg", "seconds"})
    EXPECT_TRUE(side["stats"].contains(key)) << key;
}

TEST(LqNormals, SigmaZeroReproducesInputNormalsExactly) {
  const std::string dir = lq::test::temp_dir("normals-e2e");
  const std::string out = dir + "/b.normals.ply";
  const auto r = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") + " -o " + out +
                             " -s 1 --sigma 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stage = lq::formats::read_stage(out, "lq.normals", 1);
  const lq::TriMesh mesh = lq::formats::stage_mesh(stage.file);
  const Eigen::MatrixX3d N = lq::face_normals(mesh);
  const Eigen::MatrixXd n = stage.file.columns(lq::formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
  EXPECT_EQ((N - n).cwiseAbs().maxCoeff(), 0.0);
}

TEST(LqNormals, OutputIsIdenticalForAnyThreadCount) {
  const std::string dir = lq::test::temp_dir("normals-e2e");
  const std::string in = lq::test::test_data("bumpy_small_2k.off");
  ASSERT_EQ(run_command(tool() + " -q " + in + " -o " + dir + "/a.normals.ply --relative-edge-length 0.05 --threads 1").exit_code, 0);
  ASSERT_EQ(run_command(tool() + " -q " + in + " -o " + dir + "/b.normals.ply --relative-edge-length 0.05 --threads 2").exit_code, 0);
  EXPECT_EQ(read_json(dir + "/a.normals.json")["outputs"][0]["sha256"], read_json(dir + "/b.normals.json")["outputs"][0]["sha256"]);
}

TEST(LqNormals, SizingFieldIsUsedAndRecorded) {
  const std::string dir = lq::test::temp_dir("normals-e2e");
  {
    std::ofstream sizing(dir + "/s.txt");
    for (int i = 0; i < 1250; ++i) sizing << 0.05 + 0.1 * (i % 2) << "\n";  // per vertex
  }
  const std::string out = dir + "/b.normals.ply";
  const auto r = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") + " -o " + out +
                             " --sizing " + dir + "/s.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stage = lq::formats::read_stage(out, "lq.normals", 1);
  const Eigen::MatrixXd S = stage.file.columns(lq::formats::Element::Face, {"lq_sizing"});
  EXPECT_GT(S.minCoeff(), 0.049);
  EXPECT_LT(S.maxCoeff(), 0.151);
  {
    std::ofstream bad(dir + "/bad.txt");
    bad << "1\n2\n3\n";
  }
  const auto b = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") + " -o " + dir +
                             "/c.normals.ply --sizing " + dir + "/bad.txt");
  EXPECT_EQ(b.exit_code, 3);
  EXPECT_NE(b.err.find("bad.txt"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir + "/c.normals.ply"));
}

TEST(LqNormals, UnwritableOutputExitsFourBeforeWorking) {
  const auto r = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") +
                             " -o /nonexistent-dir/x.normals.ply -s 0.1");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-dir/x.normals.ply"), std::string::npos) << r.err;
}

TEST(LqNormals, NonPositiveEdgeLengthIsRefused) {
  const std::string dir = lq::test::temp_dir("normals-e2e");
  for (const char* s : {"0", "-1"}) {
    const auto r = run_command(tool() + " -q " + lq::test::test_data("bumpy_small_2k.off") + " -o " + dir +
                               "/x.normals.ply -s " + s);
    EXPECT_EQ(r.exit_code, 3) << s << ": " << r.err;
    EXPECT_NE(r.err.find("positive"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(directory_empty(dir));
}

// Every malformed input of ../shared/data/bad that must be refused: exit 3, the file named in
// the message, nothing written.
class LqNormalsRefuses : public ::testing::TestWithParam<const char*> {};

TEST_P(LqNormalsRefuses, WithExitThreeAndNoOutput) {
  const std::string in = lq::test::shared_data(std::string("bad/") + GetParam());
  ASSERT_TRUE(fs::exists(in)) << in;
  const std::string dir = lq::test::temp_dir("normals-bad");
  const auto r = run_command(tool() + " " + in + " -o " + dir + "/x.normals.ply -s 0.1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(GetParam()), std::string::npos) << "message must name the file: " << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_TRUE(directory_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(BadInputs, LqNormalsRefuses,
                         ::testing::Values("empty.obj", "vertices_only.obj", "nan_coordinate.obj",
                                           "inf_coordinate.obj", "index_out_of_range.obj", "nonmanifold_edge.obj",
                                           "nonmanifold_vertex.obj", "garbage.obj", "truncated.ply",
                                           "random_bytes.ply", "wrong_magic.off"),
                         [](const auto& info) { return lq::test::param_name(info.param); });

TEST(LqNormals, MissingInputFileIsNamed) {
  const std::string dir = lq::test::temp_dir("normals-bad");
  const auto r = run_command(tool() + " " + dir + "/nope.obj -o " + dir + "/x.normals.ply -s 0.1");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("nope.obj"), std::string::npos) << r.err;
  EXPECT_TRUE(directory_empty(dir));
}

TEST(LqNormals, NonManifoldRealScanIsRefused) {
  const std::string dir = lq::test::temp_dir("normals-bad");
  const auto r = run_command(tool() + " " + lq::test::shared_data("stanford_dragon_50k.obj") + " -o " + dir +
                             "/x.normals.ply -s 0.01");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("non-manifold"), std::string::npos) << r.err;
  EXPECT_TRUE(directory_empty(dir));
}

TEST(LqNormals, InterruptLeavesNoPartialOutput) {
  const std::string dir = lq::test::temp_dir("normals-int");
  const std::string out = dir + "/igea.normals.ply";
  // Start a long run, interrupt it while it works, and check that nothing was left behind.
  // (SIGINT and SIGTERM take the same path; a background job of a script may not get SIGINT.)
  for (const char* sig : {"INT", "TERM"}) {
    const auto r = run_command("(" + tool() + " -q " + lq::test::shared_data("igea_scan_268k.ply") + " -o " + out +
                               " --relative-edge-length 0.03 --threads 1 & pid=$!; sleep 1; kill -" + sig +
                               " $pid; wait $pid; echo status=$?)");
    EXPECT_NE(r.out.find("status="), std::string::npos) << r.out << r.err;
    EXPECT_EQ(r.out.find("status=0"), std::string::npos) << "run finished before the interrupt; test is void";
    EXPECT_TRUE(directory_empty(dir)) << sig;
  }
}

// The real meshes: every manifold shared mesh goes through, with consistent figures.
class LqNormalsRealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(LqNormalsRealMesh, FiltersAtTwoPercent) {
  const std::string dir = lq::test::temp_dir("normals-real");
  const std::string out = dir + "/m.normals.ply";
  const auto r = run_command(tool() + " -q " + lq::test::shared_data(GetParam()) + " -o " + out +
                             " --relative-edge-length 0.02");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto side = read_json(dir + "/m.normals.json");
  EXPECT_GT(side["stats"]["mean_angle_deg"].get<double>(), 0.0);
  EXPECT_LT(side["stats"]["mean_angle_deg"].get<double>(), 60.0);
  EXPECT_LT(side["stats"]["flipped_faces"].get<int>(), side["stats"]["faces"].get<int>() / 10);
}

INSTANTIATE_TEST_SUITE_P(SharedData, LqNormalsRealMesh,
                         ::testing::Values("bunny_closed_6k.obj", "stanford_bunny_raw_scan.obj", "lionstatue_scan.obj",
                                           "fandisk.off", "camelhead_boundary.off", "fertility_genus4.off",
                                           "cad_block_1146164.off", "rocker_arm.obj", "lucy_statuette_100k.ply",
                                           "input_wheel_boltdisk.off", "dragon_statue_clean_25k.off"),
                         [](const auto& info) { return lq::test::param_name(info.param); });

}  // namespace
