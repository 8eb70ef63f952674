// Steps 0-1 of extract_quads.h: face records, edge transitions, and the snapping of (u,v) to exact fixed point.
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

void Extractor::build_faces() {
  const int nf = int(mesh_.n_faces());
  if (param_.corner_uv.rows() != nf || param_.corner_uv.cols() != 6)
    throw InputError("parametrization: corner_uv is " + std::to_string(param_.corner_uv.rows()) + " by " +
                     std::to_string(param_.corner_uv.cols()) + ", expected " + std::to_string(nf) +
                     " by 6");
  faces_.assign(nf, FaceRec{});
  raw_.assign(nf, {});
  vertex_corner_face_.assign(mesh_.n_vertices(), -1);
  vertex_corner_k_.assign(mesh_.n_vertices(), -1);
  for (auto fh : mesh_.faces()) {
    const int f = fh.idx();
    FaceRec& fr = faces_[f];
    int k = 0;
    for (auto vh : mesh_.fv_range(fh)) {
      if (k >= 3) throw InputError("face " + std::to_string(f) + " is not a triangle");
      fr.v[k++] = vh.idx();
    }
    if (k != 3) throw InputError("face " + std::to_string(f) + " is not a triangle");
    for (int c = 0; c < 6; ++c) {
      const double x = param_.corner_uv(f, c);
      if (!std::isfinite(x) || std::abs(x) >= kMaxAbsUv)
        throw InputError("parametrization: face " + std::to_string(f) + " has a non-finite or too large (u,v)");
      raw_[f][c] = x;
    }
    for (int c = 0; c < 3; ++c) {
      fr.opp[c] = -1;
      if (vertex_corner_face_[fr.v[c]] < 0) {
        vertex_corner_face_[fr.v[c]] = f;
        vertex_corner_k_[fr.v[c]] = c;
      }
    }
    for (auto heh : mesh_.fh_range(fh)) {
      const int from = mesh_.from_vertex_handle(heh).idx();
      for (int c = 0; c < 3; ++c)
        if (fr.v[c] == from) fr.edge[c] = mesh_.edge_handle(heh).idx();
    }
  }
  // Opposite faces and raw transitions, once per edge.
  for (auto eh : mesh_.edges()) {
    if (mesh_.is_boundary(eh)) continue;
    const auto h0 = mesh_.halfedge_handle(eh, 0), h1 = mesh_.halfedge_handle(eh, 1);
    const int f = mesh_.face_handle(h0).idx(), g = mesh_.face_handle(h1).idx();
    const int a = mesh_.from_vertex_handle(h0).idx(), b = mesh_.to_vertex_handle(h0).idx();
    const int kf = corner_of(f, a), kg = corner_of(g, b);  // edge a->b in f, b->a in g
    faces_[f].opp[kf] = g;
    faces_[f].opp_k[kf] = kg;
    faces_[g].opp[kg] = f;
    faces_[g].opp_k[kg] = kf;
    const Tr t = raw_transition(f, kf, g, kg);
    faces_[f].tr[kf] = t;
    faces_[g].tr[kg] = inverse(t);
    if (!t.identity()) ++st_.seam_edges;
  }
}

int Extractor::corner_of(int f, int v) const {
  for (int c = 0; c < 3; ++c)
    if (faces_[f].v[c] == v) return c;
  return -1;
}

Tr Extractor::raw_transition(int f, int kf, int g, int kg) {
  auto uvf = [&](int c) { return Eigen::Vector2d(raw_[f][2 * c], raw_[f][2 * c + 1]); };
  auto uvg = [&](int c) { return Eigen::Vector2d(raw_[g][2 * c], raw_[g][2 * c + 1]); };
  const Eigen::Vector2d fa = uvf(kf), fb = uvf((kf + 1) % 3);
  const Eigen::Vector2d ga = uvg((kg + 1) % 3), gb = uvg(kg);
  const Eigen::Vector2d ef = fb - fa, eg = gb - ga;
  auto rotd = [](const Eigen::Vector2d& p, int r) {
    switch (r) {
      case 0: return p;
      case 1: return Eigen::Vector2d(-p.y(), p.x());
      case 2: return Eigen::Vector2d(-p.x(), -p.y());
      default: return Eigen::Vector2d(p.y(), -p.x());
    }
  };
  int best = 0;
  if (ef.norm() < 1e-9 || eg.norm() < 1e-9) {
    // Degenerate in (u,v): the rotation is invisible here; the translation decides (prefer r=0).
    ++st_.ambiguous_transitions;
    double best_err = 1e300;
    for (int r = 0; r < 4; ++r) {
      const Eigen::Vector2d t = ga - rotd(fa, r);
      const double err = (t - t.array().round().matrix()).norm() + 1e-6 * r;
      if (err < best_err) best_err = err, best = r;
    }
  } else {
    double best_err = 1e300;
    for (int r = 0; r < 4; ++r) {
      const double err = (rotd(ef, r) - eg).squaredNorm();
      if (err < best_err) best_err = err, best = r;
    }
  }
  const Eigen::Vector2d t = 0.5 * ((ga - rotd(fa, best)) + (gb - rotd(fb, best)));
  return {best, {I64(std::llround(t.x())) * kOne, I64(std::llround(t.y())) * kOne}};
}

bool Extractor::ray_taken_after(int f, int k) const {
  const FaceRec& f0 = faces_[f];
  const P2 ray = f0.uv[(k + 2) % 3] - f0.uv[k];
  Tr acc;
  for (int step = 0; step <= int(faces_.size()); ++step) {
    const int ke = (k + 2) % 3, g = faces_[f].opp[ke];
    if (g < 0) return false;
    acc = compose(faces_[f].tr[ke], acc);
    k = faces_[f].opp_k[ke], f = g;
    if (faces_[f].sgn == 0) continue;
    const P2 r = rot(ray, acc.r), a = faces_[f].uv[(k + 1) % 3] - faces_[f].uv[k];
    return cross_sign(r, a) == 0 && sign128(__int128(r.x) * a.x + __int128(r.y) * a.y) > 0;
  }
  return false;
}

bool Extractor::ray_taken_before(int f, int k) const {
  const FaceRec& f0 = faces_[f];
  const P2 ray = f0.uv[(k + 1) % 3] - f0.uv[k];
  Tr acc;
  for (int step = 0; step <= int(faces_.size()); ++step) {
    const int g = faces_[f].opp[k];
    if (g < 0) return false;
    acc = compose(faces_[f].tr[k], acc);
    k = (faces_[f].opp_k[k] + 1) % 3, f = g;
    if (faces_[f].sgn == 0) continue;
    const P2 r = rot(ray, acc.r), b = faces_[f].uv[(k + 2) % 3] - faces_[f].uv[k];
    return cross_sign(r, b) == 0 && sign128(__int128(r.x) * b.x + __int128(r.y) * b.y) > 0;
  }
  return false;
}

void Extractor::sanitize() {
  const int nv = int(mesh_.n_vertices());
  std::vector<char> done(faces_.size() * 3, 0);
  vertex_singular_.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const int f0 = vertex_corner_face_[v];
    if (f0 < 0) continue;
    const int k0 = vertex_corner_k_[v];
    // Collect the fan and its holonomy.
    std::vector<std::array<int, 2>> fan;
    std::vector<Tr> trs;
    walk_fan(f0, k0, [&](int f, int k, const Tr& acc) {
      fan.push_back({f, k});
      trs.push_back(acc);
    });
    const int sf = fan[0][0], sk = fan[0][1];
    P2 p{snap(raw_[sf][2 * sk]), snap(raw_[sf][2 * sk + 1])};
    const int last_f = fan.back()[0], last_k = fan.back()[1];
    const int ke = (last_k + 2) % 3;
    if (faces_[last_f].opp[ke] == sf && faces_[last_f].opp_k[ke] == sk) {
      const Tr hol = compose(faces_[last_f].tr[ke], trs.back());
      const P2 t = hol.t;
      if (hol.r != 0) ++st_.singular_vertices, vertex_singular_[v] = 1;
      switch (hol.r) {
        case 0:
          if (t.x != 0 || t.y != 0) ++st_.inconsistent_vertices;
          break;
        case 1: p = {(t.x - t.y) / 2, (t.x + t.y) / 2}; break;
        case 2: p = {t.x / 2, t.y / 2}; break;
        default: p = {(t.x + t.y) / 2, (t.y - t.x) / 2}; break;
      }
    }
    for (size_t i = 0; i < fan.size(); ++i) {
      faces_[fan[i][0]].uv[fan[i][1]] = trs[i](p);
      done[fan[i][0] * 3 + fan[i][1]] = 1;
    }
  }
  for (auto& fr : faces_) {
    fr.sgn = orient(fr.uv[0], fr.uv[1], fr.uv[2]);
    if (fr.sgn < 0) ++st_.flipped_faces;
    if (fr.sgn == 0) ++st_.degenerate_faces;
  }
  count_branch_vertices();
}

void Extractor::count_branch_vertices() {
  for (int v = 0; v < int(mesh_.n_vertices()); ++v) {
    if (vertex_corner_face_[v] < 0 || vertex_singular_[v]) continue;
    double angle = 0;
    bool interior = true;
    walk_fan(vertex_corner_face_[v], vertex_corner_k_[v], [&](int f, int k, const Tr&) {
      const FaceRec& fr = faces_[f];
      const P2 a = fr.uv[(k + 1) % 3] - fr.uv[k], b = fr.uv[(k + 2) % 3] - fr.uv[k];
      angle += std::atan2(to_d(a.x) * to_d(b.y) - to_d(a.y) * to_d(b.x), to_d(a.x) * to_d(b.x) + to_d(a.y) * to_d(b.y));
      if (fr.opp[(k + 2) % 3] < 0) interior = false;
    });
    // Without holonomy the sum is a whole number of turns; halfway between one and two decides.
    if (interior && angle > 3 * M_PI) ++st_.branch_vertices;
  }
}

}  // namespace lq::extract_detail
