// The vertex steps of mesh_from_polygon_soup(): duplicate positions (merged or counted), then
// compaction to the used vertices in file order.
#include <cstring>
#include <numeric>
#include <unordered_map>

#include "lq/util/errors.h"
#include "soup_steps.h"

namespace lq::formats::soup {

namespace {

// Hash of a position by its bits, with -0 and +0 alike (they compare equal).
struct PositionHash {
  std::size_t operator()(const Eigen::Vector3d& p) const {
    std::size_t h = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = p[k] + 0.0;  // -0 == +0
      std::uint64_t b;
      std::memcpy(&b, &d, 8);
      h = (h ^ b) * 1099511628211ull + (h >> 31);
    }
    return h;
  }
};

std::vector<char> used_by(const Triangles& tris, std::size_t n_vertices) {
  std::vector<char> used(n_vertices, 0);
  for (const auto& t : tris.corners)
    for (int v : t) used[v] = 1;
  return used;
}

// Corners of a triangle that another of its corners coincides with: the triangle has zero
// area, and its two coincident corners are one point that the file numbered twice.
std::vector<char> coincident_on_a_face(const Triangles& tris, const std::vector<Eigen::Vector3d>& P) {
  std::vector<char> out(P.size(), 0);
  for (const auto& t : tris.corners)
    for (int k = 0; k < 3; ++k)
      if (P[t[k]] == P[t[(k + 1) % 3]]) out[t[k]] = out[t[(k + 1) % 3]] = 1;
  return out;
}

}  // namespace

std::vector<int> canonical_vertices(SoupContext& cx, const Triangles& tris, const ReadOptions& options) {
  const auto& P = cx.soup.points;
  ReadReport& rep = cx.report;
  std::vector<int> canon(P.size());
  std::iota(canon.begin(), canon.end(), 0);
  std::unordered_map<Eigen::Vector3d, int, PositionHash> first, first_on_face;
  first.reserve(P.size());
  const std::vector<char> in_tri = used_by(tris, P.size());
  const std::vector<char> coincident =
      options.merge_coincident_on_zero_area_faces ? coincident_on_a_face(tris, P) : std::vector<char>(P.size(), 0);
  for (std::size_t v = 0; v < P.size(); ++v) {
    if (!in_tri[v]) continue;
    auto [it, fresh] = first.try_emplace(P[v], static_cast<int>(v));
    if (!fresh) ++rep.duplicate_vertices;
    if (options.merge_duplicate_vertices) {
      if (!fresh) canon[v] = it->second;
    } else if (coincident[v]) {
      auto [jt, fresh_on_face] = first_on_face.try_emplace(P[v], static_cast<int>(v));
      if (!fresh_on_face) {
        canon[v] = jt->second;
        ++rep.coincident_vertices_merged;
      }
    }
  }
  if (options.merge_duplicate_vertices) rep.duplicate_vertices_merged = rep.duplicate_vertices;
  return canon;
}

void merge_vertices(SoupContext& cx, const std::vector<int>& canon, Triangles& tris) {
  ReadReport& rep = cx.report;
  if (rep.duplicate_vertices_merged || rep.coincident_vertices_merged) {
    std::size_t removed = 0, first = 0;
    Triangles merged;
    for (std::size_t t = 0; t < tris.corners.size(); ++t) {
      const Tri& c = tris.corners[t];
      const Tri m{canon[c[0]], canon[c[1]], canon[c[2]]};
      if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) {
        if (removed++ == 0) first = static_cast<std::size_t>(tris.face_source[t]);
        continue;
      }
      merged.corners.push_back(m);
      merged.face_source.push_back(tris.face_source[t]);
    }
    tris = std::move(merged);
    cx.warn((rep.duplicate_vertices_merged
                 ? plural(rep.duplicate_vertices, "vertex", "vertices") +
                       " with the position of an earlier vertex merged into it"
                 : plural(rep.coincident_vertices_merged, "vertex", "vertices") +
                       " coinciding with another corner of a zero-area face merged into it") +
            (removed ? "; " + plural(removed, "triangle", "triangles") +
                           " that became degenerate removed (first from " + cx.face(first) + ")"
                     : std::string()));
    rep.faces_removed_degenerate += removed;
    if (tris.empty()) throw InputError("no faces left after merging duplicate vertices");
  }
  if (rep.duplicate_vertices > rep.duplicate_vertices_merged + rep.coincident_vertices_merged) {
    const std::size_t kept = rep.duplicate_vertices - rep.duplicate_vertices_merged - rep.coincident_vertices_merged;
    cx.warn(plural(kept, "vertex shares its", "vertices share their") +
            " position with another vertex; kept unconnected (merging is an option)");
  }
}

SoupMesh compact_vertices(SoupContext& cx, const std::vector<int>& canon, Triangles tris) {
  const auto& P = cx.soup.points;
  ReadReport& rep = cx.report;
  SoupMesh out;
  std::vector<int> newid(P.size(), -1);
  const std::vector<char> in_tri = used_by(tris, P.size());
  std::size_t dropped_nonfinite = 0;
  for (std::size_t v = 0; v < P.size(); ++v) {
    if (in_tri[v]) {
      newid[v] = static_cast<int>(out.points.size());
      out.points.push_back(P[v]);
      out.vertex_source.push_back(static_cast<int>(v));
    } else if (canon[v] == static_cast<int>(v)) {
      ++rep.unreferenced_vertices_dropped;
      if (!P[v].allFinite()) ++dropped_nonfinite;
    }
  }
  for (auto& t : tris.corners)
    for (int& v : t) v = newid[v];
  out.triangles = std::move(tris);
  if (rep.unreferenced_vertices_dropped)
    cx.warn(plural(rep.unreferenced_vertices_dropped, "vertex", "vertices") + " used by no face dropped" +
            (dropped_nonfinite ? " (" + std::to_string(dropped_nonfinite) + " of them not finite)" : std::string()) +
            "; the others keep their file order");
  return out;
}

}  // namespace lq::formats::soup
