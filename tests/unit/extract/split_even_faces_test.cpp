// Tests of lq::split_even_faces on hand-made polygon meshes.
#include "lq/extract/split_even_faces.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace lq {
namespace {

// A flat polygon of n corners on an ellipse (radii a, b), counter-clockwise from +z.
QuadMesh ellipse_polygon(int n, double a, double b) {
  QuadMesh q;
  q.vertices.resize(n, 3);
  std::vector<int> f;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    q.vertices.row(i) << a * std::cos(t), b * std::sin(t), 0;
    f.push_back(i);
  }
  q.faces = {f};
  return q;
}

double signed_area_z(const QuadMesh& q, const std::vector<int>& f) {
  double area = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    const auto a = q.vertices.row(f[i]), b = q.vertices.row(f[(i + 1) % f.size()]);
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  return area;
}

std::set<std::pair<int, int>> interior_edges(const QuadMesh& q) {
  std::map<std::pair<int, int>, int> n;
  for (const auto& f : q.faces)
    for (size_t i = 0; i < f.size(); ++i) ++n[std::minmax(f[i], f[(i + 1) % f.size()])];
  std::set<std::pair<int, int>> out;
  for (const auto& [e, c] : n) {
    EXPECT_LE(c, 2) << "edge " << e.first << "-" << e.second << " has " << c << " faces";
    if (c == 2) out.insert(e);
  }
  return out;
}

TEST(SplitEvenFaces, OctagonBecomesThreeConvexQuadsCoveringIt) {
  QuadMesh q = ellipse_polygon(8, 1.0, 1.0);
  const double area = signed_area_z(q, q.faces[0]);
  EXPECT_EQ(split_even_faces(q), 1);
  ASSERT_EQ(q.faces.size(), 3u);
  double sum = 0;
  for (const auto& f : q.faces) {
    ASSERT_EQ(f.size(), 4u);
    const double a = signed_area_z(q, f);
    EXPECT_GT(a, 0) << "every quad keeps the face's orientation";
    sum += a;
  }
  EXPECT_NEAR(sum, area, 1e-12) << "the quads tile the octagon";
  EXPECT_EQ(interior_edges(q).size(), 2u) << "two chords";
}

TEST(SplitEvenFaces, HexagonOfAnElongatedEllipseIsCutAcrossItsShortWay) {
  // Corners 0 and 3 lie on the long axis: the chord 0-3 (length 6) is the long one; the short
  // chords 1-4 and 2-5 (length about 3.5) both make two convex quads.
  QuadMesh q = ellipse_polygon(6, 3.0, 1.0);
  EXPECT_EQ(split_even_faces(q), 1);
  const auto chords = interior_edges(q);
  ASSERT_EQ(chords.size(), 1u);
  const auto c = *chords.begin();
  EXPECT_TRUE(c == std::make_pair(1, 4) || c == std::make_pair(2, 5)) << c.first << "-" << c.second;
}

TEST(SplitEvenFaces, NeverDuplicatesAnExistingEdge) {
  // The hexagon of an elongated ellipse plus a quad elsewhere that already uses the edges 1-4 and
  // 2-5: only the long chord 0-3 is left, and it is taken.
  QuadMesh q = ellipse_polygon(6, 3.0, 1.0);
  q.vertices.conservativeResize(8, 3);
  q.vertices.row(6) << 0, 0, 5;
  q.vertices.row(7) << 0, 0, 6;
  q.faces.push_back({1, 4, 6, 7});
  q.faces.push_back({2, 5, 7, 6});
  EXPECT_EQ(split_even_faces(q), 1);
  std::set<std::pair<int, int>> edges_of_hexagon_quads;
  for (size_t f = 0; f < q.faces.size(); ++f) {
    if (f == 1 || f == 2) continue;
    for (size_t i = 0; i < 4; ++i) edges_of_hexagon_quads.insert(std::minmax(q.faces[f][i], q.faces[f][(i + 1) % 4]));
  }
  EXPECT_TRUE(edges_of_hexagon_quads.count({0, 3}));
  EXPECT_FALSE(edges_of_hexagon_quads.count({1, 4}));
  EXPECT_FALSE(edges_of_hexagon_quads.count({2, 5}));
}

TEST(SplitEvenFaces, LeavesAFaceAloneWhenEveryChordExists) {
  QuadMesh q = ellipse_polygon(6, 1.0, 1.0);
  q.vertices.conservativeResize(9, 3);
  q.vertices.row(6) << 0, 0, 4;
  q.vertices.row(7) << 0, 0, 5;
  q.vertices.row(8) << 0, 0, 6;
  q.faces.push_back({0, 3, 6, 7});
  q.faces.push_back({1, 4, 7, 8});
  q.faces.push_back({2, 5, 8, 6});
  const auto faces = q.faces;
  EXPECT_EQ(split_even_faces(q), 0);
  EXPECT_EQ(q.faces, faces);
}

TEST(SplitEvenFaces, LeavesOddLargeAndPinchedFacesAlone) {
  for (int n : {5, 7, 14}) {
    QuadMesh q = ellipse_polygon(n, 1.0, 1.0);
    EXPECT_EQ(split_even_faces(q), 0) << n << " corners";
    EXPECT_EQ(q.faces.size(), 1u);
  }
  QuadMesh pinched = ellipse_polygon(6, 1.0, 1.0);
  pinched.faces[0] = {0, 1, 2, 0, 4, 5};
  EXPECT_EQ(split_even_faces(pinched), 0);
  QuadMesh large = ellipse_polygon(14, 1.0, 1.0);
  EXPECT_EQ(split_even_faces(large, 14), 1) << "the limit is a parameter";
  EXPECT_EQ(large.faces.size(), 6u);
}

TEST(SplitEvenFaces, PrefersConvexQuadsOverShortChords) {
  // A hook-shaped hexagon: the shortest chord 0-3 (length^2 7.65) leaves two non-convex corners,
  // chord 1-4 (16.81) two convex quads, chord 2-5 (31.85) one non-convex corner.
  QuadMesh q;
  q.vertices.resize(6, 3);
  q.vertices << -2.9, -1.7, 0, 2.9, -0.6, 0, 2.9, 0.5, 0, -1.1, 0.4, 0, -1.1, 0.3, 0, -2.7, -0.2, 0;
  q.faces = {{0, 1, 2, 3, 4, 5}};
  EXPECT_EQ(split_even_faces(q), 1);
  ASSERT_EQ(q.faces.size(), 2u);
  EXPECT_EQ(interior_edges(q), (std::set<std::pair<int, int>>{{1, 4}}));
  for (const auto& f : q.faces)
    for (size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d c = q.vertices.row(f[k]);
      const Eigen::Vector3d n = q.vertices.row(f[(k + 1) % 4]), p = q.vertices.row(f[(k + 3) % 4]);
      EXPECT_GT((n - c).cross(p - c).z(), 0) << "corner " << f[k] << " of a quad is not convex";
    }
}

}  // namespace
}  // namespace lq
