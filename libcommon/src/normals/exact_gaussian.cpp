#include <cmath>
#include <vector>

#include "gaussian_sums.h"
#include "lq/normals/geodesic_ball.h"
#include "lq/util/parallel_tasks.h"

namespace lq {
namespace detail {

double mean_ball_faces(const std::vector<int>& size, const double* sigma, int n, int* filtered) {
  long long total = 0;
  *filtered = 0;
  for (int i = 0; i < n; ++i)
    if (sigma[i] > 0) {
      total += size[i];
      ++*filtered;
    }
  return *filtered ? static_cast<double>(total) / *filtered : 0.0;
}

void ball_sum(const std::vector<BallFace>& ball, double sigma, const std::vector<double>& n3,
              double* out) {
  const double inv = -0.5 / (sigma * sigma);
  double x = 0, y = 0, z = 0;
  for (const BallFace& e : ball) {
    const double wgt = std::exp(e.distance * e.distance * inv) * e.area;
    const double* n = &n3[3 * static_cast<size_t>(e.local)];
    x += wgt * n[0];
    y += wgt * n[1];
    z += wgt * n[2];
  }
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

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
          ball_sum(b, s, n3, &out[3 * static_cast<size_t>(f)]);
          ball_size[f] = static_cast<int>(b.size());
        }
      },
      [&](int chunk) { return static_cast<long long>(std::min(kChunk, nf - chunk * kChunk)); },
      progress, "filtering normals");

  GaussianSums res;
  int filtered = 0;
  res.mean_ball_faces = mean_ball_faces(ball_size, sigma.data(), nf, &filtered);
  res.sums.resize(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) res.sums(f, k) = out[3 * f + k];
  return res;
}

}  // namespace detail
}  // namespace lq
