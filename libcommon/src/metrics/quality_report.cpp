#include "lq/metrics/quality_report.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>
#include <utility>

#include <Eigen/Geometry>

#include "lq/util/errors.h"

namespace lq {

double scaled_jacobian(const Eigen::Vector3d p[4]) {
  // Newell normal: robust for non-planar quads.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) n += p[i].cross(p[(i + 1) % 4]);
  if (n.norm() <= 0) return 0.0;
  n.normalize();
  double mn = 1.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
    const double la = a.norm(), lb = b.norm();
    if (la <= 0 || lb <= 0) return 0.0;
    mn = std::min(mn, a.cross(b).dot(n) / (la * lb));
  }
  return mn;
}

QualityReport quality_report(const QuadMesh& quads, const TriMesh& input, double s, const HausdorffOptions& options) {
  if (!(s > 0)) throw InputError("quality_report: the target edge length must be positive");
  QualityReport q;
  q.output = mesh_topology(quads);
  q.input = mesh_topology(input);
  for (const auto& f : quads.faces) (f.size() == 4 ? q.quads : q.other_faces)++;
  q.quad_fraction = quads.faces.empty() ? 0.0 : double(q.quads) / double(quads.faces.size());

  auto pos = [&](int v) -> Eigen::Vector3d { return quads.vertices.row(v).transpose(); };
  // Edge lengths over distinct edges.
  std::set<std::pair<int, int>> edges;
  for (const auto& f : quads.faces)
    for (size_t i = 0; i < f.size(); ++i) edges.insert(std::minmax(f[i], f[(i + 1) % f.size()]));
  // Two passes (mean, then squared deviations): E[x²] - E[x]² loses all digits on uniform edges.
  std::vector<double> lengths;
  lengths.reserve(edges.size());
  for (const auto& [a, b] : edges) lengths.push_back((pos(a) - pos(b)).norm() / s);
  if (!lengths.empty()) {
    const double n = double(lengths.size());
    double sum = 0;
    for (double l : lengths) sum += l;
    q.edge_length_mean = sum / n;
    double dev2 = 0;
    for (double l : lengths) dev2 += (l - q.edge_length_mean) * (l - q.edge_length_mean);
    q.edge_length_std = std::sqrt(dev2 / n);
  }
  // Angles and scaled Jacobians of the quads.
  double dev_sum = 0, sj_sum = 0;
  int corners = 0;
  q.scaled_jacobian_min = q.quads > 0 ? 1.0 : 0.0;
  for (const auto& f : quads.faces) {
    if (f.size() != 4) continue;
    Eigen::Vector3d p[4];
    for (int i = 0; i < 4; ++i) p[i] = pos(f[i]);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
      const double ang = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
      const double dev = std::abs(ang - 90.0);
      dev_sum += dev;
      q.angle_deviation_max_deg = std::max(q.angle_deviation_max_deg, dev);
      ++corners;
    }
    const double sj = scaled_jacobian(p);
    sj_sum += sj;
    q.scaled_jacobian_min = std::min(q.scaled_jacobian_min, sj);
  }
  if (corners > 0) q.angle_deviation_mean_deg = dev_sum / corners;
  if (q.quads > 0) q.scaled_jacobian_mean = sj_sum / q.quads;
  q.distance = hausdorff_distance(quads, input, options);
  return q;
}

}  // namespace lq
