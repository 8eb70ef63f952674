#include "test_meshes.h"
#include "cube_sides.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include "lq/mesh/mesh_from_soup.h"

namespace lq::test {
namespace {
TriMesh from_lists(const std::vector<Eigen::Vector3d>& pts, const std::vector<std::array<int, 3>>& tris) {
  Eigen::MatrixX3d V(pts.size(), 3);
  Eigen::MatrixX3i F(tris.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) V.row(i) = pts[i].transpose();
  for (size_t i = 0; i < tris.size(); ++i) F.row(i) << tris[i][0], tris[i][1], tris[i][2];
  return mesh_from_soup(V, F);
}
}  // namespace

TriMesh make_grid(int nx, int ny, double width, double height) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) pts.emplace_back(width * i / nx, height * j / ny, 0.0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(pts, tris);
}

TriMesh make_icosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                      {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                      {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : pts) p.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      pts.push_back((pts[a] + pts[b]).normalized());
      return mid[key] = int(pts.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (auto& f : tris) {
      int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    tris.swap(next);
  }
  for (auto& p : pts) p *= radius;
  return from_lists(pts, tris);
}

TriMesh make_torus(double R, double r, int nu, int nv) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      pts.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                       r * std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(pts, tris);
}

TriangleSoup thin_plate_with_coincident_rim(double width, double thickness, int n, int n_wall) {
  TriangleSoup soup;
  auto& P = soup.points;
  auto& T = soup.triangles;
  // Sheets: (n+1)² grids at z = thickness (facing +z) and z = 0 (facing -z).
  auto sheet = [&](double z, bool up) {
    const int base = int(P.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) P.emplace_back(width * i / n, width * j / n, z);
    auto id = [&](int i, int j) { return base + j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::array<int, 3> a{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, b{id(i, j), id(i + 1, j + 1), id(i, j + 1)};
        if (!up) std::swap(a[1], a[2]), std::swap(b[1], b[2]);
        T.push_back(a);
        T.push_back(b);
      }
    // The boundary counter-clockwise seen from +z, from (0,0).
    std::vector<int> ring;
    for (int i = 0; i < n; ++i) ring.push_back(id(i, 0));
    for (int j = 0; j < n; ++j) ring.push_back(id(n, j));
    for (int i = n; i > 0; --i) ring.push_back(id(i, n));
    for (int j = n; j > 0; --j) ring.push_back(id(0, j));
    return ring;
  };
  const std::vector<int> top = sheet(thickness, true), bottom = sheet(0.0, false);
  auto copy_ring = [&](const std::vector<int>& ring, double z) {
    std::vector<int> c;
    for (int v : ring) {
      c.push_back(int(P.size()));
      P.emplace_back(P[v].x(), P[v].y(), z);
    }
    return c;
  };
  // Rings from the top sheet down to the bottom one; the first two and the last two are copies.
  std::vector<std::vector<int>> rings{top, copy_ring(top, thickness), copy_ring(top, thickness)};
  for (int k = 1; k < n_wall; ++k) rings.push_back(copy_ring(top, thickness * (n_wall - k) / n_wall));
  rings.push_back(copy_ring(top, 0.0));
  rings.push_back(copy_ring(top, 0.0));
  rings.push_back(bottom);
  const size_t m = top.size();
  for (size_t r = 0; r + 1 < rings.size(); ++r)
    for (size_t i = 0; i < m; ++i) {
      const int a0 = rings[r][i], a1 = rings[r][(i + 1) % m], b0 = rings[r + 1][i], b1 = rings[r + 1][(i + 1) % m];
      T.push_back({a0, b0, b1});
      T.push_back({a0, b1, a1});
    }
  return soup;
}

TriMesh soup_mesh(const TriangleSoup& soup) { return from_lists(soup.points, soup.triangles); }

void write_obj(const TriangleSoup& soup, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (const auto& p : soup.points) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : soup.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

const std::array<std::array<Eigen::Vector3d, 3>, 6>& cube_sides() {
  static const std::array<std::array<Eigen::Vector3d, 3>, 6> sides = {{
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)},  // z=0, -z
      {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)},  // z=1, +z
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)},  // y=0, -y
      {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0)},  // y=1, +y
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0)},  // x=0, -x
      {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)},  // x=1, +x
  }};
  return sides;
}

namespace {

// The grid of each cube side, n by n squares, with the vertices the sides share merged.
// square(a, b, c, d) receives each square's corners, counter-clockwise seen from outside.
template <class Square>
std::vector<Eigen::Vector3d> cube_grid(int n, double size, Square square) {
  std::vector<Eigen::Vector3d> pts;
  std::map<std::array<long, 3>, int> index;
  auto vertex = [&](const Eigen::Vector3d& p) {
    std::array<long, 3> key = {std::lround(p.x() * n), std::lround(p.y() * n), std::lround(p.z() * n)};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    pts.push_back(p * size);
    return index[key] = int(pts.size()) - 1;
  };
  for (const auto& s : cube_sides()) {
    auto p = [&](int i, int j) { return vertex(s[0] + s[1] * double(i) / n + s[2] * double(j) / n); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);  // numbered in this order
        square(a, b, c, d);
      }
  }
  return pts;
}

}  // namespace

TriMesh make_cube(int n, double size) {
  std::vector<std::array<int, 3>> tris;
  const std::vector<Eigen::Vector3d> pts = cube_grid(n, size, [&](int a, int b, int c, int d) {
    tris.push_back({a, b, c});
    tris.push_back({a, c, d});
  });
  return from_lists(pts, tris);
}

QuadMesh make_quad_cube(int n) {
  QuadMesh q;
  const std::vector<Eigen::Vector3d> pts =
      cube_grid(n, 1.0, [&](int a, int b, int c, int d) { q.faces.push_back({a, b, c, d}); });
  q.vertices.resize(Eigen::Index(pts.size()), 3);
  for (size_t v = 0; v < pts.size(); ++v) q.vertices.row(Eigen::Index(v)) = pts[v].transpose();
  return q;
}

TriMesh make_cylinder(double radius, double height, int nu, int nv) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * M_PI * i / nu;
      pts.emplace_back(radius * std::cos(u), radius * std::sin(u), height * j / nv);
    }
  auto id = [&](int i, int j) { return j * nu + (i + nu) % nu; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(pts, tris);
}

void displace_randomly(TriMesh& mesh, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dist(-amplitude, amplitude);
  mesh.request_vertex_normals();
  mesh.request_face_normals();
  mesh.update_normals();
  std::vector<TriMesh::Point> moved(mesh.n_vertices());
  for (auto v : mesh.vertices()) moved[v.idx()] = mesh.point(v) + mesh.normal(v) * dist(rng);
  for (auto v : mesh.vertices()) mesh.set_point(v, moved[v.idx()]);
  mesh.release_vertex_normals();
  mesh.release_face_normals();
}

std::string shared_data(const std::string& name) { return std::string(LQ_SHARED_DATA) + "/" + name; }
std::string test_data(const std::string& name) { return std::string(LQ_TEST_DATA) + "/" + name; }
std::string tool_path(const std::string& name) { return std::string(LQ_BIN_DIR) + "/" + name; }

CommandResult run_command(const std::string& command) {
  const std::string dir = temp_dir("cmd");
  const std::string out = dir + "/out", err = dir + "/err";
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

std::string temp_dir(const std::string& tag) {
  static int counter = 0;
  const auto base = std::filesystem::temp_directory_path() /
                    ("lq-test-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  return base.string();
}

QuadMesh polygon_mesh_of(const TriMesh& mesh) {
  QuadMesh q;
  q.vertices.resize(Eigen::Index(mesh.n_vertices()), 3);
  for (auto v : mesh.vertices())
    for (int k = 0; k < 3; ++k) q.vertices(v.idx(), k) = mesh.point(v)[k];
  for (auto f : mesh.faces()) {
    std::vector<int> ids;
    for (auto v : mesh.fv_range(f)) ids.push_back(v.idx());
    q.faces.push_back(ids);
  }
  return q;
}

ConeFan make_cone_fan(int k, int K, int r) {
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::Vector3d> pts;
  std::map<std::pair<int, int>, Eigen::Vector2d> uv_of;
  ConeFan fan;
  auto ray = [&](int j) { const double a = 2 * M_PI * j / k; return Eigen::Vector3d(std::cos(a), std::sin(a), 0); };
  auto vertex = [&](int i, int a, int b) {
    std::array<int, 3> key;
    if (a == 0 && b == 0) key = {-1, 0, 0};
    else if (b == 0) key = {(i % k), a, -1};
    else if (a == 0) key = {((i + 1) % k), b, -1};
    else key = {100 + i, a, b};
    auto it = index.find(key);
    int id;
    if (it == index.end()) {
      const double s = double(a) / r, t = double(b) / r;
      const Eigen::Vector3d d = 1.3 * (ray(i) + ray(i + 1)).normalized();
      pts.push_back(s * (1 - t) * ray(i) + s * t * d + (1 - s) * t * ray(i + 1));
      id = index[key] = int(pts.size()) - 1;
      if (a > 0 && b > 0) fan.interior[{i, a * 100 + b}] = id;
    } else {
      id = it->second;
    }
    uv_of[{id, i}] = Eigen::Vector2d(double(K) * a / r, double(K) * b / r);
    return id;
  };
  std::vector<std::array<int, 3>> tris;
  std::vector<int> sector_of;
  for (int i = 0; i < k; ++i)
    for (int a = 0; a < r; ++a)
      for (int b = 0; b < r; ++b) {
        const int v00 = vertex(i, a, b), v10 = vertex(i, a + 1, b), v11 = vertex(i, a + 1, b + 1), v01 = vertex(i, a, b + 1);
        tris.push_back({v00, v10, v11});
        tris.push_back({v00, v11, v01});
        sector_of.push_back(i);
        sector_of.push_back(i);
      }
  Eigen::MatrixX3d V(pts.size(), 3);
  Eigen::MatrixX3i F(tris.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) V.row(i) = pts[i].transpose();
  for (size_t i = 0; i < tris.size(); ++i) F.row(i) << tris[i][0], tris[i][1], tris[i][2];
  fan.mesh = mesh_from_soup(V, F);
  fan.param.corner_uv.resize(Eigen::Index(fan.mesh.n_faces()), 6);
  for (auto f : fan.mesh.faces()) {
    int c = 0;
    for (auto v : fan.mesh.fv_range(f)) {
      const Eigen::Vector2d w = uv_of.at({v.idx(), sector_of[f.idx()]});
      fan.param.corner_uv(f.idx(), 2 * c) = w.x(), fan.param.corner_uv(f.idx(), 2 * c + 1) = w.y();
      ++c;
    }
  }
  return fan;
}

}  // namespace lq::test
