// End-to-end test of lq-param's injectivity repair: the real tools on the demo mesh, with and
// without --no-repair, compared through their sidecars.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;
using lq::test::tool_path;

namespace {

TEST(LqParam, RepairIsOnByDefaultNeverWorseAndNoRepairSwitchesItOff) {
  const lq::test::DemoFieldStage demo = lq::test::demo_field_stage("param-repair");
  ASSERT_EQ(demo.run.exit_code, 0) << demo.run.err;
  const std::string& stem = demo.stem;
  auto r = lq::test::param_stage(stem, "plain", "--no-repair");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = lq::test::param_stage(stem, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json plain = lq::test::read_json(stem + ".plain.param.json");
  const nlohmann::json rep = lq::test::read_json(stem + ".param.json");
  EXPECT_EQ(plain["parameters"]["param"]["repair"], false);
  EXPECT_EQ(rep["parameters"]["param"]["repair"], true);
  const nlohmann::json& p = plain["stats"];
  const nlohmann::json& s = rep["stats"];
  for (const char* key : {"repair_accepted", "repair_bad_before", "repair_bad_after", "repair_flipped_other_before",
                          "repair_flipped_other_after", "repair_rounds", "repair_outer_iterations",
                          "repair_newton_iterations", "repair_region_vertices", "repair_epsilon", "repair_seconds"})
    EXPECT_TRUE(s.contains(key) && p.contains(key)) << key;
  EXPECT_EQ(p["repair_newton_iterations"], 0);
  EXPECT_EQ(p["repair_accepted"], false);
  // The repair starts from the map --no-repair writes and never makes it worse.
  EXPECT_EQ(s["repair_flipped_other_before"], p["flipped_other"]);
  EXPECT_EQ(s["repair_flipped_other_after"], s["flipped_other"]);
  EXPECT_LE(s["flipped_other"].get<int>(), p["flipped_other"].get<int>());
  EXPECT_LE(s["repair_bad_after"].get<int>(), s["repair_bad_before"].get<int>());
  EXPECT_LT(s["max_constraint_residual"].get<double>(), 1e-9);
  if (s["repair_accepted"] == false) {
    EXPECT_EQ(s["energy"], p["energy"]) << "not accepted: the rounded map";
  }

  r = run_command(tool_path("lq-extract") + " -q " + stem + ".param.ply -o " + stem + ".quads.obj");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(stem + ".quads.obj"));
}

}  // namespace
