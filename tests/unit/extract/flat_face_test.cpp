// Tests of lq::extract_quads on a map that flattens one triangle onto a segment: its three corners
// lie on one iso-line, the corner between the two others on an integer point inside the long edge.
// The triangle covers no area, so the cancelled map is the plain grid; the known answer is the 4 by
// 4 quad grid of the square, whatever the charts of the faces.
#include "lq/extract/extract_quads.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lq/mesh/mesh_from_soup.h"
#include "test_meshes.h"

namespace lq {
namespace {

struct Topo {
  int V = 0, F = 0, quads = 0, boundary_edges = 0, bad_edges = 0;
};
Topo topo(const QuadMesh& q) {
  Topo t;
  t.V = int(q.vertices.rows());
  t.F = int(q.faces.size());
  std::map<std::pair<int, int>, int> undirected, directed;
  for (const auto& f : q.faces) {
    t.quads += f.size() == 4;
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      ++undirected[std::minmax(a, b)];
      ++directed[{a, b}];
    }
  }
  for (const auto& [e, n] : undirected) t.boundary_edges += n == 1, t.bad_edges += n > 2;
  for (const auto& [e, n] : directed) t.bad_edges += n > 1;
  return t;
}

// The square [0,4] x [-2,2] of the plane, mapped by the identity except for vertex c = (2, 0.5),
// which the map puts at (2, 0) on the edge from a = (0,0) to b = (4,0): triangle (a, b, c) becomes a
// segment carrying the integer points (1,0), (2,0), (3,0) on its long edge, (1,0) and (3,0) on its
// short edges and (2,0) at c. No triangle flips. Face f's chart is turned by rotation[f] quarter
// turns about the origin and shifted by (f, -f) grid units, so every edge is a seam.
struct FlatTriangleMap {
  TriMesh mesh;
  Parametrization param;
};
FlatTriangleMap flat_triangle_map(const std::vector<int>& rotation) {
  test::TriangleSoup soup;
  soup.points = {{0, 0, 0}, {4, 0, 0}, {2, 0.5, 0}, {0, -2, 0}, {4, -2, 0}, {0, 2, 0}, {2, 2, 0}, {4, 2, 0}};
  enum { a, b, c, d, h, e, g, f };
  soup.triangles = {{a, d, h}, {a, h, b}, {a, b, c}, {a, c, e}, {c, g, e}, {c, b, f}, {c, f, g}};
  FlatTriangleMap m;
  m.mesh = test::soup_mesh(soup);
  m.param.corner_uv.resize(Eigen::Index(m.mesh.n_faces()), 6);
  for (auto fh : m.mesh.faces()) {
    const int fi = fh.idx(), r = rotation[size_t(fi) % rotation.size()];
    int k = 0;
    for (auto v : m.mesh.fv_range(fh)) {
      const auto p = m.mesh.point(v);
      double u = p[0], w = v.idx() == c ? 0.0 : p[1];
      for (int i = 0; i < r; ++i) std::swap(u, w), u = -u;
      m.param.corner_uv(fi, 2 * k) = u + fi, m.param.corner_uv(fi, 2 * k + 1) = w - fi;
      ++k;
    }
  }
  return m;
}

void expect_square_grid(const QuadMesh& q, const std::string& name) {
  const Topo t = topo(q);
  EXPECT_EQ(t.quads, 16) << name;
  EXPECT_EQ(t.F, 16) << name;
  EXPECT_EQ(t.V, 25) << name;
  EXPECT_EQ(t.boundary_edges, 16) << name;
  EXPECT_EQ(t.bad_edges, 0) << name;
}

// The grid points at one (u,v) of the flattened triangle's edges and corner are one point: joined,
// the square comes out as its 16 quads; without the join (and without the long edge keeping the
// rays that the flat triangle cannot own) the quads along the segment stay open.
TEST(FlatFace, CopiesOnATriangleFlattenedToASegmentAreOnePoint) {
  const FlatTriangleMap m = flat_triangle_map({0});
  ExtractStats st;
  const QuadMesh q = extract_quads(m.mesh, m.param, {}, {}, &st);
  EXPECT_EQ(st.degenerate_faces, 1);
  EXPECT_EQ(st.flipped_faces, 0);
  EXPECT_EQ(st.flat_face_joins, 3);
  EXPECT_EQ(st.unmatched_half_edges, 0);
  expect_square_grid(q, "identity charts");

  ExtractOptions off;
  off.unite_across_flat_faces = false;
  ExtractStats so;
  const Topo t = topo(extract_quads(m.mesh, m.param, off, {}, &so));
  EXPECT_EQ(so.flat_face_joins, 0);
  EXPECT_LT(t.quads, 16);
}

// The same with every face in its own chart (quarter turns and integer shifts across every edge):
// the joins compose the chart rotations correctly.
TEST(FlatFace, JoinsAcrossSeamsOfEveryRotation) {
  for (const std::vector<int>& rotation : {std::vector<int>{1}, {0, 1, 2, 3}, {3, 2, 1}, {2, 0, 3, 1, 1}}) {
    const FlatTriangleMap m = flat_triangle_map(rotation);
    std::string name = "rotations";
    for (int r : rotation) name += " " + std::to_string(r);
    ExtractStats st;
    const QuadMesh q = extract_quads(m.mesh, m.param, {}, {}, &st);
    EXPECT_GT(st.seam_edges, 0) << name;
    EXPECT_EQ(st.flat_face_joins, 3) << name;
    expect_square_grid(q, name);
  }
}

}  // namespace
}  // namespace lq
