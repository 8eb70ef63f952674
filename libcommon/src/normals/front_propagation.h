#pragma once
// Internal to the normals module: the compact mesh arrays of GeodesicBallMesh and the truncated
// front propagation shared by GeodesicBall (distances and partial areas) and GeodesicChart (the
// same distances plus a geodesic polar chart). See lq/normals/geodesic_ball.h for the method and
// its accuracy; this header only holds the machinery.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "lq/normals/geodesic_ball.h"

namespace lq {
namespace front {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline double sq(double x) { return x * x; }
inline double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Flat arrays in a cache-friendly local numbering (faces sorted along a Morton curve of their
// barycenters, vertices in order of first use), so that a front touches few cache lines and the
// inner loop never touches OpenMesh.
struct FaceHot {   // what the propagation reads
  int v[3];        // local vertex of corner k
  int degenerate;  // no usable planar unfolding: propagate through edges only
  double elen[3];  // |corner k -> corner k+1|
  // Triangle update of corner k from its opposite edge, in the frame with corner k+1 at the
  // origin and corner k+2 on the +x axis: corner k sits at (ak, hk), hk > 0. The frame is a
  // rotation (never a reflection) of the face frame below, as the corners are counter-clockwise.
  double ak[3], hk[3];
  double inv2L[3];  // 1 / (2 |edge opposite corner k|)
};
struct FaceCold {  // what the face quantities read
  int nb[3];       // local face across edge k = (corner k, corner k+1), -1 at the boundary
  double cd[3];    // |corner k - barycenter|
  double p[6];     // corners in the face plane: corner 0 at the origin, corner 1 on +x, corner 2 at y > 0
  double area;
};

}  // namespace front

struct GeodesicBallMesh::Data {
  int nf = 0;
  int nv = 0;
  std::vector<front::FaceHot> hot;
  std::vector<front::FaceCold> cold;
  std::vector<int> face_orig, face_local;  // local <-> original face index
  std::vector<int> vert_orig, vert_local;  // local <-> original vertex index
  std::vector<int> vf_start;               // CSR vertex -> 4 * face + corner (local)
  std::vector<int> vf;
  double max_edge = 0;
};

namespace front {

using Data = GeodesicBallMesh::Data;

struct VertexState {
  double dist = kInf;
  unsigned char state = 0;  // 0 unreached, 1 tentative, 2 accepted
  unsigned char near = 0;   // adjacent to a vertex within the radius
};

// The mutable state of one propagation, reused between calls (no allocation once warm).
struct Workspace {
  std::vector<VertexState> vs;
  std::vector<double> chart;  // 2 per local vertex: geodesic polar chart position (chart mode)
  std::vector<int> reached;   // local vertices with finite dist (for reset)
  std::vector<int> accepted;  // local vertices within r, in first acceptance order
  std::vector<unsigned> face_stamp;
  unsigned stamp = 0;
  std::vector<int> inner;     // local faces incident to accepted vertices
  std::vector<int> faces;     // output order: source, then inner faces each followed by its rim
                              // neighbours (faces with no corner within r but two reached corners)
  std::vector<std::pair<double, int>> heap;

  void init(const Data& d, bool with_chart) {
    vs.assign(d.nv, VertexState());
    face_stamp.assign(d.nf, 0);
    if (with_chart) chart.assign(2 * static_cast<size_t>(d.nv), 0.0);
  }
};

// Fast-marching triangle update of corner k of face H from the distances di, dj of corners k+1,
// k+2 (Kimmel-Sethian, in virtual-source form). +inf when the straight ray from the virtual
// source to corner k misses the opposite edge or the distances are inconsistent. `vs` receives
// the virtual source (a, -h) in the edge frame and where the ray crosses the edge, for
// chart_update.
struct VirtualSource {
  double a = 0, h = 0, t = 0;
};
inline double triangle_update(const FaceHot& H, int k, double di, double dj,
                              VirtualSource* vs = nullptr) {
  const double L = H.elen[(k + 1) % 3];
  const double a = (di * di - dj * dj + L * L) * H.inv2L[k];
  double h2 = di * di - a * a;
  if (h2 < 0) {
    if (h2 < -1e-9 * L * L) return kInf;
    h2 = 0;
  }
  const double h = std::sqrt(h2);  // virtual source at (a, -h)
  const double ak = H.ak[k], hk = H.hk[k];
  // The ray (a,-h) -> (ak,hk) crosses y = 0 at x = (a hk + ak h) / (h + hk), which must lie on
  // the edge [0, L].
  const double num = a * hk + ak * h, den = h + hk, tol = 1e-12 * L * den;
  if (num < -tol || num > L * den + tol) return kInf;
  if (vs) *vs = {a, h, num / (L * den)};
  return std::sqrt(sq(ak - a) + sq(hk + h));
}

// Chart position uk of corner k after a successful triangle_update, from the chart positions of
// corners k+1 (ui, distance di) and k+2 (uj, dj). The virtual source S maps to the chart origin;
// the rotation from the edge frame to the chart is the one taking S->p_i to u_i and S->p_j to u_j,
// blended by where the ray crosses the edge (both agree exactly on a developable surface).
inline void chart_update(const FaceHot& H, int k, const VirtualSource& vs, double di, double dj,
                         const double* ui, const double* uj, double* uk) {
  const double L = H.elen[(k + 1) % 3];
  const double t = std::min(1.0, std::max(0.0, vs.t));
  // u * conj(e) / |e|² is the unit rotation from e to u (|u| = |e| = d by construction).
  const double wi = di > 0 ? (1 - t) / (di * di) : 0.0, wj = dj > 0 ? t / (dj * dj) : 0.0;
  const double eix = -vs.a, ejx = L - vs.a, ey = vs.h;
  double rx = wi * (ui[0] * eix + ui[1] * ey) + wj * (uj[0] * ejx + uj[1] * ey);
  double ry = wi * (ui[1] * eix - ui[0] * ey) + wj * (uj[1] * ejx - uj[0] * ey);
  const double rn = std::sqrt(rx * rx + ry * ry);
  if (rn > 0) {
    rx /= rn;
    ry /= rn;
  } else {
    rx = 1;
    ry = 0;
  }
  const double ekx = H.ak[k] - vs.a, eky = H.hk[k] + vs.h;
  uk[0] = rx * ekx - ry * eky;
  uk[1] = rx * eky + ry * ekx;
}

// Chart position of a vertex reached through an edge only (Dijkstra update d + len): the radial
// extension of the chart position of the vertex it came from.
inline void radial_extension(const double* u, double d, double len, double* out) {
  if (d > 0) {
    const double s = (d + len) / d;
    out[0] = u[0] * s;
    out[1] = u[1] * s;
  } else {
    out[0] = len;
    out[1] = 0;
  }
}

// Truncated front propagation from the barycenter of local face `source` up to radius r, then the
// face list (w.faces). kChart also fills w.chart for every reached vertex, in the 2-D frame of the
// source face with its barycenter at the origin.
//
// Vertices within r are accepted in Dijkstra order, plus the ring of their neighbours just outside
// (`near`, so that the faces cut by the rim see final corner distances); farther vertices stay
// tentative and propagate nothing. Label-correcting: an accepted vertex that a later triangle
// improves is reopened (a vertex can be accepted before the triangle that carries its exact value
// is complete).
template <bool kChart>
void propagate(const Data& d, Workspace& w, int source, double r) {
  for (int v : w.reached) w.vs[v] = VertexState();
  w.reached.clear();
  w.accepted.clear();
  w.inner.clear();
  w.faces.clear();
  w.heap.clear();
  if (++w.stamp == 0) {  // wrapped: clear the stamps once every 2^32 calls
    std::fill(w.face_stamp.begin(), w.face_stamp.end(), 0u);
    w.stamp = 1;
  }
  const unsigned stamp = w.stamp;
  const double reopen_eps = 1e-9 * d.max_edge;
  bool reopened = false;
  auto greater = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first > b.first;
  };
  auto relax = [&](int v, double cand, bool from_inner, const double* u) {
    VertexState& s = w.vs[v];
    if (from_inner) s.near = 1;
    if (!(cand < s.dist)) return;
    if (s.state == 2) {
      if (!(cand < s.dist - reopen_eps)) return;
      s.state = 1;
      reopened = true;
    } else if (s.state == 0) {
      s.state = 1;
      w.reached.push_back(v);
    }
    s.dist = cand;
    if (kChart) {
      w.chart[2 * v] = u[0];
      w.chart[2 * v + 1] = u[1];
    }
    w.heap.emplace_back(cand, v);
    std::push_heap(w.heap.begin(), w.heap.end(), greater);
  };

  {
    const FaceCold& C = d.cold[source];
    const double gx = (C.p[0] + C.p[2] + C.p[4]) / 3.0, gy = (C.p[1] + C.p[3] + C.p[5]) / 3.0;
    for (int c = 0; c < 3; ++c) {
      const double u[2] = {C.p[2 * c] - gx, C.p[2 * c + 1] - gy};
      relax(d.hot[source].v[c], C.cd[c], true, u);
    }
  }

  double ua[2] = {0, 0}, ub[2] = {0, 0};
  while (!w.heap.empty()) {
    std::pop_heap(w.heap.begin(), w.heap.end(), greater);
    const auto [dv, v] = w.heap.back();
    w.heap.pop_back();
    VertexState& sv = w.vs[v];
    if (dv > sv.dist || sv.state == 2) continue;  // stale entry (lazy decrease-key)
    const bool inner = dv <= r;
    if (!inner && !sv.near) continue;
    sv.state = 2;
    if (inner) w.accepted.push_back(v);
    const double* uv = kChart ? &w.chart[2 * v] : nullptr;
    for (int slot = d.vf_start[v]; slot < d.vf_start[v + 1]; ++slot) {
      const int f = d.vf[slot] >> 2;
      const int c = d.vf[slot] & 3;
      const FaceHot& H = d.hot[f];
      const int ca = c == 2 ? 0 : c + 1, cb = c == 0 ? 2 : c - 1;
      const int a = H.v[ca], b = H.v[cb];
      if (inner && w.face_stamp[f] != stamp) {
        w.face_stamp[f] = stamp;
        w.inner.push_back(f);
      }
      const VertexState& sa = w.vs[a];
      const VertexState& sb = w.vs[b];
      // A vertex outside the ball only refines its neighbours just outside (the ring); farther
      // vertices would never be used.
      if (!inner && !sa.near && !sb.near) continue;
      double ta = dv + H.elen[c];   // edge (c, c+1) = v-a
      double tb = dv + H.elen[cb];  // edge (c+2, c) = b-v
      VirtualSource va, vb;
      bool tri_a = false, tri_b = false;
      if (!H.degenerate) {
        // Corner ca's opposite edge is (cb, c); corner cb's is (c, ca).
        if (sb.state == 2) {
          const double t = triangle_update(H, ca, sb.dist, dv, kChart ? &va : nullptr);
          if (t < ta) {
            ta = t;
            tri_a = true;
          }
        }
        if (sa.state == 2) {
          const double t = triangle_update(H, cb, dv, sa.dist, kChart ? &vb : nullptr);
          if (t < tb) {
            tb = t;
            tri_b = true;
          }
        }
      }
      // The chart position only for a candidate that improves its vertex (both computed before
      // either vertex changes).
      const bool improve_a = (inner || sa.near) && ta < sa.dist;
      const bool improve_b = (inner || sb.near) && tb < sb.dist;
      if (kChart) {
        if (improve_a) {
          if (tri_a)
            chart_update(H, ca, va, sb.dist, dv, &w.chart[2 * b], uv, ua);
          else
            radial_extension(uv, dv, H.elen[c], ua);
        }
        if (improve_b) {
          if (tri_b)
            chart_update(H, cb, vb, dv, sa.dist, uv, &w.chart[2 * a], ub);
          else
            radial_extension(uv, dv, H.elen[cb], ub);
        }
      }
      if (improve_a)
        relax(a, ta, inner, ua);
      else if (inner)
        w.vs[a].near = 1;
      if (improve_b)
        relax(b, tb, inner, ub);
      else if (inner)
        w.vs[b].near = 1;
    }
  }
  if (reopened) {  // a reopened vertex entered `accepted` twice: keep its first occurrence
    std::vector<int>& acc = w.accepted;
    size_t n = 0;
    for (size_t i = 0; i < acc.size(); ++i) {
      if (w.vs[acc[i]].state == 3) continue;
      w.vs[acc[i]].state = 3;
      acc[n++] = acc[i];
    }
    acc.resize(n);
    for (int v : acc) w.vs[v].state = 2;
  }

  // Faces: the source, those incident to accepted vertices, plus rim faces cut by the circle
  // through an edge whose endpoints are both outside (two reached corners).
  w.faces.push_back(source);
  w.face_stamp[source] = stamp;
  for (int f : w.inner) {
    if (f != source) w.faces.push_back(f);
    const FaceHot& H = d.hot[f];
    if (w.vs[H.v[0]].dist <= r && w.vs[H.v[1]].dist <= r && w.vs[H.v[2]].dist <= r) continue;
    for (int k = 0; k < 3; ++k) {
      const int g = d.cold[f].nb[k];
      if (g < 0 || w.face_stamp[g] == stamp) continue;
      const FaceHot& G = d.hot[g];
      const int known = (w.vs[G.v[0]].dist < kInf) + (w.vs[G.v[1]].dist < kInf) +
                        (w.vs[G.v[2]].dist < kInf);
      if (known < 2) continue;
      w.face_stamp[g] = stamp;
      w.faces.push_back(g);
    }
  }
}

}  // namespace front
}  // namespace lq
