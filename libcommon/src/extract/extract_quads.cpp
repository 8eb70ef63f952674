#include "lq/extract/extract_quads.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "lq/util/errors.h"
#include "extractor.h"
#include "lq/extract/dissolve_valence_two.h"
#include "lq/extract/keep_manifold.h"
#include "lq/extract/split_even_faces.h"

namespace lq {
namespace extract_detail {

QuadMesh Extractor::run() {
  build_faces();
  report(progress_, 0.1, "extract: sanitize");
  sanitize();
  report(progress_, 0.2, "extract: grid points");
  find_grid_points();
  mark_points_on_cones();
  st_.grid_unit = options_.grid_unit > 0 ? options_.grid_unit : estimated_grid_unit();
  st_.grid_unit_estimated = !(options_.grid_unit > 0);
  report(progress_, 0.4, "extract: trace");
  trace_all();
  report(progress_, 0.8, "extract: faces");
  QuadMesh out = build_mesh();
  keep_manifold_and_count(out);
  if (options_.dissolve_valence_two) st_.dissolved_valence_two = dissolve_valence_two(out);
  if (options_.split_even_faces) st_.even_faces_split = split_even_faces(out, options_.max_split_face_size);
  count_valences(out);
  report(progress_, 1.0, "extract: done");
  return out;
}

void Extractor::mark_points_on_cones() {
  for (GridPoint& g : gps_) g.on_cone = g.type == GpType::Vertex && vertex_singular_[g.elem];
}

double Extractor::estimated_grid_unit() const {
  std::vector<double> ratio;
  ratio.reserve(faces_.size());
  for (size_t f = 0; f < faces_.size(); ++f) {
    const auto& r = raw_[f];
    const double uv_area = std::abs((r[2] - r[0]) * (r[5] - r[1]) - (r[4] - r[0]) * (r[3] - r[1]));
    const double area3 = face_normal3(int(f)).norm();
    if (uv_area > 0 && area3 > 0) ratio.push_back(std::sqrt(area3 / uv_area));
  }
  if (ratio.empty()) return 1.0;
  std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
  return ratio[ratio.size() / 2];
}

void Extractor::keep_manifold_and_count(QuadMesh& q) {
  const ManifoldRepair r = keep_manifold(q);
  st_.spikes_removed = r.spikes_removed;
  st_.cancelled_face_pairs = r.cancelled_face_pairs;
  st_.spiked_hexagons_split = r.spiked_hexagons_split;
  st_.non_manifold_faces_dropped = r.faces_dropped();
  st_.dropped_face_positions = r.dropped_face_positions;
}

void Extractor::count_valences(const QuadMesh& q) {
  const ValenceCounts c = interior_valence_counts(q);
  st_.valence_two_vertices = c.two;
  st_.valence_six_plus_vertices = c.six_or_more;
  st_.faces_by_size.clear();
  for (const auto& f : q.faces) ++st_.faces_by_size[int(f.size())];
}


}  // namespace extract_detail

QuadMesh extract_quads(const TriMesh& mesh, const Parametrization& param, const ExtractOptions& options,
                       const Progress& progress, ExtractStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  ExtractStats local;
  ExtractStats& st = stats ? *stats : local;
  st = ExtractStats{};
  extract_detail::Extractor ex(mesh, param, options, progress, st);
  QuadMesh out = ex.run();
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace lq
