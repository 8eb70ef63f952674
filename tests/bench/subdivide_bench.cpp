// Input maker of scripts/bench-e2e (issue 15): midpoint subdivision of a triangle mesh (every
// triangle into four, new vertices at edge midpoints, no smoothing), to measure how the tools
// scale on the same surface at four times the faces.
//
// usage: bench_subdivide IN OUT.off [LEVELS]   (LEVELS default 1). A benchmark helper, not a test.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lq/formats/read_mesh.h"

namespace lq {
namespace {

struct Soup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> faces;
};

Soup from_mesh(const TriMesh& mesh) {
  Soup s;
  for (auto vh : mesh.vertices()) s.points.push_back(to_eigen(mesh.point(vh)));
  for (auto fh : mesh.faces()) {
    std::array<int, 3> f{};
    int k = 0;
    for (auto vh : mesh.fv_range(fh)) f[k++] = vh.idx();
    s.faces.push_back(f);
  }
  return s;
}

// One level: the midpoint of edge (i, j) is created once, found again through the sorted
// adjacency list of its smaller vertex.
Soup subdivide(const Soup& in) {
  Soup out;
  out.points = in.points;
  std::vector<std::vector<std::pair<int, int>>> mid(in.points.size());
  auto midpoint = [&](int i, int j) {
    const int a = std::min(i, j), b = std::max(i, j);
    for (const auto& [other, m] : mid[a])
      if (other == b) return m;
    const int m = static_cast<int>(out.points.size());
    out.points.push_back(0.5 * (in.points[a] + in.points[b]));
    mid[a].emplace_back(b, m);
    return m;
  };
  out.faces.reserve(4 * in.faces.size());
  for (const auto& f : in.faces) {
    const int m01 = midpoint(f[0], f[1]), m12 = midpoint(f[1], f[2]), m20 = midpoint(f[2], f[0]);
    out.faces.push_back({f[0], m01, m20});
    out.faces.push_back({f[1], m12, m01});
    out.faces.push_back({f[2], m20, m12});
    out.faces.push_back({m01, m12, m20});
  }
  return out;
}

void write_off(const Soup& s, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "OFF\n%zu %zu 0\n", s.points.size(), s.faces.size());
  for (const auto& p : s.points) std::fprintf(f, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  for (const auto& t : s.faces) std::fprintf(f, "3 %d %d %d\n", t[0], t[1], t[2]);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace
}  // namespace lq

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: bench_subdivide IN OUT.off [LEVELS]\n");
    return 2;
  }
  try {
    lq::Soup s = lq::from_mesh(lq::formats::read_mesh(argv[1]).mesh);
    const int levels = argc == 4 ? std::atoi(argv[3]) : 1;
    for (int l = 0; l < levels; ++l) s = lq::subdivide(s);
    lq::write_off(s, argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_subdivide: %s: %s\n", argv[1], e.what());
    return 1;
  }
  return 0;
}
