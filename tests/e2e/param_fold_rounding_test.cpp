// End-to-end test of lq-param --fold-aware-rounding (with --separate-cones): the real tools on the
// demo mesh, against the default rounding, compared through their sidecars.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "test_meshes.h"

using lq::test::run_command;
using lq::test::tool_path;

namespace {

TEST(LqParam, FoldAwareRoundingIsOffByDefaultAndGivesAValidMapWhenAsked) {
  const std::string dir = lq::test::temp_dir("param-fold-rounding");
  const std::string stem = dir + "/bumpy";
  auto r = lq::test::field_stage(lq::test::test_data("bumpy_small_2k.off"), stem, "--relative-edge-length 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string param = tool_path("lq-param") + " -q " + stem + ".field.ply -o ";
  r = run_command(param + stem + ".plain.param.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(param + stem + ".param.ply --separate-cones --fold-aware-rounding");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json plain = lq::test::read_json(stem + ".plain.param.json");
  const nlohmann::json aware = lq::test::read_json(stem + ".param.json");
  EXPECT_EQ(plain["parameters"]["param"]["fold_aware_rounding"], false);
  EXPECT_EQ(aware["parameters"]["param"]["fold_aware_rounding"], true);
  EXPECT_EQ(plain["stats"]["fold_rejections"], 0) << "off by default";
  EXPECT_GE(aware["stats"]["fold_rejections"].get<int>(), 0);
  const nlohmann::json& s = aware["stats"];
  EXPECT_LT(s["max_constraint_residual"].get<double>(), 1e-9) << "an integer-grid map all the same";
  EXPECT_EQ(s["flipped_other"], 0) << "no unintended fold left after the repair";
  EXPECT_EQ(s["cones_on_one_point"], 0);

  r = run_command(tool_path("lq-extract") + " -q " + stem + ".param.ply -o " + stem + ".quads.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json q = lq::test::read_json(stem + ".quads.json")["stats"];
  EXPECT_EQ(q["other_faces"], 0) << "all quads";
  EXPECT_EQ(q["boundary_edges"], 0) << "closed, as the input";
  EXPECT_EQ(q["genus_output"], q["genus_input"]);
}

}  // namespace
