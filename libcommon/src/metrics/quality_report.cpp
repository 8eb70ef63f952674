#include "lq/metrics/quality_report.h"

#include "lq/util/errors.h"

namespace lq {

namespace {

// Everything but the distance, which needs the input's closest-point tree.
QualityReport report_without_distance(const QuadMesh& quads, const TriMesh& input, double s) {
  if (!(s > 0)) throw InputError("quality_report: the target edge length must be positive");
  QualityReport q;
  q.output = mesh_topology(quads);
  q.input = mesh_topology(input);
  for (const auto& f : quads.faces) (f.size() == 4 ? q.quads : q.other_faces)++;
  q.quad_fraction = quads.faces.empty() ? 0.0 : double(q.quads) / double(quads.faces.size());

  const ElementQuality e = element_quality(quads, s);
  q.edge_length_mean = e.edge_length_mean;
  q.edge_length_std = e.edge_length_std;
  q.angle_deviation_mean_deg = e.angle_deviation_mean_deg;
  q.angle_deviation_p99_deg = e.angle_deviation_p99_deg;
  q.angle_deviation_max_deg = e.angle_deviation_max_deg;
  q.scaled_jacobian_min = e.scaled_jacobian_min;
  q.scaled_jacobian_p1 = e.scaled_jacobian_p1;
  q.scaled_jacobian_mean = e.scaled_jacobian_mean;
  q.inverted_quads = e.inverted_quads;
  return q;
}

}  // namespace

QualityReport quality_report(const QuadMesh& quads, const TriMesh& input, double s, const HausdorffOptions& options) {
  QualityReport q = report_without_distance(quads, input, s);
  q.distance = hausdorff_distance(quads, input, options);
  return q;
}

QualityReport quality_report(const QuadMesh& quads, const TriMesh& input, double s, const SurfaceProjector& surface,
                             const HausdorffOptions& options) {
  QualityReport q = report_without_distance(quads, input, s);
  q.distance = hausdorff_distance(quads, input, surface, options);
  return q;
}

}  // namespace lq
