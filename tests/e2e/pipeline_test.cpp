// End-to-end tests of Makefile.pipeline (real lq-normals, later stages real or stand-ins) and of
// lq-smooth, the Laplacian pre-smoothing baseline.
//
// Stages that do not depend on the tool under test run through a stand-in script (the driver's
// *_TOOL variables exist for exactly that): it logs each call and copies its input, so the
// dependency logic of the Makefile is tested on its own.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "lq/formats/read_mesh.h"
#include "lq/mesh/face_geometry.h"
#include "implicit_meshes.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

const std::string kMesh = "bumpy_small_2k";

// A stand-in stage: `fake [-q] IN -o OUT [flags]` appends "OUT" to DIR/calls.log, copies IN to OUT
// and writes a sidecar; fails with exit 3 when IN's name contains "bad".
std::string write_fake_stage(const std::string& dir) {
  const std::string path = dir + "/fake-stage";
  std::ofstream(path) << "#!/bin/sh\n"
                         "while [ \"$1\" = -q ]; do shift; done\n"
                         "in=$1; shift; [ \"$1\" = -o ] || exit 2; out=$2\n"
                         "echo \"$(basename \"$out\")\" >> " << dir << "/calls.log\n"
                         "case \"$(basename \"$in\")\" in *bad*) echo \"fake-stage: error: $in: bad\" >&2; exit 3;; esac\n"
                         "cp \"$in\" \"$out\" && echo '{\"schema\":\"fake\",\"stats\":{\"seconds\":0.5}}' > \"${out%.*}.json\"\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

// The make command for one test: real lq-normals, the other stages stand-ins unless `real_tools`.
std::string make_cmd(const std::string& dir, const std::string& fake, const std::string& args) {
  std::string cmd = "make --no-print-directory -f " + lq::test::pipeline_makefile() + " BIN=" + lq::test::tool_dir() + " OUT=" + dir + "/out THUMBNAILS=";  // report thumbnails: tests/batch
  if (!fake.empty())
    cmd += " FIELD_TOOL=" + fake + " PARAM_TOOL=" + fake + " EXTRACT_TOOL=" + fake + " RELAX_TOOL=" + fake;
  return cmd + " " + args;
}

std::vector<std::string> calls(const std::string& dir) {
  std::vector<std::string> v;
  std::istringstream in(lq::test::file_text(dir + "/calls.log"));
  for (std::string line; std::getline(in, line);) v.push_back(line);
  fs::remove(dir + "/calls.log");
  return v;
}

using Clock = fs::file_time_type;
Clock mtime(const std::string& path) { return fs::last_write_time(path); }

TEST(Pipeline, MakeRunsLqNormalsAndRecordsTheRelativeS) {
  const std::string dir = lq::test::temp_dir("pipeline-normals");
  const std::string in = lq::test::test_data(kMesh + ".off");
  const auto r = run_command(make_cmd(dir, "", "IN=" + in + " S=5% " + dir + "/out/" + kMesh + ".normals.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string ply = dir + "/out/" + kMesh + ".normals.ply";
  ASSERT_TRUE(fs::exists(ply));
  const nlohmann::json side = lq::test::read_json(dir + "/out/" + kMesh + ".normals.json");
  const double diag = lq::bounding_box_diagonal(lq::formats::read_mesh(in).mesh);
  EXPECT_NEAR(side["parameters"]["target_edge_length"].get<double>(), 0.05 * diag, 1e-9 * diag);
  EXPECT_NEAR(side["parameters"]["sigma"].get<double>(), 0.025 * diag, 1e-9 * diag) << "default sigma is s/2";
}

TEST(Pipeline, AbsoluteSQuadCountAndSigmaReachLqNormals) {
  const std::string dir = lq::test::temp_dir("pipeline-sizes");
  const std::string in = lq::test::test_data(kMesh + ".off");
  const std::string target = dir + "/out/" + kMesh + ".normals.ply";
  const std::string side = dir + "/out/" + kMesh + ".normals.json";
  auto r = run_command(make_cmd(dir, "", "IN=" + in + " S=0.3 SIGMA=0 " + target));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(lq::test::read_json(side)["parameters"]["target_edge_length"].get<double>(), 0.3);
  EXPECT_EQ(lq::test::read_json(side)["parameters"]["sigma"].get<double>(), 0.0) << "SIGMA=0: the MIQ baseline";
  // A new size re-runs the stage (the command-line stamp changed), although the input is older.
  r = run_command(make_cmd(dir, "", "IN=" + in + " QUADS=500 " + target));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double area = lq::face_areas(lq::formats::read_mesh(in).mesh).sum();
  EXPECT_NEAR(lq::test::read_json(side)["parameters"]["target_edge_length"].get<double>(), std::sqrt(area / 500),
              1e-9);
}

TEST(Pipeline, TouchingAStageOutputReRunsOnlyTheLaterStages) {
  const std::string dir = lq::test::temp_dir("pipeline-touch");
  const std::string fake = write_fake_stage(dir);
  const std::string cmd = make_cmd(dir, fake, "IN=" + lq::test::test_data(kMesh + ".off") + " S=5%");
  const std::string out = dir + "/out/" + kMesh;
  auto r = run_command(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".field.ply", kMesh + ".param.ply", kMesh + ".quads.obj", kMesh + ".relaxed.obj"}));
  for (const char* s : {".normals.ply", ".normals.json", ".field.ply", ".param.ply", ".quads.obj", ".relaxed.obj"})
    EXPECT_TRUE(fs::exists(out + s)) << out + s;

  // Up to date: nothing runs.
  r = run_command(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(calls(dir).empty()) << "a second make re-ran stages";

  const Clock normals = mtime(out + ".normals.ply");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::last_write_time(out + ".field.ply", Clock::clock::now());
  const Clock field = mtime(out + ".field.ply");
  r = run_command(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".param.ply", kMesh + ".quads.obj", kMesh + ".relaxed.obj"}));
  EXPECT_EQ(mtime(out + ".normals.ply"), normals) << "lq-normals re-ran";
  EXPECT_EQ(mtime(out + ".field.ply"), field) << "the touched stage re-ran";
  EXPECT_GE(mtime(out + ".param.ply"), field);
  EXPECT_GE(mtime(out + ".quads.obj"), mtime(out + ".param.ply"));

  // Touching the input re-runs everything, lq-normals included.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::copy_file(lq::test::test_data(kMesh + ".off"), dir + "/" + kMesh + ".off");
  const std::string cmd2 = make_cmd(dir, fake, "IN=" + dir + "/" + kMesh + ".off S=5%");
  r = run_command(cmd2);  // a new IN path: a new command line for normals
  ASSERT_EQ(r.exit_code, 0) << r.err;
  calls(dir);
  const Clock before = mtime(out + ".normals.ply");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::last_write_time(dir + "/" + kMesh + ".off", Clock::clock::now());
  r = run_command(cmd2);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(mtime(out + ".normals.ply"), before);
  EXPECT_EQ(calls(dir).size(), 4u);
}

TEST(Pipeline, ChangingAStagesFlagsReRunsThatStageAndTheLaterOnes) {
  const std::string dir = lq::test::temp_dir("pipeline-flags");
  const std::string fake = write_fake_stage(dir);
  const std::string base = "IN=" + lq::test::test_data(kMesh + ".off") + " S=5%";
  ASSERT_EQ(run_command(make_cmd(dir, fake, base)).exit_code, 0);
  calls(dir);
  const Clock normals = mtime(dir + "/out/" + kMesh + ".normals.ply");
  auto r = run_command(make_cmd(dir, fake, base + " PARAM_FLAGS=--stiffening=2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".param.ply", kMesh + ".quads.obj", kMesh + ".relaxed.obj"}));
  EXPECT_EQ(mtime(dir + "/out/" + kMesh + ".normals.ply"), normals);
  EXPECT_NE(lq::test::file_text(dir + "/out/." + kMesh + ".param.args").find("--stiffening=2"), std::string::npos);
}

TEST(Pipeline, AStageFileWrittenElsewhereIsUsedInsteadOfTheStage) {
  const std::string dir = lq::test::temp_dir("pipeline-foreign");
  const std::string fake = write_fake_stage(dir);
  const std::string foreign = dir + "/other.field.ply";
  std::ofstream(foreign) << "a field from another tool\n";
  const std::string base = "IN=" + lq::test::test_data(kMesh + ".off") + " S=5% FIELD_FILE=" + foreign;
  auto r = run_command(make_cmd(dir, fake, base));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".param.ply", kMesh + ".quads.obj", kMesh + ".relaxed.obj"}));
  EXPECT_EQ(lq::test::file_text(dir + "/out/" + kMesh + ".field.ply"), "a field from another tool\n");
  EXPECT_EQ(lq::test::file_text(dir + "/out/" + kMesh + ".quads.obj"), "a field from another tool\n");
}

TEST(Pipeline, RelaxZeroStopsAtTheRawExtraction) {
  const std::string dir = lq::test::temp_dir("pipeline-norelax");
  const std::string fake = write_fake_stage(dir);
  const std::string base = "IN=" + lq::test::test_data(kMesh + ".off") + " S=5%";
  auto r = run_command(make_cmd(dir, fake, base + " RELAX=0"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".field.ply", kMesh + ".param.ply", kMesh + ".quads.obj"}));
  EXPECT_FALSE(fs::exists(dir + "/out/" + kMesh + ".relaxed.obj"));
  // Turning it on later runs only the relaxation.
  r = run_command(make_cmd(dir, fake, base));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(calls(dir), (std::vector<std::string>{kMesh + ".relaxed.obj"}));
  r = run_command(make_cmd(dir, fake, base + " RELAX=yes"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("RELAX must be 0 or 1"), std::string::npos) << r.err;
}

TEST(Pipeline, AMissingToolFailsWithAClearMessageAndNoOutput) {
  const std::string dir = lq::test::temp_dir("pipeline-missing");
  const auto r = run_command(make_cmd(dir, "", "IN=" + lq::test::test_data(kMesh + ".off") +
                                                   " S=5% FIELD_TOOL=" + dir + "/no-such-lq-field"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no-such-lq-field: no such tool"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/" + kMesh + ".normals.ply")) << "the stage before it should have run";
  EXPECT_FALSE(fs::exists(dir + "/out/" + kMesh + ".field.ply"));
}

TEST(Pipeline, AFailingMeshInABatchDoesNotStopTheOthers) {
  const std::string dir = lq::test::temp_dir("pipeline-batch");
  const std::string fake = write_fake_stage(dir);
  const std::string meshes = dir + "/meshes";
  fs::create_directories(meshes);
  fs::copy_file(lq::test::test_data(kMesh + ".off"), meshes + "/a.off");
  fs::copy_file(lq::test::test_data(kMesh + ".off"), meshes + "/c.off");
  std::ofstream(meshes + "/b_broken.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";  // index out of range
  const auto r = run_command(make_cmd(dir, fake, "-j2 batch BATCH_STATS= S=5% DIR=" + meshes));
  EXPECT_NE(r.exit_code, 0) << "a failed mesh must fail the batch\n" << r.out << r.err;
  for (const char* ok : {"a", "c"})
    EXPECT_TRUE(fs::exists(dir + "/out/" + ok + ".quads.obj")) << ok << " did not finish\n" << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/b_broken.normals.ply"));
  EXPECT_FALSE(fs::exists(dir + "/out/b_broken.normals.json"));
  // The summary: a row per mesh with its status, the failure with lq-normals' message.
  EXPECT_NE(r.out.find("| a.off | ok |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| c.off | ok |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| b_broken.obj | failed: normals |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lq-normals: error:"), std::string::npos) << r.out;
  EXPECT_NE(lq::test::file_text(dir + "/out/b_broken.log").find("lq-normals: error:"), std::string::npos);

  // A failure in a later stage is reported at that stage; the figures of earlier ones are kept.
  fs::remove(meshes + "/b_broken.obj");
  fs::copy_file(lq::test::test_data(kMesh + ".off"), meshes + "/d_bad.off");  // the stand-in fails on "bad"
  const auto r2 = run_command(make_cmd(dir, fake, "-j2 batch BATCH_STATS= S=5% DIR=" + meshes));
  EXPECT_NE(r2.exit_code, 0);
  EXPECT_NE(r2.out.find("| d_bad.off | failed: field | 2496 |"), std::string::npos) << r2.out;
  EXPECT_FALSE(fs::exists(dir + "/out/d_bad.field.ply"));
  EXPECT_FALSE(fs::exists(dir + "/out/d_bad.field.json"));
}

TEST(Pipeline, BatchWithoutDirIsAUsageError) {
  const std::string dir = lq::test::temp_dir("pipeline-nodir");
  const auto r = run_command(make_cmd(dir, "", "batch"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("batch needs DIR="), std::string::npos) << r.err;
}

TEST(Pipeline, CleanRemovesOnlyThePipelinesFiles) {
  const std::string dir = lq::test::temp_dir("pipeline-clean");
  const std::string fake = write_fake_stage(dir);
  const std::string base = "IN=" + lq::test::test_data(kMesh + ".off") + " S=5%";
  ASSERT_EQ(run_command(make_cmd(dir, fake, base)).exit_code, 0);
  std::ofstream(dir + "/out/notes.txt") << "mine\n";
  ASSERT_EQ(run_command(make_cmd(dir, fake, base + " clean")).exit_code, 0);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir + "/out")) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"notes.txt"});
}

TEST(Pipeline, HelpListsTheVariables) {
  const auto r = run_command("make --no-print-directory -f " + lq::test::pipeline_makefile() + " help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* v : {"IN=", "OUT=", "S=", "QUADS=", "SIGMA=", "BIN=", "NORMALS_FLAGS", "FIELD_FLAGS", "PARAM_FLAGS",
                        "EXTRACT_FLAGS", "RELAX_FLAGS", "RELAX=", "FIELD_TOOL", "batch", "DIR="})
    EXPECT_NE(r.out.find(v), std::string::npos) << v;
}

// The real four tools through the driver on the bundled mesh, then the stage-wise re-run with real
// stage files (their sidecar hashes still match after a touch).
TEST(Pipeline, RealToolsMakeAQuadMeshAndReRunOnlyTheLaterStages) {
  const std::string dir = lq::test::temp_dir("pipeline-real");
  const std::string cmd = make_cmd(dir, "", "IN=" + lq::test::test_data(kMesh + ".off") + " S=5%");
  auto r = run_command(cmd + " stats");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string out = dir + "/out/" + kMesh;
  for (const char* f : {".normals.ply", ".normals.json", ".field.ply", ".field.json", ".param.ply", ".param.json",
                        ".quads.obj", ".quads.ply", ".quads.json", ".relaxed.obj", ".relaxed.ply", ".relaxed.json",
                        ".stats.json"})
    EXPECT_TRUE(fs::exists(out + f)) << out + f;
  EXPECT_EQ(lq::test::read_json(out + ".relaxed.json")["schema"], "lq.relax/1");
  const nlohmann::json field = lq::test::read_json(out + ".field.json");
  EXPECT_EQ(field["schema"], "lq.field/1");
  const nlohmann::json q = lq::test::read_json(out + ".stats.json")["stats"];
  EXPECT_GT(q["quads"].get<int>(), 100) << q.dump();
  EXPECT_GT(q["quad_fraction"].get<double>(), 0.9) << q.dump();
  EXPECT_EQ(q["genus_input"], 0);
  EXPECT_EQ(q["genus_output"], 0) << q.dump();
  EXPECT_LT(q["hausdorff"]["symmetric"].get<double>(), 0.05) << q.dump();
  // s reached every stage: lq-stats found it through the pipeline's sidecars.
  EXPECT_NE(q["target_edge_length_source"], "candidate mean edge length");

  r = run_command(cmd + " summary");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| " + kMesh + ".off | ok | 2496 |"), std::string::npos) << r.out;

  const Clock normals = mtime(out + ".normals.ply"), field_t = mtime(out + ".field.ply");
  const Clock param = mtime(out + ".param.ply"), quads = mtime(out + ".quads.obj");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::last_write_time(out + ".param.ply", Clock::clock::now());
  const Clock touched = mtime(out + ".param.ply");
  r = run_command(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(mtime(out + ".normals.ply"), normals);
  EXPECT_EQ(mtime(out + ".field.ply"), field_t);
  EXPECT_EQ(mtime(out + ".param.ply"), touched);
  EXPECT_GT(mtime(out + ".quads.obj"), quads) << "lq-extract did not re-run after its input was touched";
  EXPECT_GT(touched, param);
}

// lq-stats in the driver: `make stats` scores the quad mesh against IN, and the summary shows its
// figures. The extraction stand-in writes the 6-quad unit cube; the input is a triangulated cube.
TEST(Pipeline, StatsTargetScoresTheQuadMeshAndTheSummaryShowsIt) {
  const std::string dir = lq::test::temp_dir("pipeline-stats");
  const std::string fake = write_fake_stage(dir);
  const std::string cube = dir + "/cube.obj";
  lq::test::write_obj(lq::test::mesh_soup(lq::test::make_cube(4)), cube);
  std::ofstream(dir + "/six_quads.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                                           "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  const std::string extract = dir + "/fake-extract";
  std::ofstream(extract) << "#!/bin/sh\nwhile [ \"$1\" = -q ]; do shift; done\ncp " << dir << "/six_quads.obj \"$3\"\n";
  fs::permissions(extract, fs::perms::owner_all);
  // RELAX=0: the stand-in relaxation's sidecar would hide s from lq-stats.
  const std::string base = "IN=" + cube + " S=50% RELAX=0 EXTRACT_TOOL=" + extract;
  std::string cmd = make_cmd(dir, fake, base);
  cmd.replace(cmd.find("EXTRACT_TOOL=" + fake), ("EXTRACT_TOOL=" + fake).size(), "");
  auto r = run_command(cmd + " stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = lq::test::read_json(dir + "/out/cube.stats.json");
  EXPECT_EQ(j["schema"], "lq.stats/1");
  EXPECT_EQ(j["stats"]["faces"], 6);
  EXPECT_EQ(j["stats"]["irregular_vertices"], 8);
  EXPECT_EQ(j["stats"]["genus_input"], 0);
  EXPECT_NEAR(j["stats"]["edge_length_mean_over_s"].get<double>(), 1 / (0.5 * std::sqrt(3.0)), 1e-9)
      << "s comes from the normals sidecar: 50% of the cube's diagonal";
  r = run_command(cmd + " summary");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| cube.obj | ok | 192 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 6 | 6 | 1 | yes | 0 | 0 | 8 | 0 |"), std::string::npos) << r.out;
}

// ---- scripts/compare and scripts/bench ---------------------------------------------------------

std::string script(const std::string& name) {
  return fs::canonical(lq::test::test_data("../../scripts/" + name)).string();
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(lq::test::file_text(path));
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) rows.back().push_back(cell);
    if (!line.empty() && line.back() == ',') rows.back().push_back("");
  }
  return rows;
}

TEST(Scripts, CompareRunsOursTheBaselinesAndAnExternalTool) {
  const std::string dir = lq::test::temp_dir("compare");
  const std::string ext = "copy=" + lq::test::tool_path("lq-smooth") + " -q {in} -o {out} --iterations 0";
  const auto r = run_command(script("compare") + " --bin " + lq::test::tool_dir() + " --out " + dir + " -S 5% --iterations 0,30 " +
                             "--external '" + ext + "' " + lq::test::test_data(kMesh + ".off"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), 6u) << lq::test::file_text(dir + "/compare.csv");  // header, ours, ours + relax, miq, smooth-30, copy
  const auto& h = rows[0];
  auto col = [&](const std::string& name) { return size_t(std::find(h.begin(), h.end(), name) - h.begin()); };
  ASSERT_LT(col("singularities"), h.size());
  const std::vector<std::string> methods = {"ours", "ours + relax", "miq", "smooth-30", "copy"};
  for (size_t k = 0; k < methods.size(); ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), h.size());
    EXPECT_EQ(row[col("method")], methods[k]);
    EXPECT_EQ(row[col("status")], "ok") << methods[k] << ": " << lq::test::file_text(dir + "/compare.csv");
    EXPECT_EQ(row[col("genus_in")], "0") << methods[k];
    EXPECT_FALSE(row[col("hausdorff")].empty()) << methods[k];
    EXPECT_FALSE(row[col("seconds")].empty()) << methods[k];
    // One s (model units) for every method: the original's, from our run's normals sidecar.
    EXPECT_EQ(row[col("s")], rows[1][col("s")]) << methods[k];
    if (k < 4) {
      EXPECT_FALSE(row[col("singularities")].empty()) << methods[k] << ": from the field sidecar";
    }
  }
  EXPECT_EQ(rows[5][col("faces")], "2496") << "the external tool's output (a copy) is scored by lq-stats";
  EXPECT_EQ(rows[2][col("faces")], rows[1][col("faces")]) << "lq-relax keeps the faces";
  EXPECT_NE(lq::test::file_text(dir + "/compare.md").find("| ours |"), std::string::npos);
}

TEST(Scripts, BenchMeasuresWallTimeAndPeakMemoryAgainstAReadWriteBaseline) {
  const std::string dir = lq::test::temp_dir("bench");
  const auto r = run_command(script("bench") + " --bin " + lq::test::tool_dir() + " --out " + dir +
                             " --tools normals,smooth -S 5% " + lq::test::test_data(kMesh + ".off"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(dir + "/bench.csv");
  ASSERT_EQ(rows.size(), 5u) << lq::test::file_text(dir + "/bench.csv");  // header, baseline, gaussian, diffusion, smooth
  const auto& h = rows[0];
  auto col = [&](const std::string& name) { return size_t(std::find(h.begin(), h.end(), name) - h.begin()); };
  EXPECT_EQ(rows[1][col("tool")], "baseline (read+write)");
  EXPECT_EQ(rows[1][col("x_base")], "1");
  for (size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][col("status")], "ok") << rows[k][col("tool")];
    EXPECT_GT(std::stod(rows[k][col("wall")]), 0.0) << rows[k][col("tool")];
    EXPECT_GT(std::stod(rows[k][col("peak_mb")]), 1.0) << rows[k][col("tool")];
    EXPECT_EQ(rows[k][col("faces")], "2496");
  }
}

// ---- lq-smooth ---------------------------------------------------------------------------------

std::string smooth() { return lq::test::tool_path("lq-smooth"); }

TEST(LqSmooth, WritesObjAndPlyWithTheInputsConnectivity) {
  const std::string dir = lq::test::temp_dir("smooth-e2e");
  const std::string in = lq::test::test_data(kMesh + ".off");
  const auto original = lq::formats::read_mesh(in);
  for (const char* ext : {".obj", ".ply"}) {
    const std::string out = dir + "/smoothed" + ext;
    const auto r = run_command(smooth() + " " + in + " -o " + out + " --iterations 30 --weights cotan");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto m = lq::formats::read_mesh(out);
    EXPECT_EQ(m.mesh.n_vertices(), original.mesh.n_vertices()) << ext;
    EXPECT_EQ(m.mesh.n_faces(), original.mesh.n_faces()) << ext;
    // Smoothing shrinks a closed surface a little but keeps it in place.
    const double d0 = lq::bounding_box_diagonal(original.mesh), d1 = lq::bounding_box_diagonal(m.mesh);
    EXPECT_LT(d1, d0) << ext;
    EXPECT_GT(d1, 0.7 * d0) << ext;
  }
  // 0 iterations copies the positions exactly (17 significant digits in OBJ, doubles in PLY).
  ASSERT_EQ(run_command(smooth() + " " + in + " -o " + dir + "/copy.obj --iterations 0").exit_code, 0);
  const auto copy = lq::formats::read_mesh(dir + "/copy.obj");
  for (const auto v : original.mesh.vertices())
    ASSERT_EQ(copy.mesh.point(v), original.mesh.point(v)) << "vertex " << v.idx();
}

TEST(LqSmooth, BadInputExitsThreeWithNoOutput) {
  const std::string dir = lq::test::temp_dir("smooth-bad");
  const std::string bad = dir + "/broken.obj";
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
  const std::string out_dir = dir + "/out";
  fs::create_directories(out_dir);
  struct Case {
    std::string args, message;
  };
  const std::string good = lq::test::test_data(kMesh + ".off");
  for (const Case& c : {Case{bad + " -o " + out_dir + "/x.obj --iterations 3", "broken.obj"},
                        Case{dir + "/missing.obj -o " + out_dir + "/x.obj --iterations 3", "missing.obj"},
                        Case{good + " -o " + out_dir + "/x.stl --iterations 3", "x.stl"},
                        Case{good + " -o " + out_dir + "/x.obj --iterations 3 --lambda 1.5", "--lambda"},
                        Case{good + " -o " + out_dir + "/x.obj --iterations -2", "--iterations"}}) {
    const auto r = run_command(smooth() + " " + c.args);
    EXPECT_EQ(r.exit_code, 3) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("lq-smooth: error:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_TRUE(lq::test::directory_empty(out_dir)) << c.args;
  }
  EXPECT_EQ(run_command(smooth() + " " + good + " -o " + out_dir + "/x.obj --iterations 3 --weights magic").exit_code,
            2);
  EXPECT_EQ(run_command(smooth() + " " + good + " -o " + out_dir + "/x.obj").exit_code, 2) << "--iterations is required";
  EXPECT_EQ(run_command(smooth() + " " + good + " -o /nonexistent-dir/x.obj --iterations 3").exit_code, 4);
}

}  // namespace
