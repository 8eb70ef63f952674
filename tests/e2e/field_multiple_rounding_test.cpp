// End-to-end test of lq-field --multiple-rounding: fewer rounding steps, the same index sum and
// a clean field; a threshold outside [0, 0.5] is refused without output.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;
using lq::test::tool_path;

namespace {

TEST(FieldMultipleRounding, FewerStepsSameIndexSumAndBadThresholdRefused) {
  const std::string dir = lq::test::temp_dir("field-multiple-rounding");
  const std::string mesh = lq::test::test_data("bumpy_small_2k.off");
  auto r = run_command(tool_path("lq-normals") + " -q " + mesh + " -o " + dir + "/m.normals.ply --relative-edge-length 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string field = tool_path("lq-field") + " -q " + dir + "/m.normals.ply -o ";
  r = run_command(field + dir + "/greedy.field.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(field + dir + "/multiple.field.ply --multiple-rounding 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json g = lq::test::read_json(dir + "/greedy.field.json");
  const nlohmann::json m = lq::test::read_json(dir + "/multiple.field.json");
  EXPECT_EQ(m["parameters"]["field"]["multiple_rounding"], 0.1);
  EXPECT_EQ(g["parameters"]["field"]["multiple_rounding"], 0.0);
  EXPECT_EQ(g["stats"]["rounding_steps"], g["stats"]["integer_variables"]) << "greedy: one jump per step";
  EXPECT_LT(m["stats"]["rounding_steps"].get<int>(), g["stats"]["rounding_steps"].get<int>() / 2);
  EXPECT_EQ(m["stats"]["index_sum"], g["stats"]["index_sum"]);
  EXPECT_TRUE(m["stats"]["warnings"].empty()) << m["stats"]["warnings"].dump();
  EXPECT_GE(m["stats"]["rounding_full_solves"].get<int>(), 2);

  r = run_command(field + dir + "/bad.field.ply --multiple-rounding 0.7");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--multiple-rounding"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.field.ply"));
}

}  // namespace
