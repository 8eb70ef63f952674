// Step 4 of extract_quads.h: unifying fold copies, one edge per neighbour, and the face cycles.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "extractor.h"
#include "lq/util/errors.h"

namespace lq::extract_detail {

void Extractor::unite_collapsed_edges(CopyMerger& merger) {
  for (int f = 0; f < int(faces_.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const FaceRec& fr = faces_[f];
      const int a = fr.v[k], b = fr.v[(k + 1) % 3];
      if (fr.uv[k] != fr.uv[(k + 1) % 3] || vertex_gp_[a] < 0 || vertex_gp_[b] < 0) continue;
      // Chart map host(b) -> f -> host(a); both ends are corners of f, so no seam is crossed.
      const int r_ba = mod4(chart_rotation(b, f) - chart_rotation(a, f));
      merger.join_exact(vertex_gp_[a], vertex_gp_[b], r_ba);
    }
}

int Extractor::grid_point_on_element(int f, int element, P2 q, int& r_host_to_f) const {
  const FaceRec& fr = faces_[f];
  if (element < 3) {
    if (fr.uv[element] != q) return -1;
    r_host_to_f = chart_rotation(fr.v[element], f);
    return vertex_gp_[fr.v[element]];
  }
  const int k = element - 3;
  const P2 a = fr.uv[k], b = fr.uv[(k + 1) % 3];
  if (a == b || a == q || b == q || orient(a, b, q) != 0) return -1;
  if (q.x < std::min(a.x, b.x) || q.x > std::max(a.x, b.x) || q.y < std::min(a.y, b.y) || q.y > std::max(a.y, b.y))
    return -1;
  // Edge points are keyed in the chart of the canonical side (find_grid_points).
  const auto h0 = mesh_.halfedge_handle(EdgeHandle(fr.edge[k]), 0);
  const bool canonical = mesh_.is_boundary(h0) || mesh_.face_handle(h0).idx() == f;
  const P2 qc = canonical ? q : fr.tr[k](q);
  auto it = point_index_.find(Key{1, fr.edge[k], qc.x, qc.y});
  if (it == point_index_.end()) return -1;
  r_host_to_f = canonical ? 0 : mod4(-fr.tr[k].r);
  return it->second;
}

void Extractor::unite_across_flat_faces(CopyMerger& merger) {
  for (int f = 0; f < int(faces_.size()); ++f) {
    const FaceRec& fr = faces_[f];
    if (fr.sgn != 0 || (fr.uv[0] == fr.uv[1] && fr.uv[1] == fr.uv[2])) continue;
    const I64 lo_x = std::min({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x}), hi_x = std::max({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x});
    const I64 lo_y = std::min({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y}), hi_y = std::max({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y});
    for (I64 j = ceil_div(lo_y); j <= floor_div(hi_y); ++j)
      for (I64 i = ceil_div(lo_x); i <= floor_div(hi_x); ++i) {
        const P2 q{i * kOne, j * kOne};
        int first = -1, r_first = 0;
        for (int element = 0; element < 6; ++element) {
          int r = 0;
          const int gp = grid_point_on_element(f, element, q, r);
          if (gp < 0) continue;
          if (first < 0) {
            first = gp, r_first = r;
            continue;
          }
          // Chart map host(gp) -> f -> host(first).
          if (merger.join_exact(first, gp, mod4(r - r_first))) ++st_.flat_face_joins;
        }
      }
  }
}

void Extractor::unite_shared_arrivals(CopyMerger& merger) {
  std::vector<int> first(slots_.size(), -1);  // target slot -> first slot arriving there
  for (int s = 0; s < int(slots_.size()); ++s) {
    const Slot& sl = slots_[s];
    if (sl.target < 0 || sl.target_slot < 0 || sl.zero) continue;
    int& f = first[sl.target_slot];
    if (f < 0) {
      f = s;
      continue;
    }
    const Slot& o = slots_[f];
    if (o.gp == sl.gp) continue;
    // Chart map: host(sl.gp) -> host(target) -> host(o.gp).
    if (merger.join_copies(o.gp, sl.gp, mod4(o.rot_to_start - sl.rot_to_start))) ++st_.shared_arrival_joins;
  }
}

int Extractor::chart_rotation(int v, int f) const {
  int r = 0;
  bool found = false;
  walk_fan(vertex_corner_face_[v], vertex_corner_k_[v], [&](int g, int, const Tr& acc) {
    if (g == f && !found) r = acc.r, found = true;
  });
  return r;
}

Eigen::Vector3d Extractor::face_normal3(int f) const {
  const FaceRec& fr = faces_[f];
  const Eigen::Vector3d a = point3(fr.v[0]);
  return (point3(fr.v[1]) - a).cross(point3(fr.v[2]) - a);
}

void Extractor::build_merged_slots(int G, const std::vector<int>& mem, const std::vector<int>& group, const std::vector<int>& rep,
                        std::vector<GSlot>& out) const {
  int sum = 0;
  Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
  bool boundary = false;
  for (int p : mem) {
    sum += gps_[p].sign;
    nrm += face_normal3(gps_[p].host);
    for (int s = gps_[p].slot_begin; s < gps_[p].slot_end; ++s) boundary |= slots_[s].gap_after;
  }
  const int sense = sum >= 0 ? 1 : -1;
  if (nrm.norm() <= 0) nrm = Eigen::Vector3d::UnitZ();
  nrm.normalize();
  Eigen::Vector3d t1 = nrm.unitOrthogonal(), t2 = nrm.cross(t1);
  std::vector<std::pair<int, int>> best;  // (target group, slot)
  for (int p : mem)
    for (int s = gps_[p].slot_begin; s < gps_[p].slot_end; ++s) {
      const Slot& sl = slots_[s];
      if (sl.target < 0 || group[sl.target] == G) continue;
      const int tg = group[sl.target];
      auto it = std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first == tg; });
      if (it == best.end()) best.emplace_back(tg, s);
      else if (faces_[sl.face].sgn == sense && faces_[slots_[it->second].face].sgn != sense) it->second = s;
    }
  // When the copies lie on different sheets of a fold, a copy off to one side sees its neighbours
  // in the wrong order: the angles are taken around the centre of the neighbours then. At a
  // boundary the neighbours lie on one side, so the angles are taken around the copy itself.
  Eigen::Vector3d c = gps_[rep[G]].pos;
  bool mixed = false;
  for (int p : mem) mixed |= gps_[p].sign != gps_[mem[0]].sign;
  if (!boundary && mixed && best.size() >= 3) {
    c.setZero();
    for (const auto& tb : best) c += gps_[slots_[tb.second].target].pos;
    c /= double(best.size());
  }
  std::vector<std::pair<double, int>> order;
  for (const auto& [tg, s] : best) {
    const Eigen::Vector3d d = gps_[slots_[s].target].pos - c;
    order.emplace_back(std::atan2(d.dot(t2), d.dot(t1)), s);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [ang, s] : order) out.push_back({s, false, false, -1, -1});
  if (boundary && order.size() >= 2) {  // the widest angular gap faces the boundary
    int widest = 0;
    double gap = -1;
    for (size_t i = 0; i < order.size(); ++i) {
      double d = (i + 1 < order.size() ? order[i + 1].first : order[0].first + 2 * M_PI) - order[i].first;
      if (d > gap) gap = d, widest = int(i);
    }
    out[widest].gap_after = true;
  }
}

void Extractor::join_parallel_slots(std::vector<GSlot>& list, const std::vector<int>& group,
                                    const std::vector<std::vector<int>>& members, std::vector<int>& slot_gindex) {
  const int n = int(list.size());
  auto target_group = [&](int i) { return group[slots_[list[i].slot].target]; };
  for (int i = 0; i < n; ++i) {
    if (list[i].removed || list[i].gap_after) continue;
    int j = (i + 1) % n;
    while (j != i && list[j].removed && list[j].slot < 0) j = (j + 1) % n;  // skip fold-internal ones
    if (j == i || list[j].removed || target_group(i) != target_group(j)) continue;
    if (members[target_group(i)].size() < 2) continue;
    // The face between the two edges has collapsed: they are one edge of the unified point.
    list[i].gap_after = list[j].gap_after;
    slot_gindex[list[j].slot] = i;
    list[j].removed = true;
    list[j].slot = -1;
    ++st_.parallel_edges_joined;
  }
}

CopyMergeLimits Extractor::merge_limits() const {
  CopyMergeLimits lim;
  lim.max_distance = options_.max_copy_distance * st_.grid_unit;
  lim.max_fold_depth = options_.max_fold_depth;
  lim.max_rounds = options_.max_fold_rounds;
  lim.max_fold_share = options_.max_fold_share;
  return lim;
}

void Extractor::merge_copies(CopyMerger& merger) {
  for (const Slot& s : slots_) {
    if (s.target < 0 || !s.zero) continue;
    ++st_.zero_length_edges;
    if (options_.merge_fold_copies) merger.join_exact(s.gp, s.target, s.rot_to_start);
  }
  if (!options_.merge_fold_copies) return;
  unite_collapsed_edges(merger);
  if (options_.unite_across_flat_faces) unite_across_flat_faces(merger);
  unite_shared_arrivals(merger);
  merger.fold_same_label_edges();
  const CopyMergeReport& r = merger.report();
  st_.exact_copy_joins = r.exact_joins;
  st_.folded_copies = r.fold_joins;
  st_.rejected_far_joins = r.rejected_far;
  st_.rejected_cone_joins = r.rejected_cone;
  st_.rejected_unflipped_joins = r.rejected_unflipped;
  st_.rejected_deep_joins = r.rejected_depth;
  st_.fold_rounds = r.rounds;
  st_.fold_merging_capped = r.capped;
  st_.fold_merging_too_many = r.too_many;
  st_.fold_merging_fell_back = r.fell_back;
  st_.max_copy_distance_found = r.max_join_distance;
}

void Extractor::keep_unclosed_position(const std::vector<int>& cycle, const std::vector<int>& rep) {
  if (cycle.empty() || st_.unclosed_face_positions.size() >= 1000) return;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int G : cycle) c += gps_[rep[G]].pos;
  st_.unclosed_face_positions.push_back(c / double(cycle.size()));
}

Extractor::CopyGroups Extractor::group_copies(CopyMerger& merger) {
  const int n = int(gps_.size());
  CopyGroups cg;
  cg.group.resize(n);
  std::vector<int> group_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int root = merger.find(i);
    if (group_of_root[root] < 0) {
      group_of_root[root] = int(cg.members.size());
      cg.members.emplace_back();
    }
    cg.group[i] = group_of_root[root];
    cg.members[cg.group[i]].push_back(i);
  }
  const int ng = int(cg.members.size());
  for (const auto& m : cg.members) st_.merged_grid_points += int(m.size()) - 1;
  // Group positions: the copy on the best-oriented sheet.
  cg.rep.resize(ng);
  for (int G = 0; G < ng; ++G) {
    int best = cg.members[G][0];
    for (int p : cg.members[G])
      if (gps_[p].sign > gps_[best].sign) best = p;
    cg.rep[G] = best;
  }
  cg.slots.resize(ng);
  cg.slot_gindex.assign(slots_.size(), -1);
  cg.merged.assign(ng, 0);
  return cg;
}

void Extractor::list_single_point_slots(int G, CopyGroups& cg) {
  const int p = cg.members[G][0];
  const GridPoint& g = gps_[p];
  std::vector<GSlot> all;
  for (int s = g.slot_begin; s < g.slot_end; ++s) {
    const Slot& sl = slots_[s];
    const bool internal = options_.merge_fold_copies && sl.zero && sl.target == p;
    all.push_back({s, sl.gap_after, sl.target < 0 && !internal, -1, -1});
    if (internal) all.back().removed = true, all.back().slot = -1;
  }
  cg.slots[G] = all;
  for (int i = 0; i < int(all.size()); ++i)
    if (all[i].slot >= 0) cg.slot_gindex[all[i].slot] = i;
  join_parallel_slots(cg.slots[G], cg.group, cg.members, cg.slot_gindex);
}

void Extractor::list_unified_slots(int G, CopyGroups& cg) {
  const auto& mem = cg.members[G];
  cg.merged[G] = 1;
  build_merged_slots(G, mem, cg.group, cg.rep, cg.slots[G]);
  // Place the unified point at the copy nearest to the mean of its neighbours: the copies may
  // lie on different sheets of the fold, some far from where the cancelled map puts the point.
  if (cg.slots[G].empty()) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const GSlot& gs : cg.slots[G]) mean += gps_[slots_[gs.slot].target].pos;
  mean /= double(cg.slots[G].size());
  double best = 1e300;
  for (int p : mem) {
    const double d = (gps_[p].pos - mean).squaredNorm();
    if (d < best) best = d, cg.rep[G] = p;
  }
}

int Extractor::group_slot_of_arrival(const CopyGroups& cg, int source_group, int t, int q) const {
  if (t < 0) return -1;
  const int G = cg.group[q];
  if (!cg.merged[G]) return cg.slot_gindex[t];
  for (int i = 0; i < int(cg.slots[G].size()); ++i)
    if (cg.group[slots_[cg.slots[G][i].slot].target] == source_group) return i;
  return -1;
}

void Extractor::match_reciprocal_slots(CopyGroups& cg) {
  const int ng = int(cg.members.size());
  auto& gsl = cg.slots;
  for (int G = 0; G < ng; ++G)
    for (auto& gs : gsl[G]) {
      if (gs.removed) continue;
      const Slot& sl = slots_[gs.slot];
      gs.target_group = cg.group[sl.target];
      gs.target_index = group_slot_of_arrival(cg, G, sl.target_slot, sl.target);
    }
  for (int G = 0; G < ng; ++G)
    for (int i = 0; i < int(gsl[G].size()); ++i) {
      GSlot& gs = gsl[G][i];
      if (gs.removed) continue;
      bool ok = gs.target_index >= 0;
      if (ok) {
        const GSlot& back = gsl[gs.target_group][gs.target_index];
        ok = !back.removed && back.target_group == G && back.target_index == i;
      }
      if (!ok) gs.target_index = -2;  // mark, remove after the pass so pairs stay symmetric
    }
  for (auto& list : gsl)
    for (auto& gs : list)
      if (!gs.removed && gs.target_index == -2) {
        gs.removed = true;
        ++st_.unmatched_half_edges;
      }
}

Extractor::HalfEdges Extractor::link_half_edges(const CopyGroups& cg) const {
  const int ng = int(cg.members.size());
  const auto& gsl = cg.slots;
  HalfEdges he;
  he.offset.assign(ng + 1, 0);
  for (int G = 0; G < ng; ++G) he.offset[G + 1] = he.offset[G] + int(gsl[G].size());
  const int nh = he.offset[ng];
  he.next.assign(nh, -1);
  he.crosses_boundary.assign(nh, 0);
  he.crosses_removed.assign(nh, 0);
  for (int G = 0; G < ng; ++G)
    for (int i = 0; i < int(gsl[G].size()); ++i) {
      const GSlot& gs = gsl[G][i];
      if (gs.removed) continue;
      const auto& tl = gsl[gs.target_group];
      const int m = int(tl.size());
      int j = gs.target_index;
      bool gap = false, rem = false;
      for (int c = 0; c < m; ++c) {
        j = (j - 1 + m) % m;
        gap |= tl[j].gap_after;
        if (!tl[j].removed) break;
        if (tl[j].slot >= 0) rem = true;  // a dead or unmatched direction, not a fold-internal one
      }
      const int h = he.offset[G] + i;
      he.next[h] = he.offset[gs.target_group] + j;
      he.crosses_boundary[h] = gap;
      he.crosses_removed[h] = rem;
    }
  he.group_of_half.resize(nh);
  for (int G = 0; G < ng; ++G)
    for (int i = he.offset[G]; i < he.offset[G + 1]; ++i) he.group_of_half[i] = G;
  return he;
}

QuadMesh Extractor::emit_face_cycles(const CopyGroups& cg, const HalfEdges& he) {
  const int ng = int(cg.members.size());
  const int nh = he.offset[ng];
  QuadMesh out;
  std::vector<int> out_index(ng, -1);
  std::vector<Eigen::Vector3d> pos;
  std::vector<char> seen(nh, 0);
  for (int G = 0; G < ng; ++G)
    for (int i = 0; i < int(cg.slots[G].size()); ++i) {
      const int h0 = he.offset[G] + i;
      if (cg.slots[G][i].removed || seen[h0]) continue;
      std::vector<int> cycle;
      bool boundary = false, missing = false;
      int h = h0;
      while (!seen[h]) {
        seen[h] = 1;
        cycle.push_back(he.group_of_half[h]);
        boundary |= he.crosses_boundary[h] != 0;
        missing |= he.crosses_removed[h] != 0;
        h = he.next[h];
        if (h < 0) {
          missing = true;
          break;
        }
      }
      if (missing) {
        ++st_.missing_face_cycles;
        keep_unclosed_position(cycle, cg.rep);
        continue;
      }
      if (boundary) {
        ++st_.boundary_loops;
        continue;
      }
      if (cycle.size() < 3) {
        ++st_.degenerate_cycles;
        continue;
      }
      if (int(cycle.size()) > options_.max_face_size) {
        ++st_.oversized_cycles;
        keep_unclosed_position(cycle, cg.rep);
        continue;
      }
      std::vector<int> face;
      for (int Gv : cycle) {
        if (out_index[Gv] < 0) {
          out_index[Gv] = int(pos.size());
          pos.push_back(gps_[cg.rep[Gv]].pos);
        }
        face.push_back(out_index[Gv]);
      }
      out.faces.push_back(std::move(face));
    }
  out.vertices.resize(Eigen::Index(pos.size()), 3);
  for (size_t i = 0; i < pos.size(); ++i) out.vertices.row(Eigen::Index(i)) = pos[i].transpose();
  return out;
}

QuadMesh Extractor::build_mesh() {
  CopyMerger merger(gps_, slots_, merge_limits());
  merge_copies(merger);
  CopyGroups cg = group_copies(merger);
  // Group slot lists in counter-clockwise order.
  for (int G = 0; G < int(cg.members.size()); ++G) {
    if (cg.members[G].size() == 1) list_single_point_slots(G, cg);
    else list_unified_slots(G, cg);
  }
  match_reciprocal_slots(cg);
  // Half-edge ids and the face permutation: next = clockwise neighbour of the arriving slot.
  HalfEdges he = link_half_edges(cg);
  choose_unified_orders(cg, he);
  return emit_face_cycles(cg, he);
}

}  // namespace lq::extract_detail
