// mesh_from_polygon_soup(): the input policy of read_mesh.h, step by step on the soup (no
// OpenMesh connectivity until everything is known to be an oriented 2-manifold, because
// OpenMesh's add_face refuses or drops faces that violate it).
#include <Eigen/Geometry>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>
#include <unordered_map>

#include "lq/formats/read_mesh.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/util/errors.h"
#include "lq/util/union_find.h"

namespace lq::formats {

namespace {

using Tri = std::array<int, 3>;

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

struct Context {
  const PolygonSoup& soup;
  ReadReport& rep;
  const WarningSink& sink;
  void warn(const std::string& s) {
    rep.warnings.push_back(s);
    if (sink) sink(s);
  }
  std::string vertex(std::size_t v) const {
    std::string s = "vertex " + std::to_string(v);
    if (soup.point_lines.size() == soup.points.size())
      s += " (line " + std::to_string(soup.point_lines[v]) + ")";
    return s;
  }
  std::string face(std::size_t f) const {
    std::string s = "face " + std::to_string(f);
    if (soup.face_lines.size() == soup.n_faces()) s += " (line " + std::to_string(soup.face_lines[f]) + ")";
    return s;
  }
};

// Ear clipping in the plane of the Newell normal; false if it found no ear (then the caller
// fans). Emits triangles with the polygon's winding.
bool ear_clip(const std::vector<Eigen::Vector3d>& P, const std::int64_t* idx, std::size_t n,
              std::vector<Tri>& out) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), N = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) c += P[idx[i]];
  c /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) N += (P[idx[i]] - c).cross(P[idx[(i + 1) % n]] - c);
  if (!(N.norm() > 0) || n > 1000) return false;
  N.normalize();
  const Eigen::Vector3d u = N.unitOrthogonal(), v = N.cross(u);
  std::vector<Eigen::Vector2d> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = {(P[idx[i]] - c).dot(u), (P[idx[i]] - c).dot(v)};
  auto orient = [&](std::size_t a, std::size_t b, std::size_t d) {
    const Eigen::Vector2d x = q[b] - q[a], y = q[d] - q[a];
    return x[0] * y[1] - x[1] * y[0];
  };
  std::vector<std::size_t> ring(n);
  std::iota(ring.begin(), ring.end(), 0);
  std::vector<Tri> tris;
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t r = 0; r < ring.size() && !clipped; ++r) {
      const std::size_t a = ring[(r + ring.size() - 1) % ring.size()], b = ring[r],
                        d = ring[(r + 1) % ring.size()];
      if (!(orient(a, b, d) > 0)) continue;  // reflex or flat corner: not an ear
      bool empty = true;
      for (std::size_t o : ring) {
        if (o == a || o == b || o == d) continue;
        if (orient(a, b, o) >= 0 && orient(b, d, o) >= 0 && orient(d, a, o) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      tris.push_back({static_cast<int>(idx[a]), static_cast<int>(idx[b]), static_cast<int>(idx[d])});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(r));
      clipped = true;
    }
    if (!clipped) return false;
  }
  tris.push_back(
      {static_cast<int>(idx[ring[0]]), static_cast<int>(idx[ring[1]]), static_cast<int>(idx[ring[2]])});
  out.insert(out.end(), tris.begin(), tris.end());
  return true;
}

// One record per face side; sorting by key groups the faces of each undirected edge.
struct Side {
  std::uint64_t key;
  int tri;
  int k;  // side k runs from corner k to corner k+1
  bool operator<(const Side& o) const {
    return key != o.key ? key < o.key : tri != o.tri ? tri < o.tri : k < o.k;
  }
};

// Counting sort by the smaller vertex, then a short insertion sort per bucket (a vertex has a
// handful of edges to larger vertices): linear time, where std::sort dominated the profile.
std::vector<Side> sorted_sides(const std::vector<Tri>& T, std::size_t n_vertices) {
  std::vector<std::size_t> start(n_vertices + 1, 0);
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  for (std::size_t v = 0; v < n_vertices; ++v) start[v + 1] += start[v];
  std::vector<Side> s(3 * T.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = static_cast<std::uint32_t>(T[t][k]),
                          b = static_cast<std::uint32_t>(T[t][(k + 1) % 3]);
      s[fill[std::min(a, b)]++] = {std::min(a, b) << 32 | std::max(a, b), static_cast<int>(t), k};
    }
  for (std::size_t v = 0; v < n_vertices; ++v)
    for (std::size_t i = start[v] + 1; i < start[v + 1]; ++i)
      for (std::size_t j = i; j > start[v] && s[j] < s[j - 1]; --j) std::swap(s[j], s[j - 1]);
  return s;
}

// Calls f(begin, end) for each group of sides sharing an edge.
template <class F>
void for_each_edge(const std::vector<Side>& s, F f) {
  for (std::size_t i = 0; i < s.size();) {
    std::size_t j = i + 1;
    while (j < s.size() && s[j].key == s[i].key) ++j;
    f(i, j);
    i = j;
  }
}

// Corner classes: corners 3t+k of the faces around a vertex, joined across edges with exactly
// two faces. More than one class at a vertex = more than one fan = a non-manifold vertex.
UnionFind corner_classes(const std::vector<Tri>& T, const std::vector<Side>& s) {
  UnionFind uf(3 * T.size());
  auto corner_at = [&](int t, int vertex) {
    for (int k = 0; k < 3; ++k)
      if (T[t][k] == vertex) return 3 * t + k;
    return -1;
  };
  for_each_edge(s, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    const int t0 = s[i].tri, t1 = s[i + 1].tri;
    for (int e = 0; e < 2; ++e) {
      const int vertex = T[t0][(s[i].k + e) % 3];
      uf.unite_keep_smallest(corner_at(t0, vertex), corner_at(t1, vertex));  // the smallest corner is the root
    }
  });
  return uf;
}

// Split every vertex into one copy per corner class; returns the number of copies added.
std::size_t split_vertices(std::vector<Tri>& T, std::vector<int>& vsrc, std::vector<Eigen::Vector3d>& V) {
  const auto s = sorted_sides(T, V.size());
  UnionFind uf = corner_classes(T, s);
  std::vector<int> owner(V.size(), -1);        // the class that keeps the original vertex
  std::unordered_map<int, int> copy_of_class;  // other classes -> new vertex
  std::size_t added = 0;
  for (std::size_t c = 0; c < 3 * T.size(); ++c) {
    int& v = T[c / 3][c % 3];
    const int root = uf.find(static_cast<int>(c));
    if (owner[v] < 0) owner[v] = root;
    if (owner[v] == root) continue;
    auto [it, fresh] = copy_of_class.try_emplace(root, static_cast<int>(V.size()));
    if (fresh) {
      V.push_back(V[v]);
      vsrc.push_back(vsrc[v]);
      owner.push_back(root);
      ++added;
    }
    v = it->second;
  }
  return added;
}

}  // namespace

InputMesh mesh_from_polygon_soup(const PolygonSoup& soup, const ReadOptions& options,
                                 const WarningSink& sink) {
  ReadReport rep;
  Context cx{soup, rep, sink};
  const auto& P = soup.points;
  const std::size_t nfile_v = P.size(), nfile_f = soup.n_faces();
  rep.format = soup.format;
  rep.single_precision = soup.single_precision;
  rep.file_vertices = nfile_v;
  rep.file_faces = nfile_f;
  for (const auto& n : soup.notes) cx.warn(n);

  // ---- empty
  if (nfile_f == 0)
    throw InputError(nfile_v == 0 ? "empty mesh: no vertices and no faces"
                                  : "no faces: " + plural(nfile_v, "vertex", "vertices") +
                                        " only (a point cloud, not a surface mesh)");

  // ---- index range
  {
    std::size_t bad = 0, first_f = 0;
    std::int64_t first_i = 0;
    for (std::size_t f = 0; f < nfile_f; ++f)
      for (std::size_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) {
        const auto i = soup.face_indices[k];
        if (i >= 0 && i < static_cast<std::int64_t>(nfile_v)) continue;
        if (bad++ == 0) first_f = f, first_i = i;
        break;
      }
    if (bad)
      throw InputError(cx.face(first_f) + " refers to vertex " + std::to_string(first_i + soup.index_base) +
                       ", but the file has " + plural(nfile_v, "vertex", "vertices") +
                       (soup.index_base ? " (numbered from 1)" : " (numbered from 0)") + "; " +
                       plural(bad, "face refers", "faces refer") + " to missing vertices");
  }

  // ---- faces with < 3 or repeated indices
  std::vector<char> keep(nfile_f, 1);
  {
    std::size_t removed = 0, first = 0;
    std::vector<std::int64_t> tmp;
    for (std::size_t f = 0; f < nfile_f; ++f) {
      tmp.assign(soup.face_indices.begin() + soup.face_offsets[f],
                 soup.face_indices.begin() + soup.face_offsets[f + 1]);
      std::sort(tmp.begin(), tmp.end());
      if (tmp.size() >= 3 && std::adjacent_find(tmp.begin(), tmp.end()) == tmp.end()) continue;
      keep[f] = 0;
      if (removed++ == 0) first = f;
    }
    rep.faces_removed_degenerate = removed;
    if (removed) {
      std::string ids;
      for (std::size_t k = soup.face_offsets[first]; k < soup.face_offsets[first + 1]; ++k)
        ids += " " + std::to_string(soup.face_indices[k] + soup.index_base);
      cx.warn(plural(removed, "face", "faces") +
              " with fewer than 3 vertices or a repeated vertex removed (first: " + cx.face(first) + ":" +
              ids + ")");
    }
  }

  // ---- non-finite coordinates of used vertices; unused ones are dropped below
  std::vector<char> used(nfile_v, 0);
  for (std::size_t f = 0; f < nfile_f; ++f)
    if (keep[f])
      for (std::size_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k)
        used[soup.face_indices[k]] = 1;
  {
    std::size_t bad = 0, first = 0;
    for (std::size_t v = 0; v < nfile_v; ++v)
      if (used[v] && !P[v].allFinite() && bad++ == 0) first = v;
    if (bad)
      throw InputError(cx.vertex(first) + " has a non-finite coordinate (" + fmt(P[first][0]) + ", " +
                       fmt(P[first][1]) + ", " + fmt(P[first][2]) + "); " +
                       plural(bad, "used vertex is", "used vertices are") + " not finite");
  }

  // ---- triangles (polygons ear-clipped)
  std::vector<Tri> T;
  std::vector<int> fsrc;
  T.reserve(nfile_f);
  fsrc.reserve(nfile_f);
  for (std::size_t f = 0; f < nfile_f; ++f) {
    if (!keep[f]) continue;
    const std::int64_t* idx = soup.face_indices.data() + soup.face_offsets[f];
    const std::size_t n = soup.face_offsets[f + 1] - soup.face_offsets[f];
    const std::size_t before = T.size();
    if (n == 3) {
      T.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[1]), static_cast<int>(idx[2])});
    } else {
      ++rep.polygons_triangulated;
      if (!ear_clip(P, idx, n, T)) {
        ++rep.fan_triangulated;
        for (std::size_t k = 1; k + 1 < n; ++k)
          T.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[k]), static_cast<int>(idx[k + 1])});
      }
      rep.triangles_from_polygons += T.size() - before;
    }
    fsrc.resize(T.size(), static_cast<int>(f));
  }
  if (rep.polygons_triangulated)
    cx.warn(plural(rep.polygons_triangulated, "polygon", "polygons") +
            " with more than 3 vertices triangulated into " +
            plural(rep.triangles_from_polygons, "triangle", "triangles") +
            (rep.fan_triangulated ? " (" + std::to_string(rep.fan_triangulated) + " by a fan: no ear found)"
                                  : ""));
  if (T.empty())
    throw InputError("no faces left after removing " +
                     plural(rep.faces_removed_degenerate, "degenerate face", "degenerate faces"));

  // ---- duplicate positions: merge (optional) or count
  std::vector<int> canon(nfile_v);
  std::iota(canon.begin(), canon.end(), 0);
  {
    struct H {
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
    std::unordered_map<Eigen::Vector3d, int, H> first, first_on_face;
    first.reserve(nfile_v);
    std::vector<char> in_tri(nfile_v, 0);
    for (const auto& t : T)
      for (int v : t) in_tri[v] = 1;
    // Corners of a triangle that another of its corners coincides with: the triangle has zero
    // area, and its two coincident corners are one point that the file numbered twice.
    std::vector<char> coincident_on_face(nfile_v, 0);
    if (options.merge_coincident_on_zero_area_faces)
      for (const auto& t : T)
        for (int k = 0; k < 3; ++k)
          if (P[t[k]] == P[t[(k + 1) % 3]]) coincident_on_face[t[k]] = coincident_on_face[t[(k + 1) % 3]] = 1;
    for (std::size_t v = 0; v < nfile_v; ++v) {
      if (!in_tri[v]) continue;
      auto [it, fresh] = first.try_emplace(P[v], static_cast<int>(v));
      if (!fresh) ++rep.duplicate_vertices;
      if (options.merge_duplicate_vertices) {
        if (!fresh) canon[v] = it->second;
      } else if (coincident_on_face[v]) {
        auto [jt, fresh_on_face] = first_on_face.try_emplace(P[v], static_cast<int>(v));
        if (!fresh_on_face) {
          canon[v] = jt->second;
          ++rep.coincident_vertices_merged;
        }
      }
    }
  }
  if (options.merge_duplicate_vertices) rep.duplicate_vertices_merged = rep.duplicate_vertices;
  if (rep.duplicate_vertices_merged || rep.coincident_vertices_merged) {
    std::size_t removed = 0, first = 0;
    std::vector<Tri> T2;
    std::vector<int> f2;
    for (std::size_t t = 0; t < T.size(); ++t) {
      Tri m{canon[T[t][0]], canon[T[t][1]], canon[T[t][2]]};
      if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) {
        if (removed++ == 0) first = static_cast<std::size_t>(fsrc[t]);
        continue;
      }
      T2.push_back(m);
      f2.push_back(fsrc[t]);
    }
    T.swap(T2);
    fsrc.swap(f2);
    cx.warn((rep.duplicate_vertices_merged
                 ? plural(rep.duplicate_vertices, "vertex", "vertices") +
                       " with the position of an earlier vertex merged into it"
                 : plural(rep.coincident_vertices_merged, "vertex", "vertices") +
                       " coinciding with another corner of a zero-area face merged into it") +
            (removed ? "; " + plural(removed, "triangle", "triangles") +
                           " that became degenerate removed (first from " + cx.face(first) + ")"
                     : std::string()));
    rep.faces_removed_degenerate += removed;
    if (T.empty()) throw InputError("no faces left after merging duplicate vertices");
  }
  if (rep.duplicate_vertices > rep.duplicate_vertices_merged + rep.coincident_vertices_merged) {
    const std::size_t kept = rep.duplicate_vertices - rep.duplicate_vertices_merged - rep.coincident_vertices_merged;
    cx.warn(plural(kept, "vertex shares its", "vertices share their") +
            " position with another vertex; kept unconnected (merging is an option)");
  }

  // ---- compact: drop unused vertices, keep file order
  std::vector<int> newid(nfile_v, -1);
  std::vector<Eigen::Vector3d> V;
  std::vector<int> vsrc;
  {
    std::vector<char> in_tri(nfile_v, 0);
    for (const auto& t : T)
      for (int v : t) in_tri[v] = 1;
    std::size_t dropped_nonfinite = 0;
    for (std::size_t v = 0; v < nfile_v; ++v) {
      if (in_tri[v]) {
        newid[v] = static_cast<int>(V.size());
        V.push_back(P[v]);
        vsrc.push_back(static_cast<int>(v));
      } else if (canon[v] == static_cast<int>(v)) {
        ++rep.unreferenced_vertices_dropped;
        if (!P[v].allFinite()) ++dropped_nonfinite;
      }
    }
    for (auto& t : T)
      for (int& v : t) v = newid[v];
    if (rep.unreferenced_vertices_dropped)
      cx.warn(plural(rep.unreferenced_vertices_dropped, "vertex", "vertices") + " used by no face dropped" +
              (dropped_nonfinite ? " (" + std::to_string(dropped_nonfinite) + " of them not finite)"
                                 : std::string()) +
              "; the others keep their file order");
  }

  // ---- magnitude and resolution
  {
    Eigen::Vector3d lo = V[0], hi = V[0];
    for (const auto& p : V) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double mag = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
    const double diag = (hi - lo).norm();
    if (mag > 1e150)
      throw InputError("coordinates of magnitude " + fmt(mag) +
                       " exceed 1e150: squared lengths would overflow");
    // The relative resolution of the mesh: the coordinate spacing at the largest magnitude over
    // the extent of the mesh.
    const double res = diag > 0 ? DBL_EPSILON * mag / diag : 1.0;
    if (res > 1e-6)
      throw InputError(
          "the mesh extent (bounding-box diagonal " + fmt(diag) +
          ") is too small for its distance from the origin (" + fmt(mag) +
          "): fewer than 6 significant digits resolve it; translate the mesh towards the origin");
    if (res > 1e-9)
      cx.warn("coordinates are far from the origin (" + fmt(mag) + ") relative to the mesh extent (" +
              fmt(diag) + "): only about " + std::to_string(static_cast<int>(-std::log10(res))) +
              " significant digits resolve the mesh (read exactly as written)");
  }

  // ---- zero-area triangles (three distinct vertices): kept
  {
    std::size_t first = 0;
    for (std::size_t t = 0; t < T.size(); ++t) {
      const Eigen::Vector3d a = V[T[t][0]], b = V[T[t][1]], c = V[T[t][2]];
      const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if ((b - a).cross(c - a).norm() <= 4 * DBL_EPSILON * l2 && rep.zero_area_faces++ == 0) first = fsrc[t];
    }
    if (rep.zero_area_faces)
      cx.warn(plural(rep.zero_area_faces, "zero-area face", "zero-area faces") +
              " kept (first: " + cx.face(first) + ")");
  }

  // ---- manifoldness
  // An edge by its file vertex numbers, in the direction side s runs it (sorted if undirected).
  auto edge_name = [&](const Side& s, bool sorted) {
    const Tri& t = T[s.tri];
    int a = vsrc[t[s.k]], b = vsrc[t[(s.k + 1) % 3]];
    if (sorted && a > b) std::swap(a, b);
    return "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
  };
  std::vector<Side> s;  // the sides of T, grouped by edge
  auto check_manifold = [&](bool refuse, std::size_t& n_edges, std::size_t& n_vertices) {
    s = sorted_sides(T, V.size());
    n_edges = 0;
    std::size_t first = 0, first_n = 0;
    std::vector<char> on_bad_edge(V.size(), 0);
    for_each_edge(s, [&](std::size_t i, std::size_t j) {
      if (j - i <= 2) return;
      if (n_edges++ == 0) first = i, first_n = j - i;
      on_bad_edge[T[s[i].tri][s[i].k]] = on_bad_edge[T[s[i].tri][(s[i].k + 1) % 3]] = 1;
    });
    UnionFind uf = corner_classes(T, s);
    std::vector<int> root(V.size(), -1);
    std::vector<char> bad(V.size(), 0);
    n_vertices = 0;
    int first_v = -1, fan_a = -1, fan_b = -1;
    for (std::size_t c = 0; c < 3 * T.size(); ++c) {
      const int v = T[c / 3][c % 3], r = uf.find(static_cast<int>(c));
      if (root[v] < 0) root[v] = r;
      if (root[v] == r || bad[v] || on_bad_edge[v]) continue;
      bad[v] = 1;
      if (n_vertices++ == 0) first_v = v, fan_a = fsrc[root[v] / 3], fan_b = fsrc[c / 3];
    }
    if (!refuse || (n_edges == 0 && n_vertices == 0)) return;
    if (n_edges) {
      std::string faces;
      for (std::size_t k = first; k < first + first_n; ++k)
        faces += (k == first ? "" : ", ") + std::to_string(fsrc[s[k].tri]);
      throw InputError(
          "non-manifold edge " + edge_name(s[first], true) + " is shared by " + std::to_string(first_n) +
          " faces (" + faces + "); " + plural(n_edges, "edge has", "edges have") + " more than 2 faces" +
          (n_vertices
               ? ", and " + plural(n_vertices, "other vertex is", "other vertices are") + " non-manifold"
               : std::string()) +
          " (repair_non_manifold cuts them open)");
    }
    throw InputError(
        "non-manifold " + cx.vertex(vsrc[first_v]) + ": its faces form more than one fan (e.g. faces " +
        std::to_string(fan_a) + " and " + std::to_string(fan_b) + " touch only at the vertex); " +
        plural(n_vertices, "vertex is", "vertices are") + " non-manifold (repair_non_manifold splits them)");
  };
  {
    std::size_t ne = 0, nv = 0;
    check_manifold(!options.repair_non_manifold, ne, nv);
    if (ne || nv) {
      rep.non_manifold_edges = ne;
      rep.non_manifold_vertices = nv;
      std::size_t added = split_vertices(T, vsrc, V);
      // Edges whose faces are still joined at both ends: detach the faces after the first two.
      s = sorted_sides(T, V.size());
      std::vector<char> detach(T.size(), 0);
      for_each_edge(s, [&](std::size_t i, std::size_t j) {
        for (std::size_t k = i + 2; k < j; ++k) detach[s[k].tri] = 1;
      });
      for (std::size_t t = 0; t < T.size(); ++t)
        if (detach[t])
          for (int& v : T[t]) {
            V.push_back(V[v]);
            vsrc.push_back(vsrc[v]);
            v = static_cast<int>(V.size()) - 1;
            ++added;
          }
      added += split_vertices(T, vsrc, V);  // detaching may have broken fans apart
      rep.vertices_added_by_repair = added;
      check_manifold(true, ne, nv);  // must hold now; throws (naming the element) if not
      cx.warn("non-manifold input cut open: " + plural(rep.non_manifold_edges, "edge", "edges") +
              " with more than 2 faces, " + plural(rep.non_manifold_vertices, "vertex", "vertices") +
              " with several fans; " + plural(added, "vertex copy", "vertex copies") +
              " added, no face removed");
    }
  }

  // ---- orientation: breadth-first over faces, flipping to agree with the first face reached
  {                                           // s is still the sides of T (repair ends with check_manifold)
    std::vector<int> nb(3 * T.size(), -1);    // neighbour face across side 3t+k
    std::vector<char> same(3 * T.size(), 0);  // neighbour runs the edge in the same direction
    std::size_t first = 0;
    for_each_edge(s, [&](std::size_t i, std::size_t j) {
      if (j - i != 2) return;
      const Side a = s[i], b = s[i + 1];
      const bool inconsistent = T[a.tri][a.k] == T[b.tri][b.k];
      nb[3 * a.tri + a.k] = b.tri;
      nb[3 * b.tri + b.k] = a.tri;
      same[3 * a.tri + a.k] = same[3 * b.tri + b.k] = inconsistent;
      if (inconsistent && rep.inconsistent_edges++ == 0) first = i;
    });
    std::string first_desc;
    if (rep.inconsistent_edges)
      first_desc = "edge " + edge_name(s[first], false) + " is run in the same direction by faces " +
                   std::to_string(fsrc[s[first].tri]) + " and " + std::to_string(fsrc[s[first + 1].tri]);
    if (rep.inconsistent_edges && !options.reorient)
      throw InputError("inconsistent orientation: " + first_desc + "; " +
                       plural(rep.inconsistent_edges, "edge is", "edges are") +
                       " inconsistent (reorient fixes this)");
    std::vector<int> flip(T.size(), -1), queue;
    std::size_t components_flipped = 0;
    for (std::size_t seed = 0; seed < T.size(); ++seed) {
      if (flip[seed] >= 0) continue;
      ++rep.components;
      queue.assign(1, static_cast<int>(seed));
      flip[seed] = 0;
      std::size_t n_flipped = 0;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int t = queue[q];
        n_flipped += flip[t];
        for (int k = 0; k < 3; ++k) {
          const int u = nb[3 * t + k];
          if (u < 0) continue;
          const int want = flip[t] ^ same[3 * t + k];
          if (flip[u] < 0) {
            flip[u] = want;
            queue.push_back(u);
          } else if (flip[u] != want) {
            throw InputError("the component of face " + std::to_string(fsrc[seed]) +
                             " is not orientable (like a Moebius strip): faces " + std::to_string(fsrc[t]) +
                             " and " + std::to_string(fsrc[u]) + " cannot agree on an orientation");
          }
        }
      }
      // Keep the orientation most faces of the component already have.
      if (2 * n_flipped > queue.size()) {
        for (int t : queue) flip[t] ^= 1;
        n_flipped = queue.size() - n_flipped;
      }
      if (n_flipped) ++components_flipped;
      rep.faces_reoriented += n_flipped;
    }
    for (std::size_t t = 0; t < T.size(); ++t)
      if (flip[t] == 1) std::swap(T[t][1], T[t][2]);
    if (rep.faces_reoriented)
      cx.warn(plural(rep.faces_reoriented, "face", "faces") +
              " re-oriented to agree with the majority of their component" +
              (components_flipped > 1 ? "s (" + std::to_string(components_flipped) + ")" : std::string()) +
              " (" + plural(rep.inconsistent_edges, "edge was", "edges were") +
              " inconsistent; first: " + first_desc + ")");
  }

  // ---- build
  Eigen::MatrixX3d VV(V.size(), 3);
  for (std::size_t v = 0; v < V.size(); ++v) VV.row(v) = V[v].transpose();
  Eigen::MatrixX3i FF(T.size(), 3);
  for (std::size_t t = 0; t < T.size(); ++t) FF.row(t) << T[t][0], T[t][1], T[t][2];
  // OpenMesh prints to omerr when add_face fails; mesh_from_soup throws a message of its own then.
  struct Quiet {
    bool was = omerr().is_enabled();
    Quiet() { omerr().disable(); }
    ~Quiet() {
      if (was) omerr().enable();
    }
  } quiet;
  // Built in place: OpenMesh meshes have no move operations, so an assignment would copy.
  InputMesh out{mesh_from_soup(VV, FF), std::move(vsrc), std::move(fsrc), std::move(rep)};

  // ---- topology figures
  const TriMesh& m = out.mesh;
  ReadReport& r = out.report;
  std::vector<char> seen(m.n_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    ++r.boundary_loops;
    for (auto g = h; !seen[g.idx()]; g = m.next_halfedge_handle(g)) {
      seen[g.idx()] = 1;
      ++r.boundary_edges;
    }
  }
  r.euler_characteristic =
      static_cast<int>(m.n_vertices()) - static_cast<int>(m.n_edges()) + static_cast<int>(m.n_faces());
  return out;
}

}  // namespace lq::formats
