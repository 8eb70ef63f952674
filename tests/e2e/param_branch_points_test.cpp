// End-to-end test of lq-param's branch-point figures (param/map_validity.h) and of
// --branch-points-invalid: the real tools on the demo mesh, read through their sidecars.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"

namespace {

TEST(LqParam, SidecarCountsBranchPointsAndTheFlagNeverWritesMoreInvalidElements) {
  const lq::test::DemoFieldStage demo = lq::test::demo_field_stage("param-branch-points");
  ASSERT_EQ(demo.run.exit_code, 0) << demo.run.err;
  const std::string& stem = demo.stem;
  auto r = lq::test::param_stage(stem, "plain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = lq::test::param_stage(stem, "norepair", "--no-repair");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = lq::test::param_stage(stem, "", "--branch-points-invalid");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json plain = lq::test::read_json(stem + ".plain.param.json");
  const nlohmann::json norepair = lq::test::read_json(stem + ".norepair.param.json")["stats"];
  const nlohmann::json judged = lq::test::read_json(stem + ".param.json");
  EXPECT_EQ(plain["parameters"]["param"]["branch_points_invalid"], false) << "off by default";
  EXPECT_EQ(judged["parameters"]["param"]["branch_points_invalid"], true);
  for (const char* key : {"branch_vertices", "branch_vertices_boundary", "branch_vertices_rounded",
                          "winding_unjudged_vertices"}) {
    ASSERT_TRUE(plain["stats"].contains(key)) << key;
    EXPECT_GE(plain["stats"][key].get<int>(), 0) << key;
  }
  EXPECT_FALSE(plain["stats"]["repair_undone_for_branch_points"].get<bool>()) << "only the flag undoes";
  EXPECT_LE(plain["stats"]["branch_vertices_boundary"].get<int>(), plain["stats"]["branch_vertices"].get<int>());
  // Without the repair the rounded map is the written one.
  EXPECT_EQ(norepair["branch_vertices_rounded"], norepair["branch_vertices"]);
  EXPECT_EQ(plain["stats"]["branch_vertices_rounded"], norepair["branch_vertices"]);
  // With the flag the written map has no more unintended folds and branch points than rounding left.
  const nlohmann::json& s = judged["stats"];
  EXPECT_LE(s["flipped_other"].get<int>() + s["branch_vertices"].get<int>(),
            norepair["flipped_other"].get<int>() + norepair["branch_vertices"].get<int>());
  EXPECT_LT(s["max_constraint_residual"].get<double>(), 1e-9) << "an integer-grid map all the same";
}

}  // namespace
