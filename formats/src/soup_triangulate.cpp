// The kept faces of a soup as triangles: polygons are ear-clipped in the plane of their Newell
// normal, and fanned where no ear is found.
#include <Eigen/Geometry>
#include <numeric>

#include "lq/util/errors.h"
#include "soup_steps.h"

namespace lq::formats::soup {

namespace {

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

}  // namespace

Triangles triangulate(SoupContext& cx, const std::vector<char>& keep) {
  const PolygonSoup& soup = cx.soup;
  ReadReport& rep = cx.report;
  Triangles out;
  std::vector<Tri>& T = out.corners;
  T.reserve(soup.n_faces());
  out.face_source.reserve(soup.n_faces());
  for (std::size_t f = 0; f < soup.n_faces(); ++f) {
    if (!keep[f]) continue;
    const std::int64_t* idx = soup.face_indices.data() + soup.face_offsets[f];
    const std::size_t n = soup.face_offsets[f + 1] - soup.face_offsets[f];
    const std::size_t before = T.size();
    if (n == 3) {
      T.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[1]), static_cast<int>(idx[2])});
    } else {
      ++rep.polygons_triangulated;
      if (!ear_clip(soup.points, idx, n, T)) {
        ++rep.fan_triangulated;
        for (std::size_t k = 1; k + 1 < n; ++k)
          T.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[k]), static_cast<int>(idx[k + 1])});
      }
      rep.triangles_from_polygons += T.size() - before;
    }
    out.face_source.resize(T.size(), static_cast<int>(f));
  }
  if (rep.polygons_triangulated)
    cx.warn(plural(rep.polygons_triangulated, "polygon", "polygons") + " with more than 3 vertices triangulated into " +
            plural(rep.triangles_from_polygons, "triangle", "triangles") +
            (rep.fan_triangulated ? " (" + std::to_string(rep.fan_triangulated) + " by a fan: no ear found)" : ""));
  if (T.empty())
    throw InputError("no faces left after removing " +
                     plural(rep.faces_removed_degenerate, "degenerate face", "degenerate faces"));
  return out;
}

}  // namespace lq::formats::soup
