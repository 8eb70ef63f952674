// Closed generated surfaces whose maps come out of lq-param without an unintended flip but with
// branch points next to -1/4 cones (a vertex whose (u,v) 1-ring winds around it twice, the cone
// itself at 90 degrees): the real stage tools must still give an all-quad, manifold, closed mesh
// of the input's genus (the extraction splits the 8-corner faces around the branch points).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <sstream>
#include <string>

#include "e2e_support.h"
#include "implicit_meshes.h"
#include "test_meshes.h"

namespace {

using lq::test::TriangleSoup;

struct Case {
  std::string name;
  std::function<TriangleSoup()> make;
  int genus;
  double s;  // target edge length, model units
};
std::string case_name(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BranchPointSurface : public ::testing::TestWithParam<Case> {};

TEST_P(BranchPointSurface, StagesGiveAClosedAllQuadMeshOfItsGenus) {
  const Case& c = GetParam();
  const std::string dir = lq::test::temp_dir("extract-branch-" + c.name);
  const std::string in = dir + "/" + c.name + ".obj", out = dir + "/" + c.name;
  lq::test::write_obj(c.make(), in);
  std::ostringstream cmd;
  auto tool = [](const char* t) { return lq::test::tool_path(t); };
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply --target-edge-length " << c.s << " && "
      << tool("lq-field") << " -q " << out << ".normals.ply -o " << out << ".field.ply && " << tool("lq-param")
      << " -q " << out << ".field.ply -o " << out << ".param.ply && " << tool("lq-extract") << " -q " << out
      << ".param.ply -o " << out << ".quads.obj";
  const auto r = lq::test::run_command(cmd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json q = lq::test::read_json(out + ".quads.json")["stats"];
  EXPECT_GT(q["quads"].get<int>(), 0);
  EXPECT_EQ(q["other_faces"], 0) << q["extraction"]["faces_by_size"];
  EXPECT_EQ(q["manifold"], true);
  EXPECT_EQ(q["output"]["closed"], true) << q["boundary_edges"] << " boundary edges";
  EXPECT_EQ(q["genus_input"], c.genus) << "the input is not the surface the test meant";
  EXPECT_EQ(q["genus_output"], c.genus);
  EXPECT_EQ(q["extraction"]["valence_two_vertices"], 0);
  EXPECT_TRUE(q["warnings"].empty()) << q["warnings"];
}

INSTANTIATE_TEST_SUITE_P(
    Extract, BranchPointSurface,
    ::testing::Values(
        Case{"grid_torus", [] { return lq::test::mesh_soup(lq::test::make_torus(0.55, 0.25, 155, 60)); }, 1, 0.15},
        Case{"two_handles_60", [] { return lq::test::sphere_with_handles(2, 60); }, 2, 0.15},
        Case{"two_handles_48", [] { return lq::test::sphere_with_handles(2, 48); }, 2, 0.2}),
    case_name);

}  // namespace
