// The floor of scripts/bench-e2e (issue 15): the least any quad mesher built on one sparse solve
// must pay on a mesh, measured on this machine in the same run as the tools it is compared with.
// It reads the mesh (the project's reader, as lq-normals does), assembles the 2V x 2V
// cotangent-Laplacian system (the Laplacian once per parameter coordinate, one vertex pinned per
// coordinate, i.e. the pattern of a parametrization solve), and does one CHOLMOD factorization
// (symbolic + numeric) and one solve.
//
// usage: bench_floor MESH   prints one JSON object: seconds_read, seconds_assemble,
//                           seconds_factor, seconds_solve, seconds, vertices, faces, unknowns,
//                           and the processor time of the floor's parts (cpu_read, cpu_factor_solve).
// A benchmark, not a test. Exit 1 on an unreadable mesh or a failed factorization.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include "lq/formats/read_mesh.h"
#include "lq/solver/sparse_cholesky.h"

namespace lq {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// Processor time of the process (all threads), steadier than wall time on a loaded machine.
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Cotangent weight of the angle at corner c of the triangle (a, b, c), clamped at zero-area faces.
double cotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = a - c, v = b - c;
  const double cross = u.cross(v).norm();
  return cross > 1e-300 ? u.dot(v) / cross : 0.0;
}

// L (V x V) with both coordinates stacked into a 2V x 2V block diagonal, vertex 0 of each
// coordinate pinned (its row and column replaced by the identity), plus the diagonal shift that
// keeps a mesh of several components definite.
Eigen::SparseMatrix<double> parametrization_system(const TriMesh& mesh) {
  const int nv = static_cast<int>(mesh.n_vertices());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(mesh.n_faces() * 9 * 2 + 2 * nv);
  for (auto fh : mesh.faces()) {
    int idx[3];
    Eigen::Vector3d p[3];
    int k = 0;
    for (auto vh : mesh.fv_range(fh)) {
      idx[k] = vh.idx();
      p[k] = to_eigen(mesh.point(vh));
      ++k;
    }
    for (int c = 0; c < 3; ++c) {
      const int i = idx[(c + 1) % 3], j = idx[(c + 2) % 3];
      const double w = 0.5 * std::max(0.0, cotangent(p[(c + 1) % 3], p[(c + 2) % 3], p[c])) + 1e-12;
      for (int d = 0; d < 2; ++d) {
        const int o = d * nv;
        t.emplace_back(o + i, o + j, -w);
        t.emplace_back(o + j, o + i, -w);
        t.emplace_back(o + i, o + i, w);
        t.emplace_back(o + j, o + j, w);
      }
    }
  }
  for (int i = 0; i < 2 * nv; ++i) t.emplace_back(i, i, 1e-8);
  Eigen::SparseMatrix<double> A(2 * nv, 2 * nv);
  A.setFromTriplets(t.begin(), t.end());
  for (int d = 0; d < 2; ++d) {  // pin vertex 0 of each coordinate
    const int pin = d * nv;
    for (int col = 0; col < A.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        if (it.row() == pin || it.col() == pin) it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
  }
  A.makeCompressed();
  return A;
}

int run(const char* path) {
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  formats::InputMesh in = formats::read_mesh(path, formats::ReadOptions{});
  const double t_read = since(t0), c_read = cpu_now() - c0;
  const auto t1 = Clock::now();
  const Eigen::SparseMatrix<double> A = parametrization_system(in.mesh);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const double t_assemble = since(t1);
  const auto t2 = Clock::now();
  const double c2 = cpu_now();
  SparseCholesky chol(SparseCholesky::Backend::Cholmod);
  if (!chol.factorize(A)) {
    std::fprintf(stderr, "bench_floor: %s: the system is not positive definite\n", path);
    return 1;
  }
  const double t_factor = since(t2);
  const auto t3 = Clock::now();
  const Eigen::VectorXd x = chol.solve(b);
  const double t_solve = since(t3), c_factor_solve = cpu_now() - c2;
  if (!x.allFinite()) {
    std::fprintf(stderr, "bench_floor: %s: the solve is not finite\n", path);
    return 1;
  }
  std::printf(
      "{\"vertices\": %zu, \"faces\": %zu, \"unknowns\": %ld, \"backend\": \"%s\", "
      "\"seconds_read\": %.4f, \"seconds_assemble\": %.4f, \"seconds_factor\": %.4f, "
      "\"seconds_solve\": %.4f, \"seconds\": %.4f, \"cpu_read\": %.4f, \"cpu_factor_solve\": %.4f}\n",
      in.mesh.n_vertices(), in.mesh.n_faces(), static_cast<long>(A.rows()),
      chol.backend() == SparseCholesky::Backend::Cholmod ? "cholmod" : "eigen", t_read, t_assemble,
      t_factor, t_solve, since(t0), c_read, c_factor_solve);
  return 0;
}

}  // namespace
}  // namespace lq

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_floor MESH\n");
    return 2;
  }
  try {
    return lq::run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_floor: %s: %s\n", argv[1], e.what());
    return 1;
  }
}
