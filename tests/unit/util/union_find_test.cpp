// Tests of lq::UnionFind: classes, roots, and the smallest-root variant.
#include "lq/util/union_find.h"

#include <gtest/gtest.h>

namespace lq {
namespace {

TEST(UnionFind, EveryElementStartsAlone) {
  UnionFind uf(5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(uf.find(i), i);
}

TEST(UnionFind, UniteJoinsClassesTransitivelyAndReportsRepeats) {
  UnionFind uf(6);
  EXPECT_TRUE(uf.unite(0, 1));
  EXPECT_TRUE(uf.unite(2, 3));
  EXPECT_TRUE(uf.unite(1, 3));
  EXPECT_FALSE(uf.unite(0, 2)) << "0 and 2 are already joined through 1 and 3";
  EXPECT_EQ(uf.find(0), uf.find(2));
  EXPECT_EQ(uf.find(1), uf.find(3));
  EXPECT_NE(uf.find(0), uf.find(4));
  EXPECT_NE(uf.find(4), uf.find(5));
  // b's root becomes the root of both.
  UnionFind two(2);
  two.unite(0, 1);
  EXPECT_EQ(two.find(0), 1);
}

TEST(UnionFind, KeepSmallestMakesTheSmallestElementTheRootInAnyOrder) {
  UnionFind uf(8);
  EXPECT_TRUE(uf.unite_keep_smallest(7, 5));
  EXPECT_TRUE(uf.unite_keep_smallest(6, 7));
  EXPECT_TRUE(uf.unite_keep_smallest(3, 6));
  EXPECT_FALSE(uf.unite_keep_smallest(5, 3));
  for (int i : {3, 5, 6, 7}) EXPECT_EQ(uf.find(i), 3) << "element " << i;
  EXPECT_TRUE(uf.unite_keep_smallest(4, 1));
  EXPECT_TRUE(uf.unite_keep_smallest(4, 7));
  for (int i : {1, 3, 4, 5, 6, 7}) EXPECT_EQ(uf.find(i), 1) << "element " << i;
  EXPECT_EQ(uf.find(0), 0);
  EXPECT_EQ(uf.find(2), 2);
}

TEST(UnionFind, LongChainsCollapseToOneRoot) {
  const int n = 10000;
  UnionFind uf(n);
  for (int i = 0; i + 1 < n; ++i) ASSERT_TRUE(uf.unite(i, i + 1));
  const int root = uf.find(0);
  EXPECT_EQ(root, n - 1);
  for (int i = 0; i < n; ++i) ASSERT_EQ(uf.find(i), root);
}

}  // namespace
}  // namespace lq
