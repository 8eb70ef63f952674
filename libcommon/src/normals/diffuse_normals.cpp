#include "diffuse_normals.h"
#include "morton_order.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include <Eigen/Sparse>
#ifdef LQ_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include "lq/util/errors.h"

namespace lq::detail {
namespace {

// Relative residual |Kx - b| / |b| at which CG stops (per coordinate): the normals' direction is
// then accurate to ~1e-3 degrees, far below what the later stages resolve.
constexpr double kCgTolerance = 1e-6;
constexpr int kBlock = 8192;  // rows per work unit; fixed, so sums do not depend on threads

// Run fn(block) for every block on `threads` threads (the caller included).
template <class Fn>
void parallel_blocks(int nblocks, int threads, const Fn& fn) {
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int b; (b = next.fetch_add(1)) < nblocks;) fn(b);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, nblocks); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

// The system (D - W) x = b in ELL form: row i has diagonal diag[i] and up to three off-diagonal
// entries -w[3i+k] in column nb[3i+k] (-1 = none).
struct FaceSystem {
  int n = 0;
  std::vector<double> diag, w;
  std::vector<int> nb;
};

using Sums3 = std::array<double, 3>;

// The work of Jacobi-preconditioned CG on the three coordinates at once (one matrix pass per
// iteration for all three), parallel over fixed row blocks: every dot product is summed per block,
// then over the blocks in order, so the result is the same for any thread count.
struct BlockPcg {
  const FaceSystem& S;
  int threads;
  int n, nblocks;
  std::vector<double> r, z, p, q;
  std::vector<Sums3> part_a, part_b;  // per-block partial sums

  BlockPcg(const FaceSystem& system, int n_threads)
      : S(system), threads(n_threads), n(system.n), nblocks((n + kBlock - 1) / kBlock),
        r(3 * n), z(3 * n), p(3 * n), q(3 * n), part_a(nblocks), part_b(nblocks) {}

  void rows(int blk, int& lo, int& hi) const {
    lo = blk * kBlock;
    hi = std::min(n, lo + kBlock);
  }
  // out = K in, row i.
  void apply(const std::vector<double>& in, int i, double out[3]) const {
    const double d = S.diag[i];
    double y0 = d * in[3 * i], y1 = d * in[3 * i + 1], y2 = d * in[3 * i + 2];
    for (int k = 0; k < 3; ++k) {
      const int j = S.nb[3 * i + k];
      if (j < 0) continue;
      const double wk = S.w[3 * i + k];
      y0 -= wk * in[3 * j];
      y1 -= wk * in[3 * j + 1];
      y2 -= wk * in[3 * j + 2];
    }
    out[0] = y0;
    out[1] = y1;
    out[2] = y2;
  }
  static Sums3 sum_parts(const std::vector<Sums3>& part) {
    Sums3 t = {0, 0, 0};
    for (const auto& a : part)
      for (int c = 0; c < 3; ++c) t[c] += a[c];
    return t;
  }
  // r = b - K x, z = r / d, p = z; rz = r.z, bb = b.b
  void start(const std::vector<double>& b, const std::vector<double>& x, Sums3& rz, Sums3& bb) {
    parallel_blocks(nblocks, threads, [&](int blk) {
      int lo, hi;
      rows(blk, lo, hi);
      Sums3 rz_b = {0, 0, 0}, bb_b = {0, 0, 0};
      for (int i = lo; i < hi; ++i) {
        double kx[3];
        apply(x, i, kx);
        for (int c = 0; c < 3; ++c) {
          const double ri = b[3 * i + c] - kx[c];
          r[3 * i + c] = ri;
          z[3 * i + c] = p[3 * i + c] = ri / S.diag[i];
          rz_b[c] += ri * z[3 * i + c];
          bb_b[c] += b[3 * i + c] * b[3 * i + c];
        }
      }
      part_a[blk] = rz_b;
      part_b[blk] = bb_b;
    });
    rz = sum_parts(part_a);
    bb = sum_parts(part_b);
  }
  // q = K p; returns p.q
  Sums3 multiply() {
    parallel_blocks(nblocks, threads, [&](int blk) {
      int lo, hi;
      rows(blk, lo, hi);
      Sums3 pq = {0, 0, 0};
      for (int i = lo; i < hi; ++i) {
        apply(p, i, &q[3 * i]);
        for (int c = 0; c < 3; ++c) pq[c] += p[3 * i + c] * q[3 * i + c];
      }
      part_a[blk] = pq;
    });
    return sum_parts(part_a);
  }
  // x += alpha p, r -= alpha q, z = r / d; rz' = r.z, rr = r.r
  void advance(const Sums3& alpha, std::vector<double>& x, Sums3& rz2, Sums3& rr) {
    parallel_blocks(nblocks, threads, [&](int blk) {
      int lo, hi;
      rows(blk, lo, hi);
      Sums3 rz_b = {0, 0, 0}, rr_b = {0, 0, 0};
      for (int i = lo; i < hi; ++i) {
        const double inv = 1.0 / S.diag[i];
        for (int c = 0; c < 3; ++c) {
          x[3 * i + c] += alpha[c] * p[3 * i + c];
          const double ri = r[3 * i + c] -= alpha[c] * q[3 * i + c];
          z[3 * i + c] = ri * inv;
          rz_b[c] += ri * z[3 * i + c];
          rr_b[c] += ri * ri;
        }
      }
      part_a[blk] = rz_b;
      part_b[blk] = rr_b;
    });
    rz2 = sum_parts(part_a);
    rr = sum_parts(part_b);
  }
  // p = z + beta p
  void new_direction(const Sums3& beta) {
    parallel_blocks(nblocks, threads, [&](int blk) {
      int lo, hi;
      rows(blk, lo, hi);
      for (int i = 3 * lo; i < 3 * hi; ++i) p[i] = z[i] + beta[i % 3] * p[i];
    });
  }
};

// Solve K x = b (three coordinates), x holding the start on entry.
void block_pcg(const FaceSystem& S, const std::vector<double>& b, std::vector<double>& x,
               int threads) {
  BlockPcg cg(S, threads);
  Sums3 rz, bb;
  cg.start(b, x, rz, bb);
  std::array<bool, 3> active;
  for (int c = 0; c < 3; ++c) active[c] = bb[c] > 0 && rz[c] > 0;
  const int max_iter = 20000;
  int it = 0;
  for (; it < max_iter && (active[0] || active[1] || active[2]); ++it) {
    const Sums3 pq = cg.multiply();
    Sums3 alpha;
    for (int c = 0; c < 3; ++c) alpha[c] = active[c] && pq[c] > 0 ? rz[c] / pq[c] : 0.0;
    Sums3 rz2, rr;
    cg.advance(alpha, x, rz2, rr);
    Sums3 beta;
    for (int c = 0; c < 3; ++c) {
      if (active[c] && !(rr[c] > kCgTolerance * kCgTolerance * bb[c])) active[c] = false;
      beta[c] = active[c] && rz[c] > 0 ? rz2[c] / rz[c] : 0.0;
      rz[c] = rz2[c];
    }
    cg.new_direction(beta);
  }
  if (active[0] || active[1] || active[2])
    throw SolverError("normal diffusion: conjugate gradients did not converge in " +
                      std::to_string(max_iter) + " iterations");
}

std::vector<Eigen::Vector3d> face_barycenters(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> bary(mesh.n_faces());
  for (auto f : mesh.faces()) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto v : mesh.fv_range(f)) c += to_eigen(mesh.point(v));
    bary[f.idx()] = c / 3.0;
  }
  return bary;
}

// The system M + t L of one backward-Euler step, face f in row row_of[f]: lumped mass (face
// areas) on the diagonal, one conductance per interior edge between its two faces.
FaceSystem face_system(const TriMesh& mesh, const Eigen::VectorXd& area, const Eigen::VectorXd& sigma,
                       int steps, const std::vector<Eigen::Vector3d>& bary,
                       const std::vector<int>& row_of) {
  const int nf = static_cast<int>(mesh.n_faces());
  const double mean_area = area.sum() / std::max(1, nf);
  FaceSystem S;
  S.n = nf;
  S.diag.resize(nf);
  S.w.assign(3 * static_cast<size_t>(nf), 0.0);
  S.nb.assign(3 * static_cast<size_t>(nf), -1);
  // A zero-area face has no mass; the tiny floor keeps a component of degenerate faces regular
  // (its value is then the harmonic average of its neighbours').
  for (int f = 0; f < nf; ++f) S.diag[row_of[f]] = std::max(area[f], 1e-12 * mean_area);
  std::vector<int> fill(nf, 0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h0 = mesh.halfedge_handle(e, 0);
    const int i = mesh.face_handle(h0).idx();
    const int j = mesh.face_handle(mesh.opposite_halfedge_handle(h0)).idx();
    const Eigen::Vector3d a = to_eigen(mesh.point(mesh.from_vertex_handle(h0)));
    const Eigen::Vector3d b = to_eigen(mesh.point(mesh.to_vertex_handle(h0)));
    const double len = (b - a).norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d u = (b - a) / len;
    // Barycenter distance through the edge with face j unfolded into face i's plane.
    auto foot = [&](const Eigen::Vector3d& c, double& along, double& height) {
      along = (c - a).dot(u);
      height = (c - a - along * u).norm();
    };
    double ai, hi, aj, hj;
    foot(bary[i], ai, hi);
    foot(bary[j], aj, hj);
    const double dist = std::max(std::sqrt((ai - aj) * (ai - aj) + (hi + hj) * (hi + hj)),
                                 1e-12 * len);
    const double kappa = (sigma[i] * sigma[i] + sigma[j] * sigma[j]) / 4.0 / steps;
    const double w = kappa * len / dist;
    if (!(w > 0)) continue;
    const int ri = row_of[i], rj = row_of[j];
    if (fill[ri] >= 3 || fill[rj] >= 3) continue;  // cannot happen on a triangle mesh
    S.nb[3 * ri + fill[ri]] = rj;
    S.w[3 * ri + fill[ri]++] = w;
    S.nb[3 * rj + fill[rj]] = ri;
    S.w[3 * rj + fill[rj]++] = w;
    S.diag[ri] += w;
    S.diag[rj] += w;
  }
  return S;
}

// `steps` backward-Euler steps of U (rows in face order = the rows of S) by one sparse Cholesky
// factorization.
void diffuse_direct(const FaceSystem& S, const Eigen::VectorXd& area, int steps, Eigen::MatrixX3d& U,
                    const Progress& progress) {
  const int nf = S.n;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(4 * static_cast<size_t>(nf));
  for (int i = 0; i < nf; ++i) {
    trip.emplace_back(i, i, S.diag[i]);
    for (int k = 0; k < 3; ++k)
      if (S.nb[3 * i + k] >= 0) trip.emplace_back(i, S.nb[3 * i + k], -S.w[3 * i + k]);
  }
  Eigen::SparseMatrix<double> K(nf, nf);
  K.setFromTriplets(trip.begin(), trip.end());
#ifdef LQ_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
#endif
  solver.compute(K);
  if (solver.info() != Eigen::Success)
    throw SolverError("normal diffusion: factorization of (M + t L) failed");
  const int total = 3 * steps;
  int done = 0;
  for (int s = 0; s < steps; ++s) {
    for (int k = 0; k < 3; ++k) {
      report(progress, static_cast<double>(done) / total, "diffusing normals");
      const Eigen::VectorXd rhs = area.cwiseProduct(U.col(k));
      U.col(k) = solver.solve(rhs);
      if (solver.info() != Eigen::Success) throw SolverError("normal diffusion: solve failed");
      ++done;
    }
  }
}

// The same by conjugate gradients, rows of S in `order` (row i is face order[i]), warm-started
// from N.
Eigen::MatrixX3d diffuse_cg(const FaceSystem& S, const Eigen::MatrixX3d& N, const Eigen::VectorXd& area,
                            const std::vector<int>& order, int steps, int threads,
                            const Progress& progress) {
  const int nf = S.n;
  Eigen::MatrixX3d U = N;
  std::vector<double> x(3 * static_cast<size_t>(nf)), b(3 * static_cast<size_t>(nf));
  for (int i = 0; i < nf; ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = N(order[i], c);  // warm start: the input
  for (int s = 0; s < steps; ++s) {
    report(progress, static_cast<double>(s) / steps, "diffusing normals");
    for (int i = 0; i < nf; ++i)
      for (int c = 0; c < 3; ++c) b[3 * i + c] = area[order[i]] * x[3 * i + c];
    block_pcg(S, b, x, std::max(1, threads));
  }
  for (int i = 0; i < nf; ++i)
    for (int c = 0; c < 3; ++c) U(order[i], c) = x[3 * i + c];
  return U;
}

}  // namespace

Eigen::MatrixX3d diffuse_face_field(const TriMesh& mesh, const Eigen::MatrixX3d& N,
                                    const Eigen::VectorXd& area, const Eigen::VectorXd& sigma,
                                    int steps, bool direct, int threads,
                                    const Progress& progress) {
  const int nf = static_cast<int>(mesh.n_faces());
  report(progress, 0.0, direct ? "factorizing" : "assembling");
  const std::vector<Eigen::Vector3d> bary = face_barycenters(mesh);
  // Rows in Morton order (row i is face order[i]).
  const std::vector<int> order = direct ? std::vector<int>() : morton_order(bary);
  std::vector<int> row_of(nf);
  for (int i = 0; i < nf; ++i) row_of[i] = direct ? i : -1;
  if (!direct)
    for (int i = 0; i < nf; ++i) row_of[order[i]] = i;
  const FaceSystem S = face_system(mesh, area, sigma, steps, bary, row_of);
  Eigen::MatrixX3d U = N;
  if (direct)
    diffuse_direct(S, area, steps, U, progress);
  else
    U = diffuse_cg(S, N, area, order, steps, threads, progress);
  report(progress, 1.0, "diffusing normals");
  return U;
}

}  // namespace lq::detail
