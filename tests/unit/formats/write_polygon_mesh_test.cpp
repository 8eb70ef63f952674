// Polygon mesh serialisation: the PLY face list length is a uchar, so a longer face is refused
// with the input error every tool reports cleanly, never written with a wrapped count.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "lq/formats/write_polygon_mesh.h"
#include "lq/util/errors.h"

namespace lq::formats {
namespace {

// One n-gon on the unit circle.
QuadMesh polygon(int n) {
  QuadMesh m;
  m.vertices.resize(n, 3);
  std::vector<int> face;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    m.vertices.row(i) << std::cos(a), std::sin(a), 0.0;
    face.push_back(i);
  }
  m.faces.push_back(face);
  return m;
}

TEST(PolygonPly, FaceOf255VerticesIsWrittenWithItsCount) {
  const std::string bytes = polygon_ply_bytes(polygon(255), "lq.quads/1", false);
  const size_t body = bytes.find("end_header\n") + std::string("end_header\n").size();
  const size_t count_at = body + 255 * 3 * sizeof(double);
  ASSERT_EQ(bytes.size(), count_at + 1 + 255 * sizeof(int));
  EXPECT_EQ(static_cast<unsigned char>(bytes[count_at]), 255);
}

TEST(PolygonPly, FaceOf256VerticesIsAnInputErrorInBinaryAndAscii) {
  for (bool ascii : {false, true}) {
    try {
      polygon_ply_bytes(polygon(256), "lq.quads/1", ascii);
      ADD_FAILURE() << "no error (ascii " << ascii << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("256 vertices"), std::string::npos) << e.what();
    }
  }
}

TEST(PolygonObj, AnyFaceLengthIsWritten) {
  const std::string text = obj_bytes(polygon(300), "test");
  EXPECT_NE(text.find("f 1 2 3"), std::string::npos);
  EXPECT_NE(text.find(" 300\n"), std::string::npos);
}

}  // namespace
}  // namespace lq::formats
