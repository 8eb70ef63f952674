// --alignment both on a CAD part, end to end (issue 11): the mode a CAD user picks must give a map
// that keeps the features and does not fold, with curvature alignment yielding to the features.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "e2e_support.h"
#include "test_meshes.h"

namespace {

std::string tool(const std::string& name) { return lq::test::tool_path(name); }

// The four stages on fandisk with --alignment both at s = `relative` of the diagonal: at least
// `kept_percent` of the feature edges kept, few folds, an all-quad manifold mesh of genus 0.
void expect_features_kept_without_folds(const std::string& relative, int kept_percent) {
  const std::string in = lq::test::shared_data("fandisk.off");
  const std::string out = lq::test::temp_dir("feature-alignment-" + relative) + "/fandisk";
  std::ostringstream cmd;
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply --relative-edge-length " << relative
      << " && "
      << tool("lq-field") << " -q " << out << ".normals.ply -o " << out << ".field.ply --alignment both && "
      << tool("lq-param") << " -q " << out << ".field.ply -o " << out << ".param.ply && " << tool("lq-extract")
      << " -q " << out << ".param.ply -o " << out << ".quads.obj";
  const auto r = lq::test::run_command(cmd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json field = lq::test::read_json(out + ".field.json")["stats"];
  EXPECT_GT(field["curvature_faces"].get<int>(), 0) << "curvature alignment still acts away from the features";
  EXPECT_GT(field["curvature_faces_yielded"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(field["index_sum"].get<double>(), 2.0);

  const nlohmann::json param = lq::test::read_json(out + ".param.json")["stats"];
  const int faces = field["faces"].get<int>();
  EXPECT_LT(param["flipped_other"].get<int>(), faces / 100) << "unintended fold-overs after the repair";
  const int given = param["feature_edges_given"].get<int>();
  EXPECT_GT(given, 0);
  EXPECT_GE(100 * param["feature_edges_kept"].get<int>(), kept_percent * given) << "features lost";

  const nlohmann::json quads = lq::test::read_json(out + ".quads.json")["stats"];
  EXPECT_EQ(quads["genus_output"], 0);
  EXPECT_EQ(quads["manifold"], true);
  EXPECT_GE(quads["quad_fraction"].get<double>(), 0.99);
}

// At 2% one feature chain between two cones, through a saddle vertex, folds the map around it
// (3% of the faces): it is dropped, the rest kept.
TEST(FeatureAlignment, FandiskWithFeaturesAndCurvatureKeepsFeaturesWithoutFolds) {
  expect_features_kept_without_folds("0.02", 95);
}

// At 1% the features are consistent with the seams; a check that saw the gauge's pinned cone as
// a fractional combination of translations found them contradictory and dropped them all.
TEST(FeatureAlignment, FandiskAtOnePercentKeepsItsFeatures) { expect_features_kept_without_folds("0.01", 99); }

// fandisk with feature alignment alone (issue 11): the dihedral test finds 697 sharp edges; the
// spur of a crease that fades out beside another loses only its edges within s of that line (4 at 2%),
// and one edge in the middle of the chain between the two +1/4 corner cones 1274 and 1279 has an
// iso-line row that the seams' integers contradict. Everything else is kept, with no fold left and
// no hole in the quads.
void expect_fandisk_features_kept(const std::string& relative, const std::string& alignment, int min_kept) {
  const std::string in = lq::test::shared_data("fandisk.off");
  const std::string out = lq::test::temp_dir("feature-count-" + alignment + relative) + "/fandisk";
  std::ostringstream cmd;
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply --relative-edge-length " << relative
      << " && " << tool("lq-field") << " -q " << out << ".normals.ply -o " << out << ".field.ply --alignment "
      << alignment << " && " << tool("lq-param") << " -q " << out << ".field.ply -o " << out << ".param.ply && "
      << tool("lq-extract") << " -q " << out << ".param.ply -o " << out << ".quads.obj";
  const auto r = lq::test::run_command(cmd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json field = lq::test::read_json(out + ".field.json")["stats"];
  EXPECT_EQ(field["feature_edges"].get<int>() + field["feature_spur_edges_dropped"].get<int>(), 697);
  const nlohmann::json param = lq::test::read_json(out + ".param.json")["stats"];
  EXPECT_GE(param["feature_edges_kept"].get<int>(), min_kept) << "of the 697 sharp edges";
  EXPECT_LT(param["flipped_other"].get<int>(), field["faces"].get<int>() / 100);
  const nlohmann::json quads = lq::test::read_json(out + ".quads.json")["stats"];
  EXPECT_EQ(quads["genus_output"], 0);
  EXPECT_EQ(quads["boundary_edges"], 0);
  EXPECT_EQ(quads["other_faces"], 0);
}

TEST(FeatureAlignment, FandiskKeepsAllButFiveOfItsFeatureEdges) {
  expect_fandisk_features_kept("0.02", "features", 692);
}

// At 5% with features and curvature, plain rounding folds 2% of the faces along the feature
// strips; rounding again judged by the folds gives a fold-free map that keeps the features.
TEST(FeatureAlignment, FandiskAtFivePercentWithBothKeepsFeaturesWithoutFolds) {
  expect_fandisk_features_kept("0.05", "both", 680);
}

}  // namespace
