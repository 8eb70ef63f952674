// Feature chains through folds (lq/param/feature_constraints.h): a chain is dropped whole, and
// only the chains that touch a folded face.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "lq/param/feature_constraints.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

// Vertex (i, j) of make_grid(6, 6): 7 x 7 vertices.
int id(int i, int j) { return j * 7 + i; }

// A face of `v`'s fan with none of the vertices in `avoid`.
int face_at(const TriMesh& mesh, int v, const std::set<int>& avoid) {
  for (auto f : mesh.vf_range(mesh.vertex_handle(v))) {
    bool ok = true;
    for (auto w : mesh.fv_range(f)) ok &= !avoid.count(w.idx());
    if (ok) return f.idx();
  }
  return -1;
}

std::set<std::pair<int, int>> pairs(const std::vector<DroppedFeatureEdge>& d) {
  std::set<std::pair<int, int>> out;
  for (const auto& e : d) out.insert({e.from, e.to});
  return out;
}

TEST(FeatureChainsAtFolds, DropsTheWholeChainThatTouchesAFoldAndNoOther) {
  const TriMesh mesh = test::make_grid(6, 6);
  // Chain A along row 1 with a branch up from (2,1): three chains meet at that junction.
  const std::vector<std::pair<int, int>> arm_left{{id(0, 1), id(1, 1)}, {id(1, 1), id(2, 1)}};
  const std::vector<std::pair<int, int>> arm_right{{id(2, 1), id(3, 1)}, {id(3, 1), id(4, 1)}};
  const std::vector<std::pair<int, int>> branch{{id(2, 1), id(2, 2)}, {id(2, 2), id(2, 3)}};
  const std::vector<std::pair<int, int>> far{{id(0, 5), id(1, 5)}, {id(1, 5), id(2, 5)}};
  std::vector<std::pair<int, int>> all;
  for (const auto* c : {&arm_left, &arm_right, &branch, &far}) all.insert(all.end(), c->begin(), c->end());

  std::vector<char> folded(mesh.n_faces(), 0);
  EXPECT_TRUE(feature_chains_at_folds(mesh, all, folded).empty());

  // A fold at the branch's middle vertex, away from the junction: the branch only, both edges.
  const int f = face_at(mesh, id(2, 2), {id(2, 1), id(1, 1), id(3, 1)});
  ASSERT_GE(f, 0);
  folded[f] = 1;
  const auto dropped = feature_chains_at_folds(mesh, all, folded);
  const std::set<std::pair<int, int>> branch_set(branch.begin(), branch.end());
  EXPECT_EQ(pairs(dropped), branch_set);
  for (const auto& d : dropped) EXPECT_FALSE(d.reason.empty());

  // A fold at the junction touches all three chains there, still not the far one.
  folded.assign(mesh.n_faces(), 0);
  folded[face_at(mesh, id(2, 1), {})] = 1;
  std::set<std::pair<int, int>> three;
  for (const auto* c : {&arm_left, &arm_right, &branch}) three.insert(c->begin(), c->end());
  EXPECT_EQ(pairs(feature_chains_at_folds(mesh, all, folded)), three);
}

TEST(FeatureChainsAtFolds, TheChainAtTheMostFoldsComesFirst) {
  const TriMesh mesh = test::make_grid(6, 6);
  // Two separate chains: along row 1 and along row 5.
  const std::vector<std::pair<int, int>> low{{id(0, 1), id(1, 1)}, {id(1, 1), id(2, 1)}};
  const std::vector<std::pair<int, int>> high{{id(0, 5), id(1, 5)}, {id(1, 5), id(2, 5)}, {id(2, 5), id(3, 5)}};
  std::vector<std::pair<int, int>> all = low;
  all.insert(all.end(), high.begin(), high.end());
  // One folded face at the low chain's middle vertex only; two at the high chain's end vertex
  // (3,5) only, away from its other vertices.
  std::vector<char> folded(mesh.n_faces(), 0);
  folded[face_at(mesh, id(1, 1), {id(0, 1), id(2, 1)})] = 1;
  int high_folds = 0;
  for (auto f : mesh.vf_range(mesh.vertex_handle(id(3, 5)))) {
    bool away = true;
    for (auto w : mesh.fv_range(f)) away &= w.idx() != id(2, 5);
    if (away && high_folds < 2) folded[f.idx()] = 1, ++high_folds;
  }
  ASSERT_EQ(high_folds, 2);
  const auto dropped = feature_chains_at_folds(mesh, all, folded);
  ASSERT_EQ(dropped.size(), 5u);
  std::set<std::pair<int, int>> first, second;
  for (const auto& d : dropped) {
    ASSERT_TRUE(d.chain == 0 || d.chain == 1);
    (d.chain == 0 ? first : second).insert({d.from, d.to});
    EXPECT_EQ(d.chain_folds, d.chain == 0 ? 2 : 1);
  }
  const std::set<std::pair<int, int>> high_set(high.begin(), high.end()), low_set(low.begin(), low.end());
  EXPECT_EQ(first, high_set);
  EXPECT_EQ(second, low_set);
}

TEST(FeatureChainsAtFolds, RefusesAPairThatIsNoEdge) {
  const TriMesh mesh = test::make_grid(6, 6);
  const std::vector<char> folded(mesh.n_faces(), 0);
  EXPECT_THROW(feature_chains_at_folds(mesh, {{id(0, 0), id(3, 3)}}, folded), InputError);
}

}  // namespace
}  // namespace lq
