// Step 3 of extract_quads.h: tracing iso-lines from every grid point through triangles, folds and seams.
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

bool Extractor::in_closed(int f, P2 q) const {
  const FaceRec& fr = faces_[f];
  if (fr.sgn != 0) {
    for (int k = 0; k < 3; ++k)
      if (orient(fr.uv[k], fr.uv[(k + 1) % 3], q) * fr.sgn < 0) return false;
    return true;
  }
  for (int k = 0; k < 3; ++k) {  // degenerate: on one of the segments
    const P2 a = fr.uv[k], b = fr.uv[(k + 1) % 3];
    if (orient(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y))
      return true;
  }
  return false;
}

int Extractor::locate(int f, P2 q, int& where) const {
  const FaceRec& fr = faces_[f];
  for (int k = 0; k < 3; ++k)
    if (fr.uv[k] == q) {
      where = vertex_code(k);
      return vertex_gp_[fr.v[k]];
    }
  for (int k = 0; k < 3; ++k) {
    const P2 a = fr.uv[k], b = fr.uv[(k + 1) % 3];
    if (orient(a, b, q) != 0) continue;
    if (fr.sgn == 0 && !(std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
                         q.y <= std::max(a.y, b.y)))
      continue;
    where = edge_code(k);
    const int e = fr.edge[k];
    const auto h0 = mesh_.halfedge_handle(EdgeHandle(e), 0);
    const bool canonical = mesh_.is_boundary(h0) || mesh_.face_handle(h0).idx() == f;
    const P2 qc = canonical ? q : fr.tr[k](q);
    auto it = point_index_.find(Key{1, e, qc.x, qc.y});
    return it == point_index_.end() ? -1 : it->second;
  }
  where = kNone;
  auto it = point_index_.find(Key{2, f, q.x, q.y});
  return it == point_index_.end() ? -1 : it->second;
}

int Extractor::arrival_slot(int q, int f, int a, int where, int& hq) const {
  const GridPoint& g = gps_[q];
  for (int s = g.slot_begin; s < g.slot_end; ++s)
    if (slots_[s].face == f && slots_[s].dir == a) {
      hq = slots_[s].hr;
      return s;
    }
  // The direction runs along an edge and was assigned to the face on its other side.
  const FaceRec& fr = faces_[f];
  int ks[2] = {-1, -1};
  if (where >= 3) ks[0] = where - 3;
  if (where >= 0 && where < 3) ks[0] = where, ks[1] = (where + 2) % 3;
  for (int k : ks) {
    if (k < 0 || fr.opp[k] < 0) continue;
    const int h = fr.opp[k], ah = mod4(a + fr.tr[k].r);
    for (int s = g.slot_begin; s < g.slot_end; ++s)
      if (slots_[s].face == h && slots_[s].dir == ah) {
        hq = mod4(slots_[s].hr + fr.tr[k].r);
        return s;
      }
  }
  if (where >= 0 && where < 3) return arrival_slot_in_fan(q, f, a, where, hq);
  return -1;
}

int Extractor::arrival_slot_in_fan(int q, int f, int a, int k, int& hq) const {
  const GridPoint& g = gps_[q];
  auto match = [&](int h, const Tr& t) {
    for (int s = g.slot_begin; s < g.slot_end; ++s)
      if (slots_[s].face == h && slots_[s].dir == mod4(a + t.r)) {
        hq = mod4(slots_[s].hr + t.r);
        return s;
      }
    return -1;
  };
  // Walk counter-clockwise and clockwise at once, one corner per step, so that the owner nearest
  // to the arrival corner wins; t accumulates the chart map f -> current face.
  int fc = f, kc = k, fw = f, kw = k;
  Tr tc, tw;
  bool ccw_open = true, cw_open = true;
  for (int step = 0; step < int(faces_.size()) && (ccw_open || cw_open); ++step) {
    if (ccw_open) {
      const int ke = (kc + 2) % 3, h = faces_[fc].opp[ke];
      if (h < 0) {
        ccw_open = false;
      } else {
        tc = compose(faces_[fc].tr[ke], tc);
        kc = faces_[fc].opp_k[ke], fc = h;
        if (fc == f && kc == k) ccw_open = false;
        else if (const int s = match(fc, tc); s >= 0) return s;
      }
    }
    if (cw_open) {
      const int h = faces_[fw].opp[kw];
      if (h < 0) {
        cw_open = false;
      } else {
        tw = compose(faces_[fw].tr[kw], tw);
        kw = (faces_[fw].opp_k[kw] + 1) % 3, fw = h;
        if (fw == f && kw == k) cw_open = false;
        else if (const int s = match(fw, tw); s >= 0) return s;
      }
    }
  }
  return -1;
}

Extractor::LineFrame Extractor::line_frame(const FaceRec& fr, P2 A, int d) {
  LineFrame lf;
  for (int k = 0; k < 3; ++k) {
    const P2 w = rot(fr.uv[k] - A, -d);
    lf.side[k] = sgn64(w.y);
    lf.along[k] = double(w.x);
    lf.perp[k] = double(w.y);
  }
  return lf;
}

double Extractor::LineFrame::edge_x(int k) const {
  const int k1 = (k + 1) % 3;
  return along[k] + (0.0 - perp[k]) * (along[k1] - along[k]) / (perp[k1] - perp[k]);
}

int Extractor::trace_step_limit() const {
  // A grid edge normally crosses a handful of triangles; the default bound only stops a trace
  // caught in a broken map from running through the whole mesh for every direction.
  return options_.max_trace_steps > 0 ? options_.max_trace_steps : 1000 + int(20.0 * std::sqrt(double(faces_.size())));
}

bool Extractor::arrive_in_face(Slot& sl, const TraceState& t, const LineFrame& lf) {
  const P2 e = axis(t.d);
  // The first candidates past the entry point; at the start the point one step ahead.
  I64 m_lo = 1, m_hi = 1;
  if (!t.start) {
    double x_entry = 0;
    if (t.entry >= 3) x_entry = lf.edge_x(t.entry - 3);
    else if (t.entry >= 0) x_entry = lf.along[t.entry];
    const I64 m0 = I64(std::floor(x_entry / double(kOne))) - 1;
    m_lo = m0, m_hi = m0 + 3;
  }
  for (I64 m = m_lo; m <= m_hi; ++m) {
    const P2 q{t.A.x + m * e.x, t.A.y + m * e.y};
    if (!in_closed(t.f, q)) continue;
    int where = kNone;
    const int target = locate(t.f, q, where);
    if (target < 0) {
      ++st_.lost_grid_points;
      return true;
    }
    int hq = 0;
    const int ts = arrival_slot(target, t.f, mod4(t.d + 2), where, hq);
    sl.target = target;
    sl.target_slot = ts;
    sl.zero = (m == 0);
    sl.rot_to_start = mod4(sl.hr - t.acc - hq);
    return true;
  }
  return false;
}

int Extractor::exit_element(const LineFrame& lf, int entry) {
  int cand[6], nc = 0;
  for (int k = 0; k < 3; ++k)
    if (lf.side[k] == 0) cand[nc++] = vertex_code(k);
  for (int k = 0; k < 3; ++k)
    if (lf.side[k] * lf.side[(k + 1) % 3] < 0) cand[nc++] = edge_code(k);
  int exit = kNone;
  double best = -1e300;
  for (int i = 0; i < nc; ++i) {
    if (cand[i] == entry) continue;
    const double x = cand[i] >= 3 ? lf.edge_x(cand[i] - 3) : lf.along[cand[i]];
    if (x > best) best = x, exit = cand[i];
  }
  return exit;
}

bool Extractor::cross_edge(TraceState& t, int k) const {
  const FaceRec& fr = faces_[t.f];
  const int g = fr.opp[k];
  if (g < 0) return false;  // ran into the boundary
  const Tr& tr = fr.tr[k];
  t.acc += tr.r;
  t.A = tr(t.A);
  t.d = mod4(t.d + tr.r);
  const int gs = faces_[g].sgn;
  if (gs != 0 && t.cur_sign != 0 && gs != t.cur_sign) t.d = mod4(t.d + 2);  // fold: keep going on the surface
  if (gs != 0) t.cur_sign = gs;
  t.entry = edge_code(fr.opp_k[k]);
  t.f = g;
  return true;
}

void Extractor::trace(int si) {
  Slot& sl = slots_[si];
  const int limit = trace_step_limit();
  // acc: chart rotation start -> f; A: the start point, carried along in the current chart.
  TraceState t{sl.face, sl.dir, sl.entry, 0, faces_[sl.face].sgn, sl.start, true};
  for (int step = 0; step < limit; ++step) {
    const LineFrame lf = line_frame(faces_[t.f], t.A, t.d);
    if (arrive_in_face(sl, t, lf)) return;
    const int exit = exit_element(lf, t.entry);
    if (exit == kNone) return;  // touches the face in a single point: lost
    t.start = false;
    if (exit >= 3) {
      if (!cross_edge(t, exit - 3)) return;
      continue;
    }
    // Through a vertex that is not a grid point: continue in the corner that holds the direction.
    if (!pass_vertex(t.f, exit, t.A, t.d, t.acc, t.entry, t.cur_sign)) return;
  }
}

bool Extractor::pass_vertex(int& f, int k, P2& A, int& d, int& acc, int& entry, int& cur_sign) const {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int want = attempt == 0 ? d : mod4(d + 2);
    int found_f = -1, found_k = -1;
    Tr found_t;
    // walk_fan starts at a boundary or at (f,k); compute f's transform within the fan first.
    Tr t_first_to_f;
    bool have_f = false;
    walk_fan(f, k, [&](int g, int kg, const Tr& acc_t) {
      if (g == f && kg == k) t_first_to_f = acc_t, have_f = true;
    });
    if (!have_f) return false;
    const Tr t_f_to_first = inverse(t_first_to_f);
    walk_fan(f, k, [&](int g, int kg, const Tr& acc_t) {
      if (found_f >= 0 || (g == f && kg == k)) return;
      const Tr t = compose(acc_t, t_f_to_first);
      const FaceRec& gr = faces_[g];
      const int dg = mod4(want + t.r);
      if (in_sector(gr.uv[(kg + 1) % 3] - gr.uv[kg], gr.uv[(kg + 2) % 3] - gr.uv[kg], gr.sgn, dg, false,
                    !ray_taken_before(g, kg), !ray_taken_after(g, kg))) {
        found_f = g, found_k = kg, found_t = t;
      }
    });
    if (found_f < 0) continue;
    A = found_t(A);
    acc += found_t.r;
    d = mod4(want + found_t.r);
    f = found_f;
    entry = vertex_code(found_k);
    if (faces_[f].sgn != 0) cur_sign = faces_[f].sgn;
    return true;
  }
  return false;
}

void Extractor::trace_all() {
  const int n = int(slots_.size());
  st_.traced_half_edges = n;
  for (int i = 0; i < n; ++i) {
    trace(i);
    if (slots_[i].target < 0) ++st_.dead_end_traces;
    if ((i & 4095) == 0) report(progress_, 0.4 + 0.4 * double(i) / std::max(1, n), "extract: trace");
  }
}

}  // namespace lq::extract_detail
