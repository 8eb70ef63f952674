// lq-smooth's output meshes: the format follows the extension, and positions round-trip exactly
// through the project's own readers in OBJ, binary PLY and ASCII PLY.
#include "lq/formats/write_triangle_mesh.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "lq/formats/read_mesh.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq::formats {
namespace {

TEST(WriteTriangleMesh, FormatFollowsTheExtensionInAnyCase) {
  EXPECT_EQ(mesh_format_for("a/b.obj"), MeshFormat::Obj);
  EXPECT_EQ(mesh_format_for("b.OBJ"), MeshFormat::Obj);
  EXPECT_EQ(mesh_format_for("c.ply"), MeshFormat::Ply);
  EXPECT_EQ(mesh_format_for("c.Ply"), MeshFormat::Ply);
  EXPECT_THROW(mesh_format_for("d.off"), InputError);
  EXPECT_THROW(mesh_format_for("noextension"), InputError);
}

TEST(WriteTriangleMesh, PositionsAndFacesRoundTripExactly) {
  // Two triangles of a tetrahedron's corner with coordinates that need all 17 digits.
  Eigen::MatrixX3d V(4, 3);
  V << 0.1, 1.0 / 3.0, -2.5e-7, 1e10 / 7.0, 0.2, 0.3, -0.7, 2.0 / 3.0, 1e-300, 0.0, 0.0, 1.0 + 1e-15;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const std::string dir = test::temp_dir("write-triangle-mesh");
  struct Case { const char* name; MeshFormat format; bool ascii; };
  for (const Case c : {Case{"m.obj", MeshFormat::Obj, false}, Case{"m.ply", MeshFormat::Ply, false},
                       Case{"ma.ply", MeshFormat::Ply, true}}) {
    const std::string path = dir + "/" + c.name;
    std::ofstream(path, std::ios::binary) << triangle_mesh_bytes(V, F, c.format, c.ascii, "round trip");
    const PolygonSoup soup = read_polygon_soup(path);
    ASSERT_EQ(soup.points.size(), 4u) << c.name;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(soup.points[i][k], V(i, k)) << c.name << " vertex " << i;
    ASSERT_EQ(soup.face_offsets.size(), 3u) << c.name;
    for (int f = 0; f < 2; ++f) {
      ASSERT_EQ(soup.face_offsets[f + 1] - soup.face_offsets[f], 3u) << c.name;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(soup.face_indices[soup.face_offsets[f] + k], F(f, k)) << c.name;
    }
  }
}

}  // namespace
}  // namespace lq::formats
