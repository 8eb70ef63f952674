#include "lq/normals/geodesic_chart.h"

#include <cmath>
#include <string>

#include "front_propagation.h"
#include "lq/util/errors.h"

namespace lq {

struct GeodesicChart::Work : front::Workspace {
  std::vector<ChartFace> out;
};

GeodesicChart::GeodesicChart(const GeodesicBallMesh& mesh)
    : mesh_(&mesh), work_(std::make_unique<Work>()) {
  work_->init(mesh.data(), true);
}
GeodesicChart::~GeodesicChart() = default;
GeodesicChart::GeodesicChart(GeodesicChart&&) noexcept = default;

double GeodesicChart::vertex_distance(int v) const {
  return work_->vs[mesh_->data().vert_local[v]].dist;
}

void GeodesicChart::vertex_chart(int v, double u[2]) const {
  const int l = mesh_->data().vert_local[v];
  u[0] = work_->chart[2 * l];
  u[1] = work_->chart[2 * l + 1];
}

const std::vector<ChartFace>& GeodesicChart::compute(int source_face, double r) {
  const GeodesicBallMesh::Data& d = mesh_->data();
  Work& w = *work_;
  if (source_face < 0 || source_face >= d.nf)
    throw InputError("geodesic chart: source face " + std::to_string(source_face) +
                     " out of range");
  if (!(r >= 0) || !std::isfinite(r))
    throw InputError("geodesic chart: radius must be finite and >= 0, got " + std::to_string(r));
  front::propagate<true>(d, w, d.face_local[source_face], r);
  w.out.clear();
  for (int f : w.faces) {
    const front::FaceHot& H = d.hot[f];
    ChartFace cf;
    cf.face = d.face_orig[f];
    cf.local = f;
    bool reached = true;
    for (int c = 0; c < 3; ++c) {
      const int v = H.v[c];
      reached = reached && w.vs[v].dist < front::kInf;
      cf.u[c][0] = w.chart[2 * v];
      cf.u[c][1] = w.chart[2 * v + 1];
    }
    if (reached) w.out.push_back(cf);
  }
  return w.out;
}

}  // namespace lq
