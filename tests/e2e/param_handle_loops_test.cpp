// lq-param --handle-loops on a torus whose tube is a few s around (the size of the handle the
// shared fertility mesh loses at 5%): the sidecar names both loops and the meridian's length in
// units of s, and the four real stages keep the handle.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "e2e_support.h"
#include "implicit_meshes.h"
#include "test_meshes.h"

namespace {

TEST(ParamHandleLoops, ThinTorusReportsItsMeridianAndKeepsItsGenus) {
  const double R = 0.55, r = 0.25, s = 0.45;  // meridian 2πr ≈ 3.5 s
  const std::string dir = lq::test::temp_dir("param-handle-loops");
  const std::string in = dir + "/torus.obj", out = dir + "/torus";
  lq::test::write_obj(lq::test::mesh_soup(lq::test::make_torus(R, r, 155, 60)), in);
  auto tool = [](const char* t) { return lq::test::tool_path(t); };
  std::ostringstream cmd;
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply --target-edge-length " << s << " && "
      << tool("lq-field") << " -q " << out << ".normals.ply -o " << out << ".field.ply && " << tool("lq-param")
      << " -q --handle-loops " << out << ".field.ply -o " << out << ".param.ply && " << tool("lq-extract") << " -q "
      << out << ".param.ply -o " << out << ".quads.obj";
  const auto run = lq::test::run_command(cmd.str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json p = lq::test::read_json(out + ".param.json");
  EXPECT_EQ(p["parameters"]["param"]["handle_loops"], true);
  EXPECT_EQ(p["stats"]["handle_loops"], 2);
  const double meridian = 2 * M_PI * r / s;
  // A dual loop zig-zags through face centroids: an upper bound of the geodesic.
  EXPECT_GT(p["stats"]["handle_loop_shortest_over_s"].get<double>(), 0.95 * meridian);
  EXPECT_LT(p["stats"]["handle_loop_shortest_over_s"].get<double>(), 1.5 * meridian);
  // Each loop on its own, shortest first: the meridian of a torus whose field has no holonomy
  // wraps the map a few whole grid units, its (u,v) path at least as long as its period.
  const nlohmann::json& list = p["stats"]["handle_loop_list"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_DOUBLE_EQ(list[0]["length_over_s"].get<double>(), p["stats"]["handle_loop_shortest_over_s"].get<double>());
  EXPECT_LE(list[0]["length_over_s"].get<double>(), list[1]["length_over_s"].get<double>());
  EXPECT_EQ(list[0]["rotation"], 0);
  const double tu = list[0]["translation"][0], tv = list[0]["translation"][1];
  EXPECT_EQ(tu, std::round(tu));
  EXPECT_EQ(tv, std::round(tv));
  EXPECT_GE(std::hypot(tu, tv), 2.0);
  EXPECT_GE(list[0]["uv_length"].get<double>(), std::hypot(tu, tv) - 1e-9);
  EXPECT_GT(list[0]["faces"].get<int>(), 0);
  const nlohmann::json q = lq::test::read_json(out + ".quads.json")["stats"];
  EXPECT_EQ(q["genus_input"], 1);
  EXPECT_EQ(q["genus_output"], 1);
  EXPECT_EQ(q["other_faces"], 0);
  EXPECT_EQ(q["output"]["closed"], true);
}

TEST(ParamHandleLoops, NotSearchedUnlessAsked) {
  const std::string dir = lq::test::temp_dir("param-handle-loops-off");
  const std::string in = dir + "/torus.obj", out = dir + "/torus";
  lq::test::write_obj(lq::test::mesh_soup(lq::test::make_torus(0.55, 0.25, 60, 24)), in);
  auto tool = [](const char* t) { return lq::test::tool_path(t); };
  std::ostringstream cmd;
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply --target-edge-length 0.3 && "
      << tool("lq-field") << " -q " << out << ".normals.ply -o " << out << ".field.ply && " << tool("lq-param")
      << " -q " << out << ".field.ply -o " << out << ".param.ply";
  const auto run = lq::test::run_command(cmd.str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json p = lq::test::read_json(out + ".param.json");
  EXPECT_EQ(p["stats"]["handle_loops"], 0);
  EXPECT_EQ(p["parameters"]["param"]["handle_loops"], false);
}

}  // namespace
