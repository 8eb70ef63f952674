// Step 4 of extract_quads.h: the cyclic order of the edges of a set of unified copies, chosen so
// that the face cycles through it close.
#include <algorithm>
#include <numeric>
#include <vector>

#include "extractor.h"

namespace lq::extract_detail {

namespace {

// Largest number of edges whose cyclic orders are all tried ((k-1)! orders); a unified point of
// a valid map has the valence of a cone or of a regular point, so 6 covers every +1/4, regular and
// -1/4 point and pairs of them.
constexpr int kMaxOrderedEdges = 6;

}  // namespace

bool Extractor::order_is_free(const CopyGroups& cg, int G) const {
  const auto& list = cg.slots[G];
  if (!cg.merged[G] || list.size() < 3 || int(list.size()) > kMaxOrderedEdges) return false;
  for (const GSlot& gs : list)
    if (gs.removed || gs.gap_after) return false;  // a boundary or a dead direction fixes the order
  return true;
}

int Extractor::quads_through(const CopyGroups& cg, const HalfEdges& he, int G) const {
  int quads = 0;
  for (int i = 0; i < int(cg.slots[G].size()); ++i) {
    const int h0 = he.offset[G] + i;
    int h = h0, steps = 0;
    bool clean = true;
    std::vector<int> seen_groups;
    do {
      clean &= !he.crosses_boundary[h] && !he.crosses_removed[h];
      seen_groups.push_back(he.group_of_half[h]);
      h = he.next[h];
      ++steps;
    } while (h >= 0 && h != h0 && steps < 5);
    std::sort(seen_groups.begin(), seen_groups.end());
    const bool distinct = std::adjacent_find(seen_groups.begin(), seen_groups.end()) == seen_groups.end();
    if (h == h0 && steps == 4 && clean && distinct) ++quads;
  }
  return quads;
}

void Extractor::apply_order(const CopyGroups& cg, HalfEdges& he, int G, const std::vector<int>& order) const {
  const int k = int(order.size());
  std::vector<int> at(k);
  for (int p = 0; p < k; ++p) at[order[p]] = p;
  for (int i = 0; i < k; ++i) {
    // The edge that arrives at G along slot i continues clockwise of it, i.e. at its predecessor.
    const GSlot& gs = cg.slots[G][i];
    const int arriving = he.offset[gs.target_group] + gs.target_index;
    he.next[arriving] = he.offset[G] + order[(at[i] + k - 1) % k];
  }
}

void Extractor::choose_unified_orders(const CopyGroups& cg, HalfEdges& he) {
  const int ng = int(cg.members.size());
  // Two passes, so that a unified point next to another one sees its neighbour's order settled.
  for (int pass = 0; pass < 2; ++pass)
    for (int G = 0; G < ng; ++G) {
      if (!order_is_free(cg, G)) continue;
      const int k = int(cg.slots[G].size());
      if (quads_through(cg, he, G) == k) continue;
      // Every other cyclic order (the first edge fixed), until one closes all k quads.
      std::vector<int> angular(k), trial;
      std::iota(angular.begin(), angular.end(), 0);
      trial = angular;
      bool found = false;
      while (!found && std::next_permutation(trial.begin() + 1, trial.end())) {
        apply_order(cg, he, G, trial);
        found = quads_through(cg, he, G) == k;
      }
      if (found) ++st_.unified_orders_changed;
      else apply_order(cg, he, G, angular);
    }
}

}  // namespace lq::extract_detail
