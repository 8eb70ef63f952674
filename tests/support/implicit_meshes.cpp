#include "implicit_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace lq::test {
namespace {

//! Polynomial smooth minimum (blend width k): the union of two solids without a crease.
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k / 4;
}

double torus_distance(const Eigen::Vector3d& p, double R, double r) {
  return std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - r;
}

}  // namespace

TriangleSoup marching_tetrahedra(const std::function<double(const Eigen::Vector3d&)>& f, const Eigen::Vector3d& lo,
                                 const Eigen::Vector3d& hi, int n) {
  const int m = n + 1;
  auto id = [m](int i, int j, int k) { return (long(k) * m + j) * m + i; };
  auto point = [&](int i, int j, int k) {
    return Eigen::Vector3d(lo.x() + (hi.x() - lo.x()) * i / n, lo.y() + (hi.y() - lo.y()) * j / n,
                           lo.z() + (hi.z() - lo.z()) * k / n);
  };
  std::vector<double> value(size_t(m) * m * m);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const double v = f(point(i, j, k));
        value[size_t(id(i, j, k))] = std::abs(v) < 1e-9 ? 1e-9 : v;
      }
  TriangleSoup soup;
  std::map<std::pair<long, long>, int> on_edge;
  // The crossing on grid edge (a, b), a inside (f < 0) and b outside, shared by every tetrahedron.
  auto crossing = [&](long a, long b, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb) {
    const auto key = std::minmax(a, b);
    const auto it = on_edge.find(key);
    if (it != on_edge.end()) return it->second;
    const double fa = value[size_t(a)], fb = value[size_t(b)];
    soup.points.push_back(pa + (fa / (fa - fb)) * (pb - pa));
    return on_edge[key] = int(soup.points.size()) - 1;
  };
  auto emit = [&](int a, int b, int c, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d& p = soup.points[size_t(a)];
    const Eigen::Vector3d nrm = (soup.points[size_t(b)] - p).cross(soup.points[size_t(c)] - p);
    if (nrm.dot(outward) >= 0)
      soup.triangles.push_back({a, b, c});
    else
      soup.triangles.push_back({a, c, b});
  };
  // The six tetrahedra of a cube around its diagonal 0 -> 7 (corner bits: x = 1, y = 2, z = 4).
  const int axes[6][2] = {{1, 2}, {1, 4}, {2, 1}, {2, 4}, {4, 1}, {4, 2}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& ax : axes) {
          const int corner[4] = {0, ax[0], ax[0] | ax[1], 7};
          long g[4];
          Eigen::Vector3d p[4];
          std::vector<int> in, out;
          for (int c = 0; c < 4; ++c) {
            const int ci = i + (corner[c] & 1), cj = j + ((corner[c] >> 1) & 1), ck = k + ((corner[c] >> 2) & 1);
            g[c] = id(ci, cj, ck);
            p[c] = point(ci, cj, ck);
            (value[size_t(g[c])] < 0 ? in : out).push_back(c);
          }
          if (in.empty() || out.empty()) continue;
          Eigen::Vector3d cin = Eigen::Vector3d::Zero(), cout = Eigen::Vector3d::Zero();
          for (int c : in) cin += p[c] / double(in.size());
          for (int c : out) cout += p[c] / double(out.size());
          const Eigen::Vector3d outward = cout - cin;
          auto x = [&](int a, int b) { return crossing(g[a], g[b], p[a], p[b]); };
          if (in.size() == 1 || out.size() == 1) {
            const bool lone_in = in.size() == 1;
            const int lone = lone_in ? in[0] : out[0];
            const std::vector<int>& rest = lone_in ? out : in;
            int q[3];
            for (int r = 0; r < 3; ++r) q[r] = lone_in ? x(lone, rest[size_t(r)]) : x(rest[size_t(r)], lone);
            emit(q[0], q[1], q[2], outward);
          } else {
            // Two in, two out: the four crossings form a quad in the cyclic order below.
            const int a = x(in[0], out[0]), b = x(in[0], out[1]), c = x(in[1], out[1]), d = x(in[1], out[0]);
            emit(a, b, c, outward);
            emit(a, c, d, outward);
          }
        }
  return soup;
}

TriangleSoup sphere_with_handles(int handles, int n) {
  // Handle h: a torus of centre radius 0.5 centred on the sphere's surface, in a plane through the
  // sphere's centre, so that half of it stands out as a handle; the three are far apart.
  const Eigen::Vector3d centre[3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}};
  const int count = std::clamp(handles, 0, 3);
  auto f = [&](const Eigen::Vector3d& p) {
    double d = p.norm() - 1;
    for (int h = 0; h < count; ++h) {
      // Local frame: the torus's axis is perpendicular to both its centre direction and z.
      const Eigen::Vector3d c = centre[h], axis = c.cross(Eigen::Vector3d::UnitZ()).normalized();
      const Eigen::Vector3d q = p - c;
      const Eigen::Vector3d local(q.dot(c), q.dot(Eigen::Vector3d::UnitZ()), q.dot(axis));
      d = smooth_min(d, torus_distance(local, 0.5, 0.16), 0.1);
    }
    return d;
  };
  return marching_tetrahedra(f, Eigen::Vector3d::Constant(-1.7), Eigen::Vector3d::Constant(1.7), n);
}

TriangleSoup implicit_torus(double R, double r, int n) {
  const double e = R + r + 0.1 * r;
  return marching_tetrahedra([&](const Eigen::Vector3d& p) { return torus_distance(p, R, r); },
                             Eigen::Vector3d(-e, -e, -e), Eigen::Vector3d(e, e, e), n);
}

TriangleSoup thin_plate(double width, double thickness, int n) {
  const int nz = std::max(1, int(std::lround(thickness * n / width)));
  const int dims[3] = {n, n, nz};
  const double size[3] = {width, width, thickness};
  TriangleSoup soup;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](const std::array<int, 3>& l) {
    const auto it = index.find(l);
    if (it != index.end()) return it->second;
    soup.points.emplace_back(size[0] * l[0] / dims[0], size[1] * l[1] / dims[1], size[2] * l[2] / dims[2]);
    return index[l] = int(soup.points.size()) - 1;
  };
  // Each side: the axis it is normal to, at lattice 0 or dims[axis]; its two in-plane axes in the
  // order that makes (a × b) point outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high) {
      int a = (axis + 1) % 3, b = (axis + 2) % 3;
      if (!high) std::swap(a, b);
      for (int i = 0; i < dims[a]; ++i)
        for (int j = 0; j < dims[b]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> l{};
            l[axis] = high ? dims[axis] : 0;
            l[a] = i + di;
            l[b] = j + dj;
            return vertex(l);
          };
          const int v00 = at(0, 0), v10 = at(1, 0), v11 = at(1, 1), v01 = at(0, 1);
          soup.triangles.push_back({v00, v10, v11});
          soup.triangles.push_back({v00, v11, v01});
        }
    }
  return soup;
}

TriangleSoup mesh_soup(const TriMesh& mesh) {
  TriangleSoup soup;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(f)) t[size_t(k++)] = v.idx();
    soup.triangles.push_back(t);
  }
  return soup;
}

}  // namespace lq::test
