#include "lq/normals/filter_normals.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "diffuse_normals.h"
#include "gaussian_sums.h"
#include "lq/mesh/face_geometry.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

void validate(const TriMesh& mesh, const NormalFilterOptions& o) {
  if (mesh.n_faces() == 0) throw InputError("filter_normals: the mesh has no faces");
  if (!(o.sigma >= 0) || !std::isfinite(o.sigma))
    throw InputError("filter_normals: sigma must be finite and >= 0, got " + std::to_string(o.sigma));
  if (!(o.radius_factor > 0) || !std::isfinite(o.radius_factor))
    throw InputError("filter_normals: radius_factor must be > 0, got " +
                     std::to_string(o.radius_factor));
  if (o.face_sigma.size() != 0) {
    if (o.face_sigma.size() != static_cast<Eigen::Index>(mesh.n_faces()))
      throw InputError("filter_normals: face_sigma has " + std::to_string(o.face_sigma.size()) +
                       " entries for " + std::to_string(mesh.n_faces()) + " faces");
    for (Eigen::Index f = 0; f < o.face_sigma.size(); ++f)
      if (!(o.face_sigma[f] >= 0) || !std::isfinite(o.face_sigma[f]))
        throw InputError("filter_normals: face_sigma of face " + std::to_string(f) +
                         " must be finite and >= 0, got " + std::to_string(o.face_sigma[f]));
  }
  if (!(o.cluster_radius >= 0) || !(o.cluster_radius <= 2))
    throw InputError("filter_normals: cluster_radius must be in [0, 2], got " +
                     std::to_string(o.cluster_radius));
  if (o.diffusion_steps < 1)
    throw InputError("filter_normals: diffusion_steps must be >= 1, got " +
                     std::to_string(o.diffusion_steps));
  if (o.threads < 0)
    throw InputError("filter_normals: threads must be >= 0, got " + std::to_string(o.threads));
}

bool is_zero(const Eigen::RowVector3d& n) { return !(n.squaredNorm() > 0); }

// atan2 form: exact 0 for identical vectors, accurate for small angles (acos is not).
double angle_deg(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

// Faces whose weighted sum vanished: the area-weighted normals of the nearest ring (in edge
// adjacency) that has any nonzero input normal; (0,0,1) if the whole component has none.
void fill_fallbacks(const TriMesh& mesh, const Eigen::MatrixX3d& N, const Eigen::VectorXd& A,
                    const std::vector<int>& faces, Eigen::MatrixX3d& out) {
  std::vector<int> seen(mesh.n_faces(), -1);
  std::vector<int> ring, next;
  for (int f : faces) {
    ring.assign(1, f);
    seen[f] = f;
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    while (!ring.empty()) {
      next.clear();
      for (int g : ring)
        for (auto h : mesh.ff_range(FaceHandle(g)))
          if (seen[h.idx()] != f) {
            seen[h.idx()] = f;
            next.push_back(h.idx());
          }
      std::sort(next.begin(), next.end());  // deterministic summation order
      for (int g : next) sum += A[g] * N.row(g);
      if (sum.norm() > 0) break;
      ring.swap(next);
    }
    out.row(f) = sum.norm() > 0 ? Eigen::RowVector3d(sum.normalized())
                                : Eigen::RowVector3d(0, 0, 1);
  }
}

}  // namespace

Eigen::MatrixX3d filter_normals(const TriMesh& mesh, const NormalFilterOptions& options,
                                const Progress& progress, NormalFilterStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(mesh, options);
  const int nf = static_cast<int>(mesh.n_faces());
  const Eigen::MatrixX3d N = face_normals(mesh);
  const Eigen::VectorXd A = face_areas(mesh);
  const Eigen::VectorXd sigma =
      options.face_sigma.size() ? options.face_sigma : Eigen::VectorXd::Constant(nf, options.sigma);
  int threads = options.threads;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, (nf + 127) / 128));

  NormalFilterStats st;
  st.threads = 1;
  Eigen::MatrixX3d S;
  const bool any_filter = sigma.maxCoeff() > 0;
  if (!any_filter) {
    S = N;
  } else if (options.method == NormalFilterOptions::Method::Gaussian) {
    const detail::GaussianSums g =
        options.cluster_radius > 0 && detail::charts_pay(A, sigma, options.radius_factor)
            ? detail::clustered_gaussian_sums(mesh, N, sigma, options.radius_factor,
                                              options.cluster_radius, threads, progress)
            : detail::exact_gaussian_sums(mesh, N, sigma, options.radius_factor, threads, progress);
    S = g.sums;
    st.mean_ball_faces = g.mean_ball_faces;
    st.mean_cluster_faces = g.mean_cluster_faces;
    st.exact_ball_faces = static_cast<int>(g.exact_faces);
    st.threads = threads;
  } else {
    S = detail::diffuse_face_field(mesh, N, A, sigma, options.diffusion_steps,
                                   options.diffusion_solver == NormalFilterOptions::Solver::Direct,
                                   threads, progress);
    st.threads = options.diffusion_solver == NormalFilterOptions::Solver::Direct
                      ? 1 : threads;
  }

  Eigen::MatrixX3d normals(nf, 3);
  std::vector<int> fallback;
  for (int f = 0; f < nf; ++f) {
    const bool degenerate = is_zero(N.row(f));
    st.degenerate_faces += degenerate;
    if (sigma[f] == 0 && !degenerate) {
      normals.row(f) = N.row(f);  // bitwise the input normal
      continue;
    }
    const double len = S.row(f).norm();
    if (len > 1e-300 && std::isfinite(len)) {
      normals.row(f) = S.row(f) / len;
    } else {
      fallback.push_back(f);
      normals.row(f) = Eigen::RowVector3d(0, 0, 1);
    }
  }
  fill_fallbacks(mesh, N, A, fallback, normals);
  st.fallback_faces = static_cast<int>(fallback.size());

  double sum_angle = 0;
  int counted = 0;
  for (int f = 0; f < nf; ++f) {
    if (is_zero(N.row(f))) continue;
    const double c = N.row(f).dot(normals.row(f));
    st.flipped_faces += c < 0;
    const double ang = angle_deg(N.row(f), normals.row(f));
    sum_angle += ang;
    st.max_angle_deg = std::max(st.max_angle_deg, ang);
    ++counted;
  }
  st.mean_angle_deg = counted ? sum_angle / counted : 0.0;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats) *stats = st;
  return normals;
}

Eigen::Vector3d normal_angle_stats_deg(const Eigen::MatrixX3d& A, const Eigen::MatrixX3d& B) {
  if (A.rows() != B.rows() || A.rows() == 0)
    throw InputError("normal_angle_stats_deg: sizes differ or are zero (" +
                     std::to_string(A.rows()) + " vs " + std::to_string(B.rows()) + ")");
  std::vector<double> ang(A.rows());
  for (Eigen::Index f = 0; f < A.rows(); ++f)
    ang[f] = angle_deg(A.row(f), B.row(f));
  double mean = 0;
  for (double a : ang) mean += a;
  mean /= ang.size();
  const double mx = *std::max_element(ang.begin(), ang.end());
  const size_t k = std::min(ang.size() - 1, static_cast<size_t>(0.95 * ang.size()));
  std::nth_element(ang.begin(), ang.begin() + k, ang.end());
  return {mean, mx, ang[k]};
}

}  // namespace lq
