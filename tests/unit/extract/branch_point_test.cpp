// Tests of lq::extract_quads on a map that is not locally injective although no triangle is
// flipped: u + iv = c z^2 on a flat disk winds the 1-ring of the centre around it twice (a branch
// point), so the grid cell around the centre is met twice and its face cycle has 8 corners.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <map>
#include <utility>
#include <vector>

#include "lq/extract/extract_quads.h"
#include "lq/mesh/mesh_from_soup.h"

namespace lq {
namespace {

constexpr int kRings = 8, kSectors = 16;

// A flat polar disk of radius 1: the centre, then kRings rings of kSectors vertices.
TriMesh polar_disk() {
  Eigen::MatrixX3d V(1 + kRings * kSectors, 3);
  V.row(0).setZero();
  auto id = [](int ring, int s) { return 1 + (ring - 1) * kSectors + (s % kSectors); };
  for (int r = 1; r <= kRings; ++r)
    for (int s = 0; s < kSectors; ++s) {
      const double a = 2 * M_PI * (s + 0.5 * (r % 2)) / kSectors, rad = double(r) / kRings;
      V.row(id(r, s)) << rad * std::cos(a), rad * std::sin(a), 0;
    }
  std::vector<Eigen::Vector3i> tris;
  for (int s = 0; s < kSectors; ++s) tris.emplace_back(0, id(1, s), id(1, s + 1));
  for (int r = 1; r < kRings; ++r)
    for (int s = 0; s < kSectors; ++s) {
      // Odd rings are turned half a sector: the band between rings is a strip of triangles.
      const int a = id(r, s), b = id(r, s + 1), c = id(r + 1, s), d = id(r + 1, s + 1);
      if (r % 2) tris.emplace_back(a, d, b), tris.emplace_back(a, c, d);
      else tris.emplace_back(a, c, b), tris.emplace_back(b, c, d);
    }
  Eigen::MatrixX3i F(Eigen::Index(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) F.row(Eigen::Index(i)) = tris[i].transpose();
  return mesh_from_soup(V, F);
}

// Corner (u,v) = scale * z^power + offset, one value per vertex (no seam).
Parametrization power_map(const TriMesh& mesh, int power, double scale, Eigen::Vector2d offset) {
  Parametrization P;
  P.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
  P.seam.assign(mesh.n_edges(), 0);
  P.flipped.assign(mesh.n_faces(), 0);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      const auto p = mesh.point(v);
      const std::complex<double> w = scale * std::pow(std::complex<double>(p[0], p[1]), power);
      P.corner_uv(f.idx(), 2 * k) = w.real() + offset.x();
      P.corner_uv(f.idx(), 2 * k + 1) = w.imag() + offset.y();
      ++k;
    }
  }
  return P;
}

struct Shape {
  int non_quads = 0, boundary_edges = 0, bad_edges = 0, euler = 0;
};
Shape shape(const QuadMesh& q) {
  Shape s;
  std::map<std::pair<int, int>, int> undirected, directed;
  for (const auto& f : q.faces) {
    s.non_quads += f.size() != 4;
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      ++undirected[std::minmax(a, b)];
      ++directed[{a, b}];
    }
  }
  for (const auto& [e, n] : undirected) s.boundary_edges += n == 1, s.bad_edges += n > 2;
  for (const auto& [e, n] : directed) s.bad_edges += n > 1;
  s.euler = int(q.vertices.rows()) - int(undirected.size()) + int(q.faces.size());
  return s;
}

TEST(BranchPoint, PlantedMapHasNoFlippedFaceButOneBranchVertex) {
  const TriMesh mesh = polar_disk();
  ExtractStats st;
  extract_quads(mesh, power_map(mesh, 2, 4.0, {0.3, 0.4}), {}, {}, &st);
  EXPECT_EQ(st.flipped_faces, 0);
  EXPECT_EQ(st.degenerate_faces, 0);
  EXPECT_EQ(st.singular_vertices, 0);
  EXPECT_EQ(st.branch_vertices, 1) << "the centre: its corners sum to 720 degrees";
}

TEST(BranchPoint, WithoutSplittingTheCellAroundTheCentreIsAnOctagon) {
  const TriMesh mesh = polar_disk();
  ExtractOptions o;
  o.split_even_faces = false;
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, power_map(mesh, 2, 4.0, {0.3, 0.4}), o, {}, &st);
  EXPECT_EQ(st.faces_by_size[8], 1) << "the cell [0,1]^2 holds the centre's image and is met twice";
  EXPECT_EQ(shape(q).non_quads, 1);
  EXPECT_EQ(st.even_faces_split, 0);
}

TEST(BranchPoint, TheOctagonIsSplitIntoThreeQuadsAndTheMeshStaysADisk) {
  const TriMesh mesh = polar_disk();
  ExtractOptions no_split;
  no_split.split_even_faces = false;
  const Parametrization P = power_map(mesh, 2, 4.0, {0.3, 0.4});
  const QuadMesh before = extract_quads(mesh, P, no_split);
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  EXPECT_EQ(st.even_faces_split, 1);
  EXPECT_EQ(st.faces_by_size.count(8), 0u);
  EXPECT_EQ(q.faces.size(), before.faces.size() + 2) << "8 corners: 3 quads in place of one face";
  EXPECT_EQ(q.vertices.rows(), before.vertices.rows()) << "splitting moves and adds no vertex";
  const Shape s = shape(q), s0 = shape(before);
  EXPECT_EQ(s.non_quads, 0);
  EXPECT_EQ(s.bad_edges, 0) << "manifold and consistently oriented";
  EXPECT_EQ(s.boundary_edges, s0.boundary_edges);
  EXPECT_EQ(s.euler, s0.euler);
  EXPECT_EQ(s.euler, 1) << "one disk";
}

TEST(BranchPoint, AMapThatWindsOnceGivesOnlyQuadsWithoutSplitting) {
  const TriMesh mesh = polar_disk();
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, power_map(mesh, 1, 4.0, {0.3, 0.4}), {}, {}, &st);
  EXPECT_EQ(st.branch_vertices, 0);
  EXPECT_EQ(st.even_faces_split, 0);
  EXPECT_EQ(shape(q).non_quads, 0);
  EXPECT_EQ(shape(q).bad_edges, 0);
}

}  // namespace
}  // namespace lq
