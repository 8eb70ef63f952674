// The parametrization's fold check (lq/param/rounding_folds.h).
#include "lq/param/rounding_folds.h"

#include <gtest/gtest.h>

namespace lq {
namespace {

TEST(RoundingFolds, WatchesEveryFaceThatMustStayPositive) {
  // Two faces over four copies; face 1 has a reversed cross, face 2 no area in space.
  CutMesh cut;
  cut.corner_copy = {0, 1, 2, 2, 1, 3, 0, 2, 3};
  cut.copy_vertex = {0, 1, 2, 3};
  ProjectedCross cross;
  cross.reversed = {0, 1, 0};
  const std::vector<char> degenerate = {0, 0, 1};
  const FoldCheck check = unintended_fold_check(cut, cross, degenerate, 4);
  ASSERT_EQ(check.positive.size(), 1u) << "a reversed cross may flip, a face without area has no orientation";
  EXPECT_EQ(check.positive[0], (std::array<int, 6>{0, 1, 2, 3, 4, 5})) << "u, v of copies 0, 1, 2 in corner order";
  EXPECT_EQ(check.rings, 4);
  EXPECT_TRUE(check.active());
}

}  // namespace
}  // namespace lq
