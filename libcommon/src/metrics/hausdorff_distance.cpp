#include "lq/metrics/hausdorff_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "lq/metrics/surface_projector.h"
#include "lq/util/errors.h"
#include "lq/util/parallel_tasks.h"

namespace lq {
namespace {

// Samples per task: large enough to amortize the task hand-out, small enough to share 2 cores.
constexpr int kChunk = 2048;

template <class Emit>
void sample_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int r, Emit&& emit) {
  for (int i = 0; i <= r; ++i)
    for (int j = 0; i + j <= r; ++j) emit(a + (b - a) * (double(i) / r) + (c - a) * (double(j) / r));
}

int thread_count(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Distance of every sample to the surface, in parallel chunks. Each chunk writes only its own
// entries and the max and sum are taken in sample order afterwards, so the result does not
// depend on the thread count.
double max_and_mean_distance(const SurfaceProjector& surface, const std::vector<Eigen::Vector3d>& pts,
                             int threads, double* mean) {
  std::vector<double> dist(pts.size(), 0.0);
  const int n = static_cast<int>(pts.size());
  const int chunks = (n + kChunk - 1) / kChunk;
  parallel_tasks(
      chunks, thread_count(threads),
      [&](int, int c) {
        for (int i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
          dist[size_t(i)] = (pts[size_t(i)] - surface.closest(pts[size_t(i)]).position).norm();
      },
      {}, {}, "hausdorff distance");
  double mx = 0.0, sum = 0.0;
  for (double d : dist) {
    mx = std::max(mx, d);
    sum += d;
  }
  *mean = pts.empty() ? 0.0 : sum / double(pts.size());
  return mx;
}

// Only the largest distance: a sample whose distance to the last found closest face (an upper
// bound of its distance to the surface, no search) is already below the chunk's running max
// cannot raise it and needs no query. The skipped samples' distances are at most the max, so the
// max is the same value the query of every sample gives; chunks are fixed, so it does not depend
// on the thread count either.
double max_distance(const SurfaceProjector& surface, const std::vector<Eigen::Vector3d>& pts, int threads) {
  const int n = static_cast<int>(pts.size());
  const int chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> chunk_max(size_t(chunks), 0.0);
  // The bound and the query's distance are two roundings of lengths that may be equal: skip only
  // with a margin far above their round-off.
  constexpr double kMargin = 1.0 + 1e-9;
  parallel_tasks(
      chunks, thread_count(threads),
      [&](int, int c) {
        double mx = 0.0;
        SurfacePoint last;
        for (int i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
          const Eigen::Vector3d& x = pts[size_t(i)];
          if (last.triangle >= 0 && surface.distance_to_face(x, last) * kMargin < mx) continue;
          last = surface.closest(x);
          mx = std::max(mx, (x - last.position).norm());
        }
        chunk_max[size_t(c)] = mx;
      },
      {}, {}, "hausdorff distance");
  double mx = 0.0;
  for (double d : chunk_max) mx = std::max(mx, d);
  return mx;
}

double bbox_diagonal(const TriMesh& input) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (auto v : input.vertices()) {
    const Eigen::Vector3d p = to_eigen(input.point(v));
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

std::vector<Eigen::Vector3d> input_samples(const TriMesh& input, int resolution) {
  std::vector<Eigen::Vector3d> samples;
  if (resolution <= 1)
    for (auto v : input.vertices()) samples.push_back(to_eigen(input.point(v)));
  for (auto f : input.faces()) {
    Eigen::Vector3d c[3];
    int k = 0;
    for (auto v : input.fv_range(f)) c[k++] = to_eigen(input.point(v));
    if (resolution == 0) samples.push_back((c[0] + c[1] + c[2]) / 3.0);
    if (resolution > 1)
      sample_triangle(c[0], c[1], c[2], resolution, [&](const Eigen::Vector3d& p) { samples.push_back(p); });
  }
  return samples;
}

bool has_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b - a).cross(c - a).squaredNorm() > 0.0;
}

bool any_area(const TriMesh& input) {
  for (auto f : input.faces()) {
    Eigen::Vector3d c[3];
    int k = 0;
    for (auto v : input.fv_range(f)) c[k++] = to_eigen(input.point(v));
    if (has_area(c[0], c[1], c[2])) return true;
  }
  return false;
}

// surface: the input's projector, or null when the input has no face of positive area (then
// nothing lies on it and output_to_input stays 0, as for an empty quad mesh).
HausdorffDistance distances(const QuadMesh& quads, const TriMesh& input, const SurfaceProjector* surface,
                            const HausdorffOptions& options) {
  HausdorffDistance h;
  h.bbox_diagonal = bbox_diagonal(input);
  const std::vector<Eigen::Vector3d> in_samples = input_samples(input, options.input_resolution);
  std::vector<Eigen::Vector3d> out_corners, out_samples;
  const int r = std::max(1, options.output_resolution);
  for (const auto& f : quads.faces) {
    if (f.size() < 3) continue;
    const Eigen::Vector3d a = quads.vertices.row(f[0]).transpose();
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      const Eigen::Vector3d b = quads.vertices.row(f[i]).transpose(), c = quads.vertices.row(f[i + 1]).transpose();
      if (has_area(a, b, c)) out_corners.insert(out_corners.end(), {a, b, c});
      sample_triangle(a, b, c, r, [&](const Eigen::Vector3d& p) { out_samples.push_back(p); });
    }
  }
  h.input_samples = int(in_samples.size());
  h.output_samples = int(out_samples.size());
  const double diag = h.bbox_diagonal > 0 ? h.bbox_diagonal : 1.0;
  if (surface && !out_samples.empty()) {
    double mean = 0;
    h.output_to_input = max_and_mean_distance(*surface, out_samples, options.threads, &mean) / diag;
    h.mean_output_to_input = mean / diag;
  }
  if (out_corners.empty()) {
    h.input_to_output = std::numeric_limits<double>::infinity();
  } else {
    const SurfaceProjector output(out_corners);
    h.input_to_output = max_distance(output, in_samples, options.threads) / diag;
  }
  h.symmetric = std::max(h.output_to_input, h.input_to_output);
  return h;
}

}  // namespace

HausdorffDistance hausdorff_distance(const QuadMesh& quads, const TriMesh& input, const HausdorffOptions& options) {
  if (input.n_faces() == 0) throw InputError("hausdorff_distance: the input has no faces");
  if (!any_area(input)) return distances(quads, input, nullptr, options);
  const SurfaceProjector surface(input);
  return distances(quads, input, &surface, options);
}

HausdorffDistance hausdorff_distance(const QuadMesh& quads, const TriMesh& input, const SurfaceProjector& surface,
                                     const HausdorffOptions& options) {
  if (input.n_faces() == 0) throw InputError("hausdorff_distance: the input has no faces");
  return distances(quads, input, &surface, options);
}

}  // namespace lq
