#include <cmath>
#include <vector>

#include "gaussian_sums.h"
#include "lq/normals/geodesic_ball.h"
#include "lq/util/parallel_tasks.h"

namespace lq {
namespace detail {

GaussianSums exact_gaussian_sums(const TriMesh& mesh, const Eigen::MatrixX3d& N,
                                 const Eigen::VectorXd& sigma, double radius_factor, int threads,
                                 const Progress& progress) {
  const int nf = static_cast<int>(mesh.n_faces());
  const GeodesicBallMesh gm(mesh, threads);
  std::vector<double> out(3 * static_cast<size_t>(nf), 0.0);
  std::vector<int> ball_size(nf, 0);
  // Sources are processed, and N is read, in the ball mesh's cache-friendly order; each output row
  // still depends on its own face only, so the schedule cannot change the result.
  const std::vector<int>& order = gm.face_order();
  std::vector<double> n3(3 * static_cast<size_t>(nf));
  for (int i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) n3[3 * i + k] = N(order[i], k);

  constexpr int kChunk = 128;
  const int n_chunks = (nf + kChunk - 1) / kChunk;
  std::vector<GeodesicBall> balls;
  for (int t = 0; t < threads; ++t) balls.emplace_back(gm);
  parallel_tasks(
      n_chunks, threads,
      [&](int worker, int chunk) {
        GeodesicBall& ball = balls[worker];
        const int begin = chunk * kChunk, end = std::min(nf, begin + kChunk);
        for (int i = begin; i < end; ++i) {
          const int f = order[i];
          const double s = sigma[f];
          if (s == 0) {
            for (int k = 0; k < 3; ++k) out[3 * f + k] = n3[3 * i + k];
            continue;
          }
          const std::vector<BallFace>& b = ball.compute(f, radius_factor * s);
          const double inv = -0.5 / (s * s);
          double x = 0, y = 0, z = 0;
          for (const BallFace& e : b) {
            const double wgt = std::exp(e.distance * e.distance * inv) * e.area;
            const double* n = &n3[3 * static_cast<size_t>(e.local)];
            x += wgt * n[0];
            y += wgt * n[1];
            z += wgt * n[2];
          }
          out[3 * f] = x;
          out[3 * f + 1] = y;
          out[3 * f + 2] = z;
          ball_size[f] = static_cast<int>(b.size());
        }
      },
      [&](int chunk) { return static_cast<long long>(std::min(kChunk, nf - chunk * kChunk)); },
      progress, "filtering normals");

  GaussianSums res;
  long long total = 0;
  int counted = 0;
  for (int f = 0; f < nf; ++f)
    if (sigma[f] > 0) {
      total += ball_size[f];
      ++counted;
    }
  res.mean_ball_faces = counted ? static_cast<double>(total) / counted : 0.0;
  res.sums.resize(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) res.sums(f, k) = out[3 * f + k];
  return res;
}

}  // namespace detail
}  // namespace lq
