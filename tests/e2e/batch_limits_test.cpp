// End-to-end tests of Makefile.pipeline's per-stage limits (TIMEOUT=, MEMORY=) and of what a
// batch reports about them: a stage stopped by a limit is "timeout"/"memory" in its run record
// and in the summary, not a crash, and leaves no output, sidecar or write temporary behind.
//
// The time limit is tested with a stand-in field stage that writes a temporary and then sleeps;
// the memory limit with the real lq-field under an address space far smaller than any run needs
// (the loader, libgomp or the allocator fails first; each is told apart from a plain failure).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

const std::string kMesh = "bumpy_small_2k";

// A field stage that starts its atomic write (OUT.tmp-PID) and then never finishes.
std::string write_sleeping_stage(const std::string& dir) {
  const std::string path = dir + "/sleeping-stage";
  std::ofstream(path) << "#!/bin/sh\n"
                         "while [ \"$1\" = -q ]; do shift; done\n"
                         "out=$3; echo partial > \"$out.tmp-$$\"; exec sleep 120\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

std::string make_cmd(const std::string& dir, const std::string& args) {
  return "make --no-print-directory -f " + lq::test::pipeline_makefile() + " BIN=" + lq::test::tool_dir() + " OUT=" + dir + "/out S=5% " + args;
}

// Every file of OUT whose name starts with `prefix` (hidden files included).
std::vector<std::string> files_of(const std::string& out, const std::string& prefix) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().filename().string().rfind(prefix, 0) == 0) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(PipelineLimits, AStageOverTimeoutIsStoppedReportedAndLeavesNothing) {
  const std::string dir = lq::test::temp_dir("limits-timeout");
  const std::string in = lq::test::test_data(kMesh + ".off");
  const std::string out = dir + "/out";
  const auto r = run_command("timeout 100 " + make_cmd(dir, "IN=" + in + " TIMEOUT=2 FIELD_TOOL=" + write_sleeping_stage(dir)));
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("field timeout: stopped after 2 s (TIMEOUT=2"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out + "/" + kMesh + ".normals.ply")) << "the stage before it ran";
  EXPECT_EQ(files_of(out, kMesh + ".field"), std::vector<std::string>{})
      << "no field output, sidecar or temporary may be left";
  const nlohmann::json rec = lq::test::read_json(out + "/." + kMesh + ".field.run.json");
  EXPECT_EQ(rec["status"], "timeout");
  EXPECT_EQ(rec["timeout_s"], 2.0);
  EXPECT_GE(rec["seconds"].get<double>(), 2.0);
  EXPECT_LT(rec["seconds"].get<double>(), 60.0) << "the stage was not stopped";
  EXPECT_EQ(lq::test::read_json(out + "/." + kMesh + ".normals.run.json")["status"], "ok");
  EXPECT_GT(lq::test::read_json(out + "/." + kMesh + ".normals.run.json")["peak_rss_mb"].get<double>(), 0.0);
}

TEST(PipelineLimits, AStageOverMemoryIsReportedAsMemoryInTheBatchSummary) {
  const std::string dir = lq::test::temp_dir("limits-memory");
  const std::string meshes = dir + "/meshes";
  fs::create_directories(meshes);
  fs::copy_file(lq::test::test_data(kMesh + ".off"), meshes + "/a.off");
  // lq-normals first without a limit, so that the limit below applies to lq-field.
  auto r = run_command(make_cmd(dir, "IN=" + meshes + "/a.off " + dir + "/out/a.normals.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(make_cmd(dir, "-j2 batch THUMBNAILS= BATCH_STATS= MEMORY=24M DIR=" + meshes));
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("| a.off | memory: field |"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("MEMORY=24 MB address-space limit"), std::string::npos) << r.out;
  EXPECT_EQ(files_of(dir + "/out", "a.field"), std::vector<std::string>{});
  const nlohmann::json rec = lq::test::read_json(dir + "/out/.a.field.run.json");
  EXPECT_EQ(rec["status"], "memory");
  EXPECT_EQ(rec["memory_mb"], 24);
  EXPECT_NE(lq::test::file_text(dir + "/out/a.log").find("run-stage: field memory:"), std::string::npos) << lq::test::file_text(dir + "/out/a.log");
}

TEST(PipelineLimits, ALimitThatIsNotANumberIsRefusedBeforeAnythingRuns) {
  const std::string dir = lq::test::temp_dir("limits-refused");
  const std::string in = lq::test::test_data(kMesh + ".off");
  for (const std::string bad : {"TIMEOUT='1;touch x'", "MEMORY=4X", "TIMEOUT=-1"}) {
    const auto r = run_command(make_cmd(dir, "IN=" + in + " " + bad));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.err.find("refused"), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out")) << bad << ": nothing may run";
  }
}

TEST(PipelineLimits, WithinTheLimitsTheRunIsUnchangedAndRecordsTimeAndMemory) {
  const std::string dir = lq::test::temp_dir("limits-ok");
  const std::string in = lq::test::test_data(kMesh + ".off");
  // No tool of a sanitizer build runs under an address-space limit (lq::test::sanitized_build()).
  const bool limited = !lq::test::sanitized_build();
  if (!limited) lq::test::note_sanitized("the run has no MEMORY= limit; the time limit and the records are checked");
  const auto r = run_command(make_cmd(dir, "IN=" + in + " RELAX=0 TIMEOUT=600" + std::string(limited ? " MEMORY=8G" : "")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/" + kMesh + ".quads.obj"));
  for (const char* stage : {"normals", "field", "param", "extract"}) {
    const nlohmann::json rec = lq::test::read_json(dir + "/out/." + kMesh + "." + stage + ".run.json");
    EXPECT_EQ(rec["status"], "ok") << stage;
    EXPECT_EQ(rec["timeout_s"], 600.0) << stage;
    if (limited)
      EXPECT_EQ(rec["memory_mb"], 8192) << stage;
    else
      EXPECT_TRUE(rec["memory_mb"].is_null()) << stage;
    EXPECT_GT(rec["seconds"].get<double>(), 0.0) << stage;
  }
  // A changed limit is not a changed command: nothing re-runs.
  const auto again = run_command(make_cmd(dir, "IN=" + in + " RELAX=0 TIMEOUT=300"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out.find("lq-"), std::string::npos) << again.out;
}
