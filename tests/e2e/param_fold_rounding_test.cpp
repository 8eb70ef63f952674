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
  const lq::test::DemoFieldStage demo = lq::test::demo_field_stage("param-fold-rounding");
  ASSERT_EQ(demo.run.exit_code, 0) << demo.run.err;
  const std::string& stem = demo.stem;
  auto r = lq::test::param_stage(stem, "plain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = lq::test::param_stage(stem, "", "--separate-cones --fold-aware-rounding");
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
