// Tests of the copy merging of the extraction (libcommon/src/extract/copy_merging.h) on grid points
// placed by hand: a guarded join never leaves two members of one set farther apart than the
// bound, however the joins chain.
#include "copy_merging.h"

#include <gtest/gtest.h>

#include <vector>

namespace lq::extract_detail {
namespace {

std::vector<GridPoint> points_at(const std::vector<Eigen::Vector3d>& pos) {
  std::vector<GridPoint> gps(pos.size());
  for (size_t i = 0; i < pos.size(); ++i) gps[i].pos = pos[i], gps[i].sign = 1;
  return gps;
}

// Three points on a line, 0.6 apart: each neighbouring pair is within the bound 1, the two ends
// are 1.2 apart. Joining the second pair would put the ends into one set, so it is refused.
TEST(CopyMerging, GuardedJoinsCannotChainCopiesFartherApartThanTheBound) {
  const auto gps = points_at({{0, 0, 0}, {0.6, 0, 0}, {1.2, 0, 0}, {0.3, 0.5, 0}});
  const std::vector<Slot> slots;
  CopyMergeLimits lim;
  lim.max_distance = 1.0;
  CopyMerger m(gps, slots, lim);
  EXPECT_TRUE(m.join_copies(0, 1, 0));
  EXPECT_FALSE(m.join_copies(1, 2, 0));
  EXPECT_NE(m.find(2), m.find(0));
  EXPECT_EQ(m.report().rejected_far, 1);
  // A point within the bound of every member joins.
  EXPECT_TRUE(m.join_copies(3, 1, 0));
  EXPECT_EQ(m.find(3), m.find(0));
  EXPECT_LE(m.report().max_join_distance, 1.0);
  EXPECT_NEAR(m.report().max_join_distance, 0.6, 1e-12);
}

// Exact joins are copies by construction (a path on the surface maps to one (u,v) point), so the
// bound does not apply to them; a later guarded join is still judged on every member.
TEST(CopyMerging, ExactJoinsAreNotBoundedButGuardedOnesSeeTheirMembers) {
  const auto gps = points_at({{0, 0, 0}, {3, 0, 0}, {3.5, 0, 0}});
  const std::vector<Slot> slots;
  CopyMergeLimits lim;
  lim.max_distance = 1.0;
  CopyMerger m(gps, slots, lim);
  EXPECT_TRUE(m.join_exact(0, 1, 0));
  EXPECT_EQ(m.find(0), m.find(1));
  EXPECT_FALSE(m.join_copies(2, 1, 0));  // 0.5 from point 1, but 3.5 from point 0
  EXPECT_NE(m.find(2), m.find(0));
}

}  // namespace
}  // namespace lq::extract_detail
