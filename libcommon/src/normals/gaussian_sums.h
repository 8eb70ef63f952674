#pragma once
// Internal to the normals module: the unnormalized sums of the geodesic Gaussian filter (paper §3),
//   S(f) = Σ_{f' ∈ B_r(f)} N(f') G_σ(f)(dist(c(f), c(f'))) area(f' ∩ B_r(f)),  r = radius_factor σ(f),
// for every face with σ(f) > 0 (rows of faces with σ(f) = 0 hold N(f)). Two ways to get them:
// one geodesic ball per face (exact_gaussian.cpp), or one geodesic chart per cluster of nearby
// faces (clustered_gaussian.cpp, the default: much faster on large balls, the same result on a
// developable surface). Both are bitwise deterministic for any thread count.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/normals/geodesic_ball.h"
#include "lq/util/progress.h"

namespace lq {
namespace detail {

// The Gaussian sum over one geodesic ball: Σ exp(-d²/2σ²) · area · N(face), N read from n3 (three
// values per face in GeodesicBallMesh::face_order(), indexed by BallFace::local). Writes out[0..2].
void ball_sum(const std::vector<BallFace>& ball, double sigma, const std::vector<double>& n3,
              double* out);

// Mean of size[i] over the faces with sigma[i] > 0 (n entries each); their count in *filtered.
double mean_ball_faces(const std::vector<int>& size, const double* sigma, int n, int* filtered);

struct GaussianSums {
  Eigen::MatrixX3d sums;       // #F by 3
  double mean_ball_faces = 0;  // mean number of faces with positive weight, faces with σ > 0
  double mean_cluster_faces = 0;  // clustered: mean sources per chart (0 for the exact method)
  long long exact_faces = 0;      // clustered: sources whose ball met a tear or a boundary of their
                                  // chart and was computed as one geodesic ball instead
};

GaussianSums exact_gaussian_sums(const TriMesh& mesh, const Eigen::MatrixX3d& N,
                                 const Eigen::VectorXd& sigma, double radius_factor, int threads,
                                 const Progress& progress);

// Whether the average ball (π r² over the mean face area; area: #F face areas) is large enough for
// shared charts to beat one ball per face.
bool charts_pay(const Eigen::VectorXd& area, const Eigen::VectorXd& sigma, double radius_factor);

// cluster_fraction: clusters reach at most cluster_fraction · r of their seed (> 0).
GaussianSums clustered_gaussian_sums(const TriMesh& mesh, const Eigen::MatrixX3d& N,
                                     const Eigen::VectorXd& sigma, double radius_factor,
                                     double cluster_fraction, int threads,
                                     const Progress& progress);

}  // namespace detail
}  // namespace lq
