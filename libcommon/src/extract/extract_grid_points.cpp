// Step 2 of extract_quads.h: integer grid points on vertices, inside edges and inside faces, with their outgoing directions.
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

bool Extractor::in_sector(P2 A, P2 B, int s, int d, bool half_plane, bool close_a, bool close_b) {
  if (s == 0) return false;
  const P2 a = rot(A, -d), b = rot(B, -d);  // test against +x
  const bool along_a = a.y == 0 && a.x > 0;
  const bool along_b = half_plane ? (a.y == 0 && a.x < 0) : (b.y == 0 && b.x > 0);
  if (along_a) return s > 0 || close_a;
  if (along_b) return s < 0 || close_b;
  const int ca = sgn64(-a.y);  // sign of A x (+x)
  if (half_plane) return s * ca > 0;
  const int cb = sgn64(b.y);  // sign of (+x) x B
  return s * ca > 0 && s * cb > 0;
}

void Extractor::add_sector_slots(int gp, int f, P2 start, int entry, P2 A, P2 B, bool half_plane, int hr,
                      bool close_a, bool close_b) {
  const int s = faces_[f].sgn;
  int dirs[4], n = 0;
  for (int d = 0; d < 4; ++d)
    if (in_sector(A, B, s, d, half_plane, close_a, close_b)) dirs[n++] = d;
  // Sweep order: angle from A in sense s.
  auto angle = [&](int d) {
    const P2 e = axis(d);
    const double c = double(A.x) * double(e.y) - double(A.y) * double(e.x);
    const double dt = double(A.x) * double(e.x) + double(A.y) * double(e.y);
    double a = std::atan2(s * c, dt);
    if (a < 0) a += 2 * M_PI;
    return a;
  };
  for (int i = 1; i < n; ++i)  // insertion sort of at most 3 directions
    for (int j = i; j > 0 && angle(dirs[j]) < angle(dirs[j - 1]); --j) std::swap(dirs[j], dirs[j - 1]);
  for (int i = 0; i < n; ++i) {
    Slot sl;
    sl.gp = gp, sl.face = f, sl.dir = dirs[i], sl.hr = hr, sl.entry = entry, sl.start = start;
    slots_.push_back(sl);
  }
}

int Extractor::new_point(GpType type, int elem, int host, P2 uv) {
  GridPoint g;
  g.type = type, g.elem = elem, g.host = host, g.uv = uv;
  gps_.push_back(g);
  return int(gps_.size()) - 1;
}

void Extractor::find_grid_points() {
  const int nv = int(mesh_.n_vertices());
  vertex_gp_.assign(nv, -1);
  // Vertices.
  for (int v = 0; v < nv; ++v) {
    const int f0 = vertex_corner_face_[v];
    if (f0 < 0) continue;
    if (!is_integer(faces_[f0].uv[vertex_corner_k_[v]])) continue;
    int host = -1, sum = 0;
    const int id = int(gps_.size());
    GridPoint g;
    g.type = GpType::Vertex, g.elem = v;
    g.slot_begin = int(slots_.size());
    g.pos = point3(v);
    bool boundary = false;
    walk_fan(f0, vertex_corner_k_[v], [&](int f, int k, const Tr& acc) {
      if (host < 0) host = f, g.uv = faces_[f].uv[k];
      const FaceRec& fr = faces_[f];
      add_sector_slots(id, f, fr.uv[k], vertex_code(k), fr.uv[(k + 1) % 3] - fr.uv[k],
                       fr.uv[(k + 2) % 3] - fr.uv[k], false, mod4(-acc.r), !ray_taken_before(f, k),
                       !ray_taken_after(f, k));
      sum += fr.sgn;
      if (fr.opp[(k + 2) % 3] < 0) boundary = true;
    });
    g.host = host;
    g.sign = sgn64(sum);
    g.slot_end = int(slots_.size());
    if (boundary && g.slot_end > g.slot_begin) slots_[g.slot_end - 1].gap_after = true;
    gps_.push_back(g);
    vertex_gp_[v] = id;
    ++st_.grid_points_on_vertices;
  }
  // Edges: enumerated once in the chart of a canonical side.
  for (auto eh : mesh_.edges()) {
    auto h = mesh_.halfedge_handle(eh, 0);
    if (mesh_.is_boundary(h)) h = mesh_.halfedge_handle(eh, 1);
    const int f = mesh_.face_handle(h).idx();
    const int k = corner_of(f, mesh_.from_vertex_handle(h).idx());
    const P2 a = faces_[f].uv[k], b = faces_[f].uv[(k + 1) % 3];
    enumerate_segment(a, b, [&](P2 p) { add_edge_point(eh.idx(), f, k, p); });
  }
  // Faces: integer points strictly inside. First bound the work: a map spanning absurdly many
  // grid cells is a parameter error (edge length far too small), not something to loop over.
  double cells = 0;
  for (const FaceRec& fr : faces_) {
    const double w = to_d(std::max({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x}) - std::min({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x}));
    const double h = to_d(std::max({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y}) - std::min({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y}));
    cells += (w + 1) * (h + 1);
  }
  if (cells > kMaxCells)
    throw InputError("parametrization: the triangles span about " + std::to_string(cells) +
                     " grid cells (limit " + std::to_string(kMaxCells) + "); is the edge length far too small?");
  for (int f = 0; f < int(faces_.size()); ++f) {
    const FaceRec& fr = faces_[f];
    if (fr.sgn == 0) continue;
    I64 lo_x = std::min({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x}), hi_x = std::max({fr.uv[0].x, fr.uv[1].x, fr.uv[2].x});
    I64 lo_y = std::min({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y}), hi_y = std::max({fr.uv[0].y, fr.uv[1].y, fr.uv[2].y});
    const I64 i0 = ceil_div(lo_x), i1 = floor_div(hi_x), j0 = ceil_div(lo_y), j1 = floor_div(hi_y);
    for (I64 j = j0; j <= j1; ++j)
      for (I64 i = i0; i <= i1; ++i) {
        const P2 p{i * kOne, j * kOne};
        if (orient(fr.uv[0], fr.uv[1], p) * fr.sgn <= 0 || orient(fr.uv[1], fr.uv[2], p) * fr.sgn <= 0 ||
            orient(fr.uv[2], fr.uv[0], p) * fr.sgn <= 0)
          continue;
        const int id = new_point(GpType::Face, f, f, p);
        GridPoint& g = gps_[id];
        g.sign = fr.sgn;
        g.pos = barycentric(f, p);
        g.slot_begin = int(slots_.size());
        for (int n = 0; n < 4; ++n) {
          Slot sl;
          sl.gp = id, sl.face = f, sl.dir = fr.sgn > 0 ? n : mod4(-n), sl.entry = kNone, sl.start = p;
          slots_.push_back(sl);
        }
        gps_[id].slot_end = int(slots_.size());
        point_index_[Key{2, f, p.x, p.y}] = id;
        ++st_.grid_points_in_faces;
      }
  }
}

void Extractor::add_edge_point(int e, int f, int k, P2 p) {
  const int id = new_point(GpType::Edge, e, f, p);
  const FaceRec& fr = faces_[f];
  GridPoint& g0 = gps_[id];
  const P2 a = fr.uv[k], b = fr.uv[(k + 1) % 3];
  const double t = (to_d(p.x - a.x) * to_d(b.x - a.x) + to_d(p.y - a.y) * to_d(b.y - a.y)) /
                   (to_d(b.x - a.x) * to_d(b.x - a.x) + to_d(b.y - a.y) * to_d(b.y - a.y));
  g0.pos = (1 - t) * point3(fr.v[k]) + t * point3(fr.v[(k + 1) % 3]);
  g0.slot_begin = int(slots_.size());
  // Sector in f: from towards b to towards a; then in the opposite face from towards a to b.
  // A ray along the edge belongs to one side; where the other side is missing or flattened to a
  // segment (it owns no direction), this side keeps it.
  const int g = fr.opp[k];
  const bool alone = g < 0 || (options_.unite_across_flat_faces && faces_[g].sgn == 0);
  add_sector_slots(id, f, p, edge_code(k), b - p, a - p, true, 0, alone, alone);
  int sum = fr.sgn;
  if (g >= 0) {
    const int kg = fr.opp_k[k];
    const Tr t_fg = fr.tr[k];
    const P2 pg = t_fg(p);
    const FaceRec& gr = faces_[g];
    // In g the edge runs b -> a as local edge kg: corner kg is b, kg+1 is a.
    const bool g_alone = options_.unite_across_flat_faces && fr.sgn == 0;
    add_sector_slots(id, g, pg, edge_code(kg), gr.uv[(kg + 1) % 3] - pg, gr.uv[kg] - pg, true,
                     mod4(-fr.tr[k].r), g_alone, g_alone);
    sum += gr.sgn;
  }
  GridPoint& gpt = gps_[id];
  gpt.slot_end = int(slots_.size());
  gpt.sign = sgn64(sum);
  if (g < 0 && gpt.slot_end > gpt.slot_begin) slots_[gpt.slot_end - 1].gap_after = true;
  point_index_[Key{1, e, p.x, p.y}] = id;
  ++st_.grid_points_on_edges;
}

Eigen::Vector3d Extractor::barycentric(int f, P2 p) const {
  const FaceRec& fr = faces_[f];
  const double x0 = to_d(fr.uv[0].x), y0 = to_d(fr.uv[0].y);
  const double x1 = to_d(fr.uv[1].x) - x0, y1 = to_d(fr.uv[1].y) - y0;
  const double x2 = to_d(fr.uv[2].x) - x0, y2 = to_d(fr.uv[2].y) - y0;
  const double px = to_d(p.x) - x0, py = to_d(p.y) - y0;
  const double det = x1 * y2 - x2 * y1;
  double l1 = (px * y2 - x2 * py) / det, l2 = (x1 * py - px * y1) / det;
  if (!std::isfinite(l1) || !std::isfinite(l2)) l1 = l2 = 1.0 / 3.0;
  return (1 - l1 - l2) * point3(fr.v[0]) + l1 * point3(fr.v[1]) + l2 * point3(fr.v[2]);
}

}  // namespace lq::extract_detail
