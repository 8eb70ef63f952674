// drop_feature_spurs: a dangling feature branch in an acute wedge goes (or, with a keep distance,
// its part near the wedge), right angles and corners between junctions stay.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "lq/field/feature_edges.h"
#include "test_meshes.h"

namespace lq {
namespace {

// Cells of 1/8 by 1/32: the grid's diagonals (i, j) -> (i+1, j+1) make 14 degrees with its rows.
constexpr int kNx = 8, kNy = 32;

int vertex(int i, int j) { return j * (kNx + 1) + i; }

void flag(const TriMesh& mesh, std::vector<char>& flags, int i0, int j0, int i1, int j1) {
  const HalfedgeHandle h = mesh.find_halfedge(mesh.vertex_handle(vertex(i0, j0)), mesh.vertex_handle(vertex(i1, j1)));
  ASSERT_TRUE(h.is_valid()) << i0 << "," << j0 << " - " << i1 << "," << j1;
  flags[mesh.edge_handle(h).idx()] = 1;
}

bool flagged(const TriMesh& mesh, const std::vector<char>& flags, int i0, int j0, int i1, int j1) {
  const HalfedgeHandle h = mesh.find_halfedge(mesh.vertex_handle(vertex(i0, j0)), mesh.vertex_handle(vertex(i1, j1)));
  return h.is_valid() && flags[mesh.edge_handle(h).idx()];
}

int count(const std::vector<char>& flags) {
  int n = 0;
  for (char c : flags) n += c;
  return n;
}

// A row from (1, 16) to (5, 16); from (5, 16) three diagonals turn back (14 degrees) to (2, 13).
std::vector<char> row_and_spur(const TriMesh& mesh) {
  std::vector<char> flags(mesh.n_edges(), 0);
  for (int i = 1; i < 5; ++i) flag(mesh, flags, i, 16, i + 1, 16);
  for (int k = 0; k < 3; ++k) flag(mesh, flags, 5 - k, 16 - k, 4 - k, 15 - k);
  return flags;
}

TEST(FeatureSpurs, DanglingBranchInAnAcuteWedgeIsDropped) {
  const TriMesh mesh = test::make_grid(kNx, kNy, 1.0, 1.0);
  std::vector<char> flags = row_and_spur(mesh);
  ASSERT_EQ(count(flags), 7);
  const FeatureSpurs r = drop_feature_spurs(mesh, flags);
  EXPECT_EQ(r.spurs, 1);
  EXPECT_EQ(r.edges_dropped, 3) << "the shorter branch (three diagonals, 0.39) goes, the row (0.5) stays";
  EXPECT_EQ(r.wedges_left, 0);
  EXPECT_EQ(count(flags), 4);
  for (int i = 1; i < 5; ++i) EXPECT_TRUE(flagged(mesh, flags, i, 16, i + 1, 16));
  // At 10 degrees the 14-degree wedge is representable enough: nothing goes.
  std::vector<char> again = row_and_spur(mesh);
  EXPECT_EQ(drop_feature_spurs(mesh, again, 10.0).spurs, 0);
  EXPECT_EQ(count(again), 7);
}

// A row from (0, 16) to (7, 16) (0.875 long); from (7, 16) six diagonals turn back (14 degrees) to
// (1, 10) (0.773 long), the k-th diagonal's end k/32 below the row.
std::vector<char> row_and_long_spur(const TriMesh& mesh) {
  std::vector<char> flags(mesh.n_edges(), 0);
  for (int i = 0; i < 7; ++i) flag(mesh, flags, i, 16, i + 1, 16);
  for (int k = 0; k < 6; ++k) flag(mesh, flags, 7 - k, 16 - k, 6 - k, 15 - k);
  return flags;
}

TEST(FeatureSpurs, LongSpurLosesOnlyItsPartNearTheWedge) {
  const TriMesh mesh = test::make_grid(kNx, kNy, 1.0, 1.0);
  std::vector<char> flags = row_and_long_spur(mesh);
  ASSERT_EQ(count(flags), 13);
  // The 4th diagonal's end is the first 0.1 from the row (4/32); the two diagonals past it
  // (0.26) are longer than 0.1 and stay.
  const FeatureSpurs r = drop_feature_spurs(mesh, flags, 45.0, 0.1);
  EXPECT_EQ(r.spurs, 1);
  EXPECT_EQ(r.trimmed, 1);
  EXPECT_EQ(r.edges_dropped, 4);
  EXPECT_EQ(count(flags), 9);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(flagged(mesh, flags, i, 16, i + 1, 16));
  EXPECT_FALSE(flagged(mesh, flags, 7, 16, 6, 15));
  EXPECT_FALSE(flagged(mesh, flags, 4, 13, 3, 12));
  EXPECT_TRUE(flagged(mesh, flags, 3, 12, 2, 11));
  EXPECT_TRUE(flagged(mesh, flags, 2, 11, 1, 10));
  // Past 0.15 from the row only one diagonal (0.13) is left: too short, the whole spur goes.
  std::vector<char> short_rest = row_and_long_spur(mesh);
  const FeatureSpurs whole = drop_feature_spurs(mesh, short_rest, 45.0, 0.15);
  EXPECT_EQ(whole.trimmed, 0);
  EXPECT_EQ(whole.edges_dropped, 6);
  // Without a keep distance the whole spur goes, as before.
  std::vector<char> plain = row_and_long_spur(mesh);
  EXPECT_EQ(drop_feature_spurs(mesh, plain).edges_dropped, 6);
  EXPECT_EQ(count(plain), 7);
  std::vector<char> bad = row_and_long_spur(mesh);
  EXPECT_ANY_THROW(drop_feature_spurs(mesh, bad, 45.0, -1.0));
}

TEST(FeatureSpurs, RightAngleStays) {
  const TriMesh mesh = test::make_grid(kNx, kNy, 1.0, 1.0);
  std::vector<char> flags(mesh.n_edges(), 0);
  for (int i = 1; i < 5; ++i) flag(mesh, flags, i, 16, i + 1, 16);
  for (int j = 16; j < 20; ++j) flag(mesh, flags, 5, j, 5, j + 1);
  const FeatureSpurs r = drop_feature_spurs(mesh, flags);
  EXPECT_EQ(r.spurs, 0);
  EXPECT_EQ(count(flags), 8);
}

TEST(FeatureSpurs, AcuteCornerBetweenJunctionsStays) {
  const TriMesh mesh = test::make_grid(kNx, kNy, 1.0, 1.0);
  std::vector<char> flags = row_and_spur(mesh);
  // Both branches end at junctions: vertical lines through (1, 16) and (2, 13).
  for (int j = 14; j < 18; ++j) flag(mesh, flags, 1, j, 1, j + 1);
  for (int j = 11; j < 15; ++j) flag(mesh, flags, 2, j, 2, j + 1);
  const int before = count(flags);
  const FeatureSpurs r = drop_feature_spurs(mesh, flags);
  EXPECT_EQ(r.spurs, 0);
  EXPECT_GE(r.wedges_left, 1);
  EXPECT_EQ(count(flags), before);
}

TEST(FeatureSpurs, RejectsAWedgeAngleOutsideTheRange) {
  const TriMesh mesh = test::make_grid(2, 2);
  std::vector<char> flags(mesh.n_edges(), 0);
  EXPECT_ANY_THROW(drop_feature_spurs(mesh, flags, 0.0));
  EXPECT_ANY_THROW(drop_feature_spurs(mesh, flags, 120.0));
}

}  // namespace
}  // namespace lq
