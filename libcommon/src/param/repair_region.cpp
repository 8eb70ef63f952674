#include "repair_region.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace lq::repair {

Eigen::VectorXd signed_uv_areas(const CutMesh& cut, const Eigen::VectorXd& x) {
  const Eigen::Index nf = Eigen::Index(cut.corner_copy.size() / 3);
  Eigen::VectorXd area(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int* c = &cut.corner_copy[3 * f];
    const Eigen::Vector2d p0 = x.segment<2>(2 * c[0]), p1 = x.segment<2>(2 * c[1]), p2 = x.segment<2>(2 * c[2]);
    area[f] = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
  }
  return area;
}

Eigen::MatrixXd corner_uv(const CutMesh& cut, const Eigen::VectorXd& x) {
  const Eigen::Index nf = Eigen::Index(cut.corner_copy.size() / 3);
  Eigen::MatrixXd uv(nf, 6);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) uv.block<1, 2>(f, 2 * k) = x.segment<2>(2 * cut.corner_copy[3 * f + k]).transpose();
  return uv;
}

std::vector<char> flip_targets(const ProjectedCross& cross, const Eigen::VectorXd& area) {
  std::vector<char> flip(size_t(area.size()), 0);
  for (Eigen::Index f = 0; f < area.size(); ++f) flip[f] = cross.reversed[f] && area[f] < -kDegenerateArea;
  return flip;
}

OrientationCounts count_orientation(const ProjectedCross& cross, const std::vector<char>& flip,
                                    const std::vector<char>& no_frame, const Eigen::VectorXd& area) {
  OrientationCounts n;
  for (Eigen::Index f = 0; f < area.size(); ++f) {
    if (no_frame[f]) continue;
    n.bad += is_bad(area[f], flip[f]);
    n.unintended += !cross.reversed[f] && area[f] < -kDegenerateArea;
  }
  return n;
}

std::vector<char> region_around(const TriMesh& mesh, const Eigen::VectorXd& target_length,
                                const std::vector<char>& bad_face, double radius) {
  const size_t nv = mesh.n_vertices();
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (auto f : mesh.faces())
    if (bad_face[f.idx()])
      for (auto v : mesh.fv_range(f))
        if (dist[v.idx()] > 0) {
          dist[v.idx()] = 0;
          heap.emplace(0.0, v.idx());
        }
  while (!heap.empty()) {
    const auto [dv, v] = heap.top();
    heap.pop();
    if (dv > dist[v]) continue;
    for (auto h : mesh.voh_range(VertexHandle(v))) {
      double S = 0;
      int n = 0;
      for (auto g : {mesh.face_handle(h), mesh.opposite_face_handle(h)})
        if (g.is_valid()) S += target_length[g.idx()], ++n;
      const double len = (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(VertexHandle(v))).norm() / (S / n);
      const int w = mesh.to_vertex_handle(h).idx();
      if (dv + len < dist[w] && dv + len <= radius) {
        dist[w] = dv + len;
        heap.emplace(dist[w], w);
      }
    }
  }
  std::vector<char> in(nv, 0);
  for (size_t v = 0; v < nv; ++v) in[v] = dist[v] <= radius;
  return in;
}

}  // namespace lq::repair
