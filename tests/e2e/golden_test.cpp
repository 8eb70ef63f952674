// Golden files: the quad meshes the whole pipeline makes of the bundled mesh, compared with the
// ones stored in tests/golden/ insensitive to the order of vertices, of faces and of each face's
// starting corner (positions within 1e-6 of the bounding-box diagonal). Regenerate with
//   build/tests/test_e2e --gtest_filter='Bundled/Golden*' --update-golden
// (or LQ_UPDATE_GOLDEN=1); tests/golden/README.md says when that is legitimate.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "e2e_support.h"
#include "lq/formats/read_mesh.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

bool update_golden() {
  if (const char* e = std::getenv("LQ_UPDATE_GOLDEN"); e && std::string(e) == "1") return true;
  for (const std::string& a : ::testing::internal::GetArgvs())
    if (a == "--update-golden") return true;
  return false;
}

std::string golden_dir() { return fs::path(LQ_TEST_DATA).parent_path().string() + "/golden"; }

// A polygon mesh in a form independent of element order: vertices sorted by position, faces
// renumbered, each rotated to start at its smallest vertex, and sorted.
struct CanonicalMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> faces;
};

CanonicalMesh canonical(const lq::formats::PolygonSoup& soup) {
  std::vector<int> order(soup.points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  auto less = [&](int a, int b) {
    const auto &p = soup.points[a], &q = soup.points[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rank(order.size());
  CanonicalMesh m;
  for (size_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = int(k);
    m.points.push_back(soup.points[order[k]]);
  }
  for (size_t f = 0; f < soup.n_faces(); ++f) {
    std::vector<int> face;
    for (size_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) face.push_back(rank[soup.face_indices[k]]);
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    m.faces.push_back(face);
  }
  std::sort(m.faces.begin(), m.faces.end());
  return m;
}

::testing::AssertionResult same_mesh(const std::string& golden, const std::string& actual) {
  const CanonicalMesh a = canonical(lq::formats::read_polygon_soup(golden));
  const CanonicalMesh b = canonical(lq::formats::read_polygon_soup(actual));
  if (a.points.size() != b.points.size() || a.faces.size() != b.faces.size())
    return ::testing::AssertionFailure() << actual << ": " << b.points.size() << " vertices, " << b.faces.size()
                                         << " faces; golden " << golden << ": " << a.points.size() << ", "
                                         << a.faces.size();
  Eigen::Vector3d lo = a.points.front(), hi = lo;
  for (const auto& p : a.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double tolerance = 1e-6 * (hi - lo).norm();
  for (size_t v = 0; v < a.points.size(); ++v)
    if ((a.points[v] - b.points[v]).norm() > tolerance)
      return ::testing::AssertionFailure() << actual << ": vertex " << v << " (in sorted order) at "
                                           << b.points[v].transpose() << ", golden at " << a.points[v].transpose();
  for (size_t f = 0; f < a.faces.size(); ++f)
    if (a.faces[f] != b.faces[f]) return ::testing::AssertionFailure() << actual << ": face " << f << " (in sorted order) differs from the golden one";
  return ::testing::AssertionSuccess();
}

struct GoldenRun {
  std::string name;      // golden file stem
  std::string mesh;      // file in tests/data
  std::string relative;  // --relative-edge-length
};

void PrintTo(const GoldenRun& g, std::ostream* os) { *os << g.name; }

class Golden : public ::testing::TestWithParam<GoldenRun> {};

TEST_P(Golden, PipelineQuadMeshMatchesTheStoredOne) {
  const GoldenRun& g = GetParam();
  const std::string d = lq::test::temp_dir("golden");
  const std::string n = d + "/m", bin = " -q ";
  ASSERT_EQ(run_command(lq::test::tool_path("lq-normals") + bin + lq::test::test_data(g.mesh) + " -o " + n +
                        ".normals.ply --relative-edge-length " + g.relative).exit_code, 0);
  ASSERT_EQ(run_command(lq::test::tool_path("lq-field") + bin + n + ".normals.ply -o " + n + ".field.ply").exit_code, 0);
  ASSERT_EQ(run_command(lq::test::tool_path("lq-param") + bin + n + ".field.ply -o " + n + ".param.ply").exit_code, 0);
  ASSERT_EQ(run_command(lq::test::tool_path("lq-extract") + bin + n + ".param.ply -o " + n + ".quads.obj").exit_code, 0);
  const std::string golden = golden_dir() + "/" + g.name + ".quads.obj";
  if (update_golden()) {
    fs::create_directories(golden_dir());
    fs::copy_file(n + ".quads.obj", golden, fs::copy_options::overwrite_existing);
    std::cout << "updated " << golden << "\n";
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " missing: run with --update-golden (see tests/golden/README.md)";
  EXPECT_TRUE(same_mesh(golden, n + ".quads.obj"));
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Bundled, Golden,
                         ::testing::Values(GoldenRun{"bumpy_small_2k_10pct", "bumpy_small_2k.off", "0.1"},
                                           GoldenRun{"bumpy_small_2k_5pct", "bumpy_small_2k.off", "0.05"}),
                         [](const auto& info) { return info.param.name; });

// The comparison itself: order does not matter, a moved vertex or a changed face does.
TEST(GoldenCompare, IgnoresOrderButNotGeometryOrConnectivity) {
  const std::string d = lq::test::temp_dir("golden-compare");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(d + "/" + name) << text;
    return d + "/" + name;
  };
  const std::string a = write("a.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  const std::string b = write("b.obj", "v 2 1 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 1 0 0\nv 0 0 0\nf 5 4 1 2\nf 3 6 5 2\n");
  const std::string moved = write("c.obj", "v 0 0 0\nv 1 0 0\nv 1 1.001 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  const std::string flipped = write("d.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 4 3 2 1\nf 2 5 6 3\n");
  EXPECT_TRUE(same_mesh(a, b));
  EXPECT_FALSE(same_mesh(a, moved));
  EXPECT_FALSE(same_mesh(a, flipped));
  fs::remove_all(d);
}

}  // namespace
