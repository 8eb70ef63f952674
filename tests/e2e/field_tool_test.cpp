// End-to-end tests of lq-field's cone and feature handling and of the warnings a broken result
// carries to the batch summary.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "implicit_meshes.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;
using lq::test::tool_path;

namespace {

// lq-normals then lq-field on `mesh`; returns lq-field's result.
lq::test::CommandResult normals_and_field(const std::string& mesh, const std::string& out, const std::string& normals_flags,
                                          const std::string& field_flags) {
  auto r = run_command(tool_path("lq-normals") + " -q " + mesh + " -o " + out + ".normals.ply " + normals_flags);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return run_command(tool_path("lq-field") + " -q " + out + ".normals.ply -o " + out + ".field.ply " + field_flags);
}

TEST(FieldTool, FandiskKeepsAllButItsConflictingFeatureEdgesAndItsMapIsClean) {
  const std::string mesh = lq::test::shared_data("fandisk.off");
  ASSERT_TRUE(fs::exists(mesh)) << mesh << " is missing: the shared data must be present";
  const std::string dir = lq::test::temp_dir("field-fandisk");
  auto r = normals_and_field(mesh, dir + "/fandisk", "--relative-edge-length 0.02", "--alignment features");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json field = lq::test::read_json(dir + "/fandisk.field.json")["stats"];
  const int given = field["feature_edges"];
  // 697 sharp edges; the one branch that turns back where a crease fades (a wedge no map can follow)
  // is dropped before the field aligns to it.
  EXPECT_EQ(field["feature_spurs_dropped"], 1);
  EXPECT_GE(given + field["feature_spur_edges_dropped"].get<int>(), 696);
  EXPECT_GE(given, 680);
  r = run_command(tool_path("lq-param") + " -q " + dir + "/fandisk.field.ply -o " + dir + "/fandisk.param.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json param = lq::test::read_json(dir + "/fandisk.param.json");
  EXPECT_EQ(param["stats"]["feature_edges_given"], given);
  const int kept = param["stats"]["feature_edges_kept"];
  EXPECT_GE(kept, given - 1) << "only the conflicting edges may go: " << param["warnings"].dump();
  int dropped = 0;
  for (const auto& w : param["warnings"]) dropped += w.get<std::string>().find("dropped") != std::string::npos;
  EXPECT_EQ(dropped, given - kept) << "each dropped edge is named with its reason: " << param["warnings"].dump();
  // The feature-aligned map folds less than 1% of the faces (the spur folded 1.1% of them).
  const int faces = 14454;
  EXPECT_LT(param["stats"]["repair_flipped_other_before"].get<int>(), faces / 100) << "unintended flips of the rounded map";
  EXPECT_LT(param["stats"]["flipped_other"].get<int>(), faces / 100);
  r = run_command(tool_path("lq-extract") + " -q " + dir + "/fandisk.param.ply -o " + dir + "/fandisk.quads.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json quads = lq::test::read_json(dir + "/fandisk.quads.json")["stats"];
  EXPECT_EQ(quads["genus_output"], 0);
  EXPECT_EQ(quads["manifold"], true);
  EXPECT_EQ(quads["boundary_edges"], 0) << "no face dropped: the features did not fold the map";
}

TEST(FieldTool, CubeCornersAreFarApartAndTheResultIsClean) {
  const std::string dir = lq::test::temp_dir("field-cube");
  lq::test::write_obj(lq::test::mesh_soup(lq::test::make_cube(6)), dir + "/cube.obj");
  const auto r = normals_and_field(dir + "/cube.obj", dir + "/cube", "--relative-edge-length 0.2", "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const nlohmann::json st = lq::test::read_json(dir + "/cube.field.json")["stats"];
  EXPECT_EQ(st["singularity_count"], 8);
  EXPECT_EQ(st["cones_below_spacing"], 0);
  EXPECT_GT(st["nearest_cone_min"].get<double>(), 1.0) << "cube corners are 1 apart, s = 0.2 x sqrt(3)";
  ASSERT_TRUE(st["warnings"].is_array());
  EXPECT_TRUE(st["warnings"].empty()) << st["warnings"].dump();
}

TEST(FieldTool, CloseConePairsAreJudgedAndTheUnforcedOnesMoved) {
  const std::string dir = lq::test::temp_dir("field-unforced");
  lq::TriMesh m = lq::test::make_icosphere(4);
  lq::test::displace_randomly(m, 0.03, 1);
  lq::test::write_obj(lq::test::mesh_soup(m), dir + "/noisy.obj");
  // sigma = 0 (stock MIQ) on a noisy sphere, s = 0.3 of the diagonal: the noise holds two of its eight
  // cones closer than s, and their neighbourhood has less curvature than their index.
  auto r = normals_and_field(dir + "/noisy.obj", dir + "/off", "--relative-edge-length 0.3 --sigma 0",
                             "--no-move-unforced-cones");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json off = lq::test::read_json(dir + "/off.field.json");
  const nlohmann::json& st = off["stats"];
  EXPECT_EQ(off["parameters"]["field"]["move_unforced_cones"], false);
  ASSERT_TRUE(st["close_cone_pairs"].is_array());
  int forced = 0;
  for (const auto& p : st["close_cone_pairs"]) {
    EXPECT_LT(p["distance"].get<double>(), 1.0) << p.dump();
    ASSERT_EQ(p["vertices"].size(), 2u);
    EXPECT_GE(p["cluster_cones"].get<int>(), 2);
    forced += p["forced"].get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(st["close_cone_pairs_forced"], forced);
  EXPECT_LE(st["cones_below_spacing_unforced"].get<int>(), st["cones_below_spacing"].get<int>());
  ASSERT_GT(st["cones_below_spacing_unforced"].get<int>(), 0) << "the noise must leave unforced pairs";
  EXPECT_EQ(st["cones_moved_unforced"], 0);

  r = run_command(tool_path("lq-field") + " -q " + dir + "/off.normals.ply -o " + dir + "/on.field.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json on = lq::test::read_json(dir + "/on.field.json");
  EXPECT_EQ(on["parameters"]["field"]["move_unforced_cones"], true);
  EXPECT_GT(on["stats"]["cones_moved_unforced"].get<int>(), 0);
  EXPECT_LT(on["stats"]["cones_below_spacing_unforced"].get<int>(), st["cones_below_spacing_unforced"].get<int>());
  EXPECT_EQ(on["stats"]["index_sum"], st["index_sum"]);
  EXPECT_EQ(on["stats"]["singularity_count"], st["singularity_count"]) << "moves keep every cone";
}

TEST(FieldTool, CrowdedConesWarnEvenWithQuietAndTheSummarySaysDegraded) {
  const std::string dir = lq::test::temp_dir("field-crowded");
  lq::TriMesh m = lq::test::make_icosphere(4);
  lq::test::displace_randomly(m, 0.03, 1);
  lq::test::write_obj(lq::test::mesh_soup(m), dir + "/noisy.obj");
  // sigma = 0 (stock MIQ) scatters cones; without cancellation many sit closer than s.
  const auto r = normals_and_field(dir + "/noisy.obj", dir + "/noisy", "--relative-edge-length 0.15 --sigma 0",
                                   "--cone-spacing 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("lq-field: warning: "), std::string::npos) << "stderr with -q: " << r.err;
  const nlohmann::json st = lq::test::read_json(dir + "/noisy.field.json")["stats"];
  ASSERT_FALSE(st["warnings"].empty());
  EXPECT_NE(st["warnings"][0].get<std::string>().find("closer than the spacing"), std::string::npos);
  EXPECT_GT(st["cones_below_spacing"].get<int>(), 0.05 * st["singularity_count"].get<int>());

  // The summary: every stage output present and fresh, the field's sidecar has a warning.
  for (const char* f : {"noisy.param.ply", "noisy.quads.obj"}) std::ofstream(dir + "/" + f) << "x\n";
  const auto s = run_command(fs::canonical(lq::test::test_data("../../scripts/batch-summary")).string() + " " + dir +
                             " " + dir + "/noisy.obj");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("| noisy.obj | degraded |"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("field: "), std::string::npos) << "the first warning is listed: " << s.out;
}

}  // namespace
