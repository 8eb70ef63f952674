// Tests of the six *_json.h writers of sidecar `stats`: the values that are derived on the way
// (quarter turns to indices, histograms to string keys, positions to arrays, infinities to null,
// the repair's prefix) have known answers, and every key they write is documented in
// formats/README.md, as their headers promise.
#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "e2e_support.h"
#include "lq/formats/edge_length_by_sizing_json.h"
#include "lq/formats/extract_stats_json.h"
#include "lq/formats/field_stats_json.h"
#include "lq/formats/normals_stats_json.h"
#include "lq/formats/param_stats_json.h"
#include "lq/formats/quality_json.h"
#include "test_meshes.h"

namespace lq::formats {
namespace {

// Every `word` (or word of a `a b c` group) in backticks of formats/README.md, outside the
// fenced examples (whose ``` fences would pair the backticks wrongly).
const std::set<std::string>& documented_keys() {
  static const std::set<std::string> keys = [] {
    const std::string readme = test::file_text(test::test_data("../../formats/README.md"));
    EXPECT_FALSE(readme.empty()) << "formats/README.md not found";
    const std::string text = std::regex_replace(readme, std::regex("```[^`]*```"), "");
    std::set<std::string> k;
    const std::regex code("`([^`]+)`"), word("[A-Za-z_][A-Za-z_0-9]*");
    for (auto m = std::sregex_iterator(text.begin(), text.end(), code); m != std::sregex_iterator(); ++m) {
      const std::string inside = (*m)[1];
      for (auto w = std::sregex_iterator(inside.begin(), inside.end(), word); w != std::sregex_iterator(); ++w)
        k.insert(w->str());
    }
    return k;
  }();
  return keys;
}

// The object keys of `j` and of every object inside it, except the keys that are data (numbers
// of a histogram: "4", "-0.250000").
void collect_keys(const nlohmann::json& j, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (!std::regex_match(key, std::regex("-?[0-9.]+"))) out.insert(key);
      collect_keys(value, out);
    }
  } else if (j.is_array()) {
    for (const auto& value : j) collect_keys(value, out);
  }
}

::testing::AssertionResult all_keys_documented(const nlohmann::json& j) {
  std::set<std::string> keys;
  collect_keys(j, keys);
  std::string missing;
  for (const std::string& k : keys)
    if (!documented_keys().count(k)) missing += " " + k;
  if (missing.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "keys not in formats/README.md:" << missing;
}

TEST(StatsJson, FieldStatsTurnQuartersIntoIndicesAndCountForcedPairs) {
  FieldStats st;
  st.singularities_by_quarters = {{1, 8}, {-1, 2}};
  st.index_sum_quarters = 6;
  ClosePair forced;
  forced.a = 3;
  forced.b = 9;
  forced.quarters = 2;
  forced.cluster_quarters = 3;
  forced.forced = true;
  ClosePair free = forced;
  free.forced = false;
  free.quarters = 0;
  st.close_pairs = {forced, free};
  const nlohmann::json j = field_stats_json(st);
  EXPECT_EQ(j["index_sum"], 1.5);
  EXPECT_EQ(j["singularities_by_index"], (nlohmann::json{{"0.250000", 8}, {"-0.250000", 2}}));
  EXPECT_EQ(j["close_cone_pairs_forced"], 1);
  ASSERT_EQ(j["close_cone_pairs"].size(), 2u);
  EXPECT_EQ(j["close_cone_pairs"][0]["vertices"], (nlohmann::json{3, 9}));
  EXPECT_EQ(j["close_cone_pairs"][0]["index_sum"], 0.5);
  EXPECT_EQ(j["close_cone_pairs"][0]["cluster_index_sum"], 0.75);
  EXPECT_EQ(j["close_cone_pairs"][1]["forced"], false);
  EXPECT_TRUE(all_keys_documented(j));
}

TEST(StatsJson, SingularitiesCarryTheirVertexPosition) {
  const TriMesh mesh = test::make_grid(2, 2, 2.0, 2.0);
  CrossField field;
  field.singularities = {{4, -1}, {0, 2}};
  const nlohmann::json j = singularities_json(mesh, field);
  ASSERT_EQ(j.size(), 2u);
  const auto p = mesh.point(VertexHandle(4));
  EXPECT_EQ(j[0]["vertex"], 4);
  EXPECT_EQ(j[0]["index"], -0.25);
  EXPECT_EQ(j[0]["position"], (nlohmann::json{p[0], p[1], p[2]}));
  EXPECT_EQ(j[1]["index"], 0.5);
  EXPECT_TRUE(all_keys_documented(j));
}

TEST(StatsJson, ParamStatsPrefixTheRepairsFigures) {
  ParamStats st;
  st.flipped = 7;
  st.degenerate = 3;
  st.warnings = {"w"};
  st.repair.accepted = true;
  st.repair.bad_before = 11;
  st.repair.bad_after = 2;
  st.repair.unintended_after = 1;
  const nlohmann::json j = param_stats_json(st);
  EXPECT_EQ(j["flipped"], 7);
  EXPECT_EQ(j["degenerate"], 3) << "ParamStats::degenerate reaches the sidecar";
  EXPECT_EQ(j["warnings"], (nlohmann::json{"w"}));
  EXPECT_EQ(j["repair_accepted"], true);
  EXPECT_EQ(j["repair_bad_before"], 11);
  EXPECT_EQ(j["repair_bad_after"], 2);
  EXPECT_EQ(j["repair_flipped_other_after"], 1);
  EXPECT_FALSE(j.contains("accepted")) << "the repair's figures are prefixed";
  EXPECT_TRUE(all_keys_documented(j));
}

TEST(StatsJson, NormalsStatsNestTheReadReport) {
  InputMesh in;
  in.mesh = test::make_grid(3, 2);
  in.report.format = "obj";
  in.report.faces_reoriented = 5;
  in.report.euler_characteristic = 1;
  NormalFilterStats st;
  st.flipped_faces = 4;
  st.threads = 2;
  const nlohmann::json j = normals_stats_json(in, 1.5, st);
  EXPECT_EQ(j["vertices"], 12);
  EXPECT_EQ(j["faces"], 12);
  EXPECT_EQ(j["bbox_diagonal"], 1.5);
  EXPECT_EQ(j["euler_characteristic"], 1);
  EXPECT_EQ(j["flipped_faces"], 4);
  EXPECT_EQ(j["threads_used"], 2);
  EXPECT_EQ(j["input_report"]["format"], "obj");
  EXPECT_EQ(j["input_report"]["faces_reoriented"], 5);
  EXPECT_EQ(j["input_report"], read_report_json(in.report));
  EXPECT_TRUE(all_keys_documented(j));
}

TEST(StatsJson, ExtractStatsWritePositionsAsArraysAndSizesAsKeys) {
  ExtractStats st;
  st.faces_by_size = {{4, 10}, {3, 1}};
  st.unclosed_face_positions = {Eigen::Vector3d(1, 2, 3)};
  st.dropped_face_positions = {Eigen::Vector3d(-1, 0, 0.5), Eigen::Vector3d(0, 0, 0)};
  st.traced_half_edges = 40;
  const nlohmann::json j = extract_stats_json(st);
  EXPECT_EQ(j["faces_by_size"], (nlohmann::json{{"3", 1}, {"4", 10}}));
  EXPECT_EQ(j["unclosed_faces"], (nlohmann::json{{1.0, 2.0, 3.0}}));
  EXPECT_EQ(j["dropped_faces"], (nlohmann::json{{-1.0, 0.0, 0.5}, {0.0, 0.0, 0.0}}));
  EXPECT_EQ(j["traced_half_edges"], 40);
  EXPECT_FALSE(j.contains("seconds")) << "the time is the sidecar's stats.seconds, written once";
  EXPECT_TRUE(all_keys_documented(j));
}

TEST(StatsJson, EdgeLengthBySizingKeepsTheRegionOrder) {
  EdgeLengthBySizing figures;
  SizingRegion a;
  a.asked = 0.1;
  a.edges = 5;
  SizingRegion b;
  b.asked = 0.4;
  b.achieved_mean = 0.38;
  b.edges = 2;
  figures.regions = {a, b};
  const nlohmann::json j = edge_length_by_sizing_json(figures);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["asked"], 0.1);
  EXPECT_EQ(j[0]["edges"], 5);
  EXPECT_EQ(j[1]["achieved_mean"], 0.38);
  EXPECT_TRUE(edge_length_by_sizing_json({}).empty());
  EXPECT_TRUE(all_keys_documented(j));
}

// JSON has no infinity: a distance that could not be measured (no samples) is null, not a number.
TEST(StatsJson, QualityWritesInfiniteDistancesAsNullAndHistogramsByKey) {
  QualityReport r;
  r.quads = 6;
  r.output.genus = 1;
  r.input.genus = 1;
  r.output.valence = {{4, 20}, {3, 2}};
  r.output.face_sizes = {{4, 6}};
  r.distance.output_to_input = 0.01;
  r.distance.input_to_output = std::numeric_limits<double>::infinity();
  r.distance.symmetric = std::numeric_limits<double>::infinity();
  const nlohmann::json j = quality_json(r, 0.2, "2% of the diagonal");
  EXPECT_EQ(j["target_edge_length"], 0.2);
  EXPECT_EQ(j["target_edge_length_source"], "2% of the diagonal");
  EXPECT_EQ(j["quads"], 6);
  EXPECT_EQ(j["genus_output"], 1);
  EXPECT_EQ(j["valence_histogram"], (nlohmann::json{{"3", 2}, {"4", 20}}));
  EXPECT_EQ(j["output"]["face_sizes"], (nlohmann::json{{"4", 6}}));
  EXPECT_EQ(j["hausdorff"]["output_to_input"], 0.01);
  EXPECT_TRUE(j["hausdorff"]["input_to_output"].is_null());
  EXPECT_TRUE(j["hausdorff"]["symmetric"].is_null());
  EXPECT_NO_THROW(j.dump()) << "the whole report serializes";
  EXPECT_TRUE(all_keys_documented(j));
}

}  // namespace
}  // namespace lq::formats
