// The checks of mesh_from_polygon_soup() that need no connectivity: face count, index range,
// degenerate index lists, finite coordinates, coordinate resolution, zero-area triangles.
#include <Eigen/Geometry>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "lq/util/errors.h"
#include "soup_steps.h"

namespace lq::formats::soup {

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

void check_has_faces(const PolygonSoup& soup) {
  if (soup.n_faces() > 0) return;
  throw InputError(soup.points.empty() ? "empty mesh: no vertices and no faces"
                                       : "no faces: " + plural(soup.points.size(), "vertex", "vertices") +
                                             " only (a point cloud, not a surface mesh)");
}

void check_index_range(const SoupContext& cx) {
  const PolygonSoup& soup = cx.soup;
  const std::size_t nv = soup.points.size();
  std::size_t bad = 0, first_f = 0;
  std::int64_t first_i = 0;
  for (std::size_t f = 0; f < soup.n_faces(); ++f)
    for (std::size_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) {
      const auto i = soup.face_indices[k];
      if (i >= 0 && i < static_cast<std::int64_t>(nv)) continue;
      if (bad++ == 0) first_f = f, first_i = i;
      break;
    }
  if (bad)
    throw InputError(cx.face(first_f) + " refers to vertex " + std::to_string(first_i + soup.index_base) +
                     ", but the file has " + plural(nv, "vertex", "vertices") +
                     (soup.index_base ? " (numbered from 1)" : " (numbered from 0)") + "; " +
                     plural(bad, "face refers", "faces refer") + " to missing vertices");
}

std::vector<char> faces_with_distinct_corners(SoupContext& cx) {
  const PolygonSoup& soup = cx.soup;
  std::vector<char> keep(soup.n_faces(), 1);
  std::size_t removed = 0, first = 0;
  std::vector<std::int64_t> tmp;
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    tmp.assign(soup.face_indices.begin() + soup.face_offsets[f],
               soup.face_indices.begin() + soup.face_offsets[f + 1]);
    std::sort(tmp.begin(), tmp.end());
    if (tmp.size() >= 3 && std::adjacent_find(tmp.begin(), tmp.end()) == tmp.end()) continue;
    keep[f] = 0;
    if (removed++ == 0) first = f;
  }
  cx.report.faces_removed_degenerate = removed;
  if (removed) {
    std::string ids;
    for (std::size_t k = soup.face_offsets[first]; k < soup.face_offsets[first + 1]; ++k)
      ids += " " + std::to_string(soup.face_indices[k] + soup.index_base);
    cx.warn(plural(removed, "face", "faces") + " with fewer than 3 vertices or a repeated vertex removed (first: " +
            cx.face(first) + ":" + ids + ")");
  }
  return keep;
}

void check_used_points_finite(const SoupContext& cx, const std::vector<char>& keep) {
  const PolygonSoup& soup = cx.soup;
  const auto& P = soup.points;
  std::vector<char> used(P.size(), 0);
  for (std::size_t f = 0; f < soup.n_faces(); ++f)
    if (keep[f])
      for (std::size_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) used[soup.face_indices[k]] = 1;
  std::size_t bad = 0, first = 0;
  for (std::size_t v = 0; v < P.size(); ++v)
    if (used[v] && !P[v].allFinite() && bad++ == 0) first = v;
  if (bad)
    throw InputError(cx.vertex(first) + " has a non-finite coordinate (" + fmt(P[first][0]) + ", " +
                     fmt(P[first][1]) + ", " + fmt(P[first][2]) + "); " +
                     plural(bad, "used vertex is", "used vertices are") + " not finite");
}

void check_coordinate_resolution(SoupContext& cx, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double mag = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  const double diag = (hi - lo).norm();
  if (mag > 1e150)
    throw InputError("coordinates of magnitude " + fmt(mag) + " exceed 1e150: squared lengths would overflow");
  // The relative resolution of the mesh: the coordinate spacing at the largest magnitude over
  // the extent of the mesh.
  const double res = diag > 0 ? DBL_EPSILON * mag / diag : 1.0;
  if (res > 1e-6)
    throw InputError("the mesh extent (bounding-box diagonal " + fmt(diag) +
                     ") is too small for its distance from the origin (" + fmt(mag) +
                     "): fewer than 6 significant digits resolve it; translate the mesh towards the origin");
  if (res > 1e-9)
    cx.warn("coordinates are far from the origin (" + fmt(mag) + ") relative to the mesh extent (" + fmt(diag) +
            "): only about " + std::to_string(static_cast<int>(-std::log10(res))) +
            " significant digits resolve the mesh (read exactly as written)");
}

void count_zero_area_faces(SoupContext& cx, const SoupMesh& mesh) {
  const auto& T = mesh.triangles.corners;
  const auto& V = mesh.points;
  std::size_t& count = cx.report.zero_area_faces;
  std::size_t first = 0;
  for (std::size_t t = 0; t < T.size(); ++t) {
    const Eigen::Vector3d a = V[T[t][0]], b = V[T[t][1]], c = V[T[t][2]];
    const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if ((b - a).cross(c - a).norm() <= 4 * DBL_EPSILON * l2 && count++ == 0) first = mesh.triangles.face_source[t];
  }
  if (count) cx.warn(plural(count, "zero-area face", "zero-area faces") + " kept (first: " + cx.face(first) + ")");
}

}  // namespace lq::formats::soup
