#include "copy_merging.h"

#include <algorithm>
#include <unordered_map>
#include <utility>

namespace lq::extract_detail {

CopyMerger::CopyMerger(const std::vector<GridPoint>& gps, const std::vector<Slot>& slots,
                       const CopyMergeLimits& limits)
    : gps_(gps), slots_(slots), limits_(limits) {
  const int n = int(gps_.size());
  parent_.resize(n);
  prot_.assign(n, 0);
  depth_.assign(n, 0);
  members_.resize(n);
  for (int i = 0; i < n; ++i) parent_[i] = i, members_[i] = {i};
}

int CopyMerger::find(int x, int& r) {
  r = 0;
  int root = x;
  while (parent_[root] != root) r += prot_[root], root = parent_[root];
  int acc = r;
  while (parent_[x] != x) {  // path compression
    const int next = parent_[x], step = prot_[x];
    parent_[x] = root;
    prot_[x] = mod4(acc);
    acc -= step;
    x = next;
  }
  r = mod4(r);
  return root;
}

bool CopyMerger::any_member(int root, bool (*pred)(const GridPoint&)) const {
  for (int p : members_[root])
    if (pred(gps_[p])) return true;
  return false;
}

double CopyMerger::farthest_apart(int a, int b) const {
  double d = 0.0;
  for (int p : members_[a])
    for (int q : members_[b]) d = std::max(d, (gps_[p].pos - gps_[q].pos).norm());
  return d;
}

bool CopyMerger::unite(int p, int q, int r_qp, int depth, bool guarded) {
  int rp, rq;
  int a = find(p, rp), b = find(q, rq);
  if (a == b) return false;
  if (guarded) {
    const double d = farthest_apart(a, b);
    if (d > limits_.max_distance) {
      ++report_.rejected_far;
      return false;
    }
    report_.max_join_distance = std::max(report_.max_join_distance, d);
  }
  // Rotation of the chart map root(b) -> root(a): root b -> q (-rq), q -> p (r_qp), p -> root a (rp).
  int r_ba = mod4(-rq + r_qp + rp);
  if (members_[a].size() < members_[b].size()) std::swap(a, b), r_ba = mod4(-r_ba);
  parent_[b] = a;
  prot_[b] = r_ba;
  depth_[a] = std::max({depth_[a], depth_[b], depth});
  members_[a].insert(members_[a].end(), members_[b].begin(), members_[b].end());
  members_[b].clear();
  return true;
}

bool CopyMerger::join_exact(int p, int q, int r_qp) {
  if (!unite(p, q, r_qp, 0, false)) return false;
  ++report_.exact_joins;
  return true;
}

bool CopyMerger::join_copies(int p, int q, int r_qp) {
  if (!unite(p, q, r_qp, 0, true)) return false;
  ++report_.close_joins;
  return true;
}

void CopyMerger::fold_same_label_edges() {
  const int n = int(gps_.size());
  // Undo point: fold joins are dropped as a whole when they run away.
  const auto parent0 = parent_, prot0 = prot_, depth0 = depth_;
  const auto members0 = members_;
  auto on_fold = [](const GridPoint& g) { return g.sign <= 0; };
  auto on_cone = [](const GridPoint& g) { return g.on_cone; };
  bool changed = true;
  while (changed && report_.rounds < limits_.max_rounds) {
    changed = false;
    ++report_.rounds;
    std::vector<int> root(n), rrot(n);
    for (int i = 0; i < n; ++i) root[i] = find(i, rrot[i]);
    // Only sets that a fold produced (more than one copy), without a cone and not too deep.
    std::vector<char> source(n, 0);
    for (int i = 0; i < n; ++i) {
      if (root[i] != i || members_[i].size() < 2) continue;
      if (any_member(i, on_cone)) {
        ++report_.rejected_cone;
        continue;
      }
      if (depth_[i] >= limits_.max_fold_depth) {
        ++report_.rejected_depth;
        continue;
      }
      source[i] = 1;
    }
    std::unordered_map<long long, std::pair<int, int>> first;  // (root, label) -> (target, rot)
    for (int i = 0; i < n; ++i) {
      const int G = root[i];
      if (!source[G]) continue;
      for (int si = gps_[i].slot_begin; si < gps_[i].slot_end; ++si) {
        const Slot& sl = slots_[si];
        if (sl.target < 0 || sl.zero) continue;
        // A set that became part of another one this round is handled in the next round, so that
        // all rotations stored for its labels refer to one root.
        if (find(i) != G) {
          changed = true;
          break;
        }
        int rt;
        const int T = find(sl.target, rt);
        if (T == G) continue;
        const int rg = rrot[i];
        const int L = mod4(sl.label() + rg);
        // Rotation of the chart map T root -> G root along this edge.
        const int rTG = mod4(-rt + sl.rot_to_start + rg);
        const long long key = (long long)G * 4 + L;
        auto it = first.find(key);
        if (it == first.end()) {
          first.emplace(key, std::make_pair(sl.target, mod4(sl.rot_to_start + rg)));
          continue;
        }
        // The first edge's end, re-expressed under its current root.
        int r1;
        const int T1 = find(it->second.first, r1);
        if (T1 == T) continue;
        const int rT1G = mod4(it->second.second - r1);
        if (!any_member(T1, on_fold) && !any_member(T, on_fold)) {
          ++report_.rejected_unflipped;
          continue;
        }
        // label_G = label_T1 + rT1G = label_T + rTG, so T's chart -> T1's chart is rTG - rT1G.
        // The two ends themselves (not only their sets) must be close: q host -> T -> T1 -> p host.
        const int p = it->second.first, q = sl.target;
        if (unite(p, q, mod4(rt + rTG - rT1G - r1), depth_[G] + 1, true)) ++report_.fold_joins, changed = true;
      }
    }
  }
  report_.capped = changed;
  report_.too_many = report_.fold_joins > limits_.max_fold_share * double(n);
  if (report_.capped || report_.too_many) {
    parent_ = parent0, prot_ = prot0, depth_ = depth0, members_ = members0;
    report_.fell_back = true;
    report_.fold_joins = 0;
  }
}

}  // namespace lq::extract_detail
