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

TEST(FeatureChainsAtFolds, RefusesAPairThatIsNoEdge) {
  const TriMesh mesh = test::make_grid(6, 6);
  const std::vector<char> folded(mesh.n_faces(), 0);
  EXPECT_THROW(feature_chains_at_folds(mesh, {{id(0, 0), id(3, 3)}}, folded), InputError);
}

}  // namespace
}  // namespace lq
