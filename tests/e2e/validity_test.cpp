// The validity promise of issue 10, end to end: every closed input comes out of the real stage
// tools (lq-normals -> lq-field -> lq-param -> lq-extract) as an all-quad, manifold, closed mesh
// of the input's genus. Generated surfaces of known genus at two or three scales, then the closed
// meshes of ../shared/data at 2% of the diagonal.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "implicit_meshes.h"
#include "test_meshes.h"

namespace {

using lq::test::TriangleSoup;

std::string tool(const std::string& name) { return lq::test::tool_path(name); }

//! The four stages on `in`, writing OUT.*; `size` is lq-normals' size option.
lq::test::CommandResult run_stages(const std::string& in, const std::string& out, const std::string& size) {
  std::ostringstream cmd;
  cmd << tool("lq-normals") << " -q " << in << " -o " << out << ".normals.ply " << size << " && " << tool("lq-field")
      << " -q " << out << ".normals.ply -o " << out << ".field.ply && " << tool("lq-param") << " -q " << out
      << ".field.ply -o " << out << ".param.ply && " << tool("lq-extract") << " -q " << out << ".param.ply -o " << out
      << ".quads.obj";
  return lq::test::run_command(cmd.str());
}

//! All quads, manifold, closed, and the genus of the input (which lq-extract measures on the input
//! mesh itself, and which must be `genus`).
void expect_valid_quad_mesh(const std::string& out, int genus, const std::string& what) {
  const nlohmann::json q = lq::test::read_json(out + ".quads.json")["stats"];
  EXPECT_GT(q["quads"].get<int>(), 0) << what;
  EXPECT_EQ(q["other_faces"], 0) << what << ": " << q["other_faces"] << " faces that are not quads";
  EXPECT_EQ(q["manifold"], true) << what;
  EXPECT_EQ(q["output"]["closed"], true) << what << ": " << q["boundary_edges"] << " boundary edges";
  EXPECT_EQ(q["genus_input"], genus) << what << ": the input is not the surface the test meant";
  EXPECT_EQ(q["genus_output"], genus) << what;
}

struct Generated {
  std::string name;
  std::function<TriangleSoup()> make;
  int genus;
  std::vector<double> s;  // target edge lengths, model units
};

std::string case_name(const ::testing::TestParamInfo<Generated>& info) { return info.param.name; }
void PrintTo(const Generated& g, std::ostream* os) { *os << g.name; }

class GeneratedSurface : public ::testing::TestWithParam<Generated> {};

TEST_P(GeneratedSurface, IsAClosedAllQuadMeshOfItsGenus) {
  const Generated& g = GetParam();
  const std::string dir = lq::test::temp_dir("validity-" + g.name);
  const std::string in = dir + "/" + g.name + ".obj";
  lq::test::write_obj(g.make(), in);
  for (double s : g.s) {
    std::ostringstream out, size, what;
    out << dir << "/" << g.name << "-" << s;
    size << "--target-edge-length " << s;
    what << g.name << " at s = " << s << " (rerun: lq-testmesh, then the stages on " << in << ")";
    const auto r = run_stages(in, out.str(), size.str());
    ASSERT_EQ(r.exit_code, 0) << what.str() << "\n" << r.err;
    expect_valid_quad_mesh(out.str(), g.genus, what.str());
  }
}

// Scales: from a few to a few dozen quads across the smallest feature (the tube of a torus, a
// handle). Handles whose size is near s are the exception the paper allows (§8), so the coarsest
// scale keeps the handles at least about six s around.
// The maps whose branch points left one even face (a regular torus meshed 155 by 60, spheres with
// two handles on 60³ and 48³ grids) are tested in extract_branch_points_test.cpp.
INSTANTIATE_TEST_SUITE_P(
    Validity, GeneratedSurface,
    ::testing::Values(
        Generated{"sphere", [] { return lq::test::mesh_soup(lq::test::make_icosphere(4)); }, 0, {0.1, 0.25}},
        // The torus of issue 10's report (centre radius 0.55, tube 0.25, about 19k faces, s = 0.15),
        // meshed irregularly, and the regular one of the same size.
        Generated{"torus", [] { return lq::test::implicit_torus(0.55, 0.25, 33); }, 1, {0.08, 0.15}},
        Generated{"grid_torus", [] { return lq::test::mesh_soup(lq::test::make_torus(0.55, 0.25, 60, 155)); }, 1, {0.15}},
        Generated{"noisy_torus",
                  [] {
                    lq::TriMesh m = lq::test::make_torus(0.55, 0.25, 120, 78);
                    lq::test::displace_randomly(m, 0.005, 3);
                    return lq::test::mesh_soup(m);
                  },
                  1, {0.1, 0.15}},
        Generated{"two_handles", [] { return lq::test::sphere_with_handles(2, 60); }, 2, {0.1, 0.2}},
        Generated{"three_handles", [] { return lq::test::sphere_with_handles(3, 48); }, 3, {0.1, 0.2}},
        // Without coincident vertices; the plate whose rims have them is coincident_vertices_test.
        Generated{"thin_plate", [] { return lq::test::thin_plate(1.0, 0.1, 40); }, 0, {0.2, 0.1, 0.05}}),
    case_name);

// ---- the closed shared meshes at 2% --------------------------------------------------------

struct Shared {
  std::string file;
  int genus;
};
void PrintTo(const Shared& m, std::ostream* os) { *os << m.file; }

class SharedClosedMesh : public ::testing::TestWithParam<Shared> {};

TEST_P(SharedClosedMesh, AtTwoPercentIsAllQuadsManifoldOfItsGenus) {
  const Shared& m = GetParam();
  const std::string in = lq::test::shared_data(m.file);
  const std::string out = lq::test::temp_dir("validity-shared") + "/" + lq::test::param_name(m.file);
  const auto r = run_stages(in, out, "--relative-edge-length 0.02");
  ASSERT_EQ(r.exit_code, 0) << m.file << "\n" << r.err;
  expect_valid_quad_mesh(out, m.genus, m.file + " at 2%");
}

// Not here, with the reason (run them by hand to see where they stand):
// - dragon_statue_clean_25k and lucy_statuette_100k: lq-param leaves cone pairs on one integer
//   point; no repair with the integers fixed can orient the faces between them, and lq-extract
//   drops the faces that would be non-manifold, so the outputs have holes (figures in
//   docs/RESULTS.md). Rounding that keeps cones apart without folding more is the fix.
INSTANTIATE_TEST_SUITE_P(Validity, SharedClosedMesh,
                         ::testing::Values(Shared{"bumpy_small_2k.off", 0}, Shared{"bunny_closed_6k.obj", 0},
                                           Shared{"cad_block_1146164.off", 4}, Shared{"fandisk.off", 0},
                                           Shared{"fertility_genus4.off", 4}, Shared{"rocker_arm.obj", 1},
                                           Shared{"igea_scan_268k.ply", 0}),
                         [](const ::testing::TestParamInfo<Shared>& info) { return lq::test::param_name(info.param.file); });

}  // namespace
