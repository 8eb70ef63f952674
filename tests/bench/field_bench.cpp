// Figures for the report (issue 3): singularity counts at sigma = 0 and sigma = s/2 for
// s = 1%, 2%, 5% of the bounding-box diagonal on the shared meshes, with times of both solvers.
// A benchmark, not a test (it takes minutes): build/tests/bench_field. Environment:
// LQ_FIELD_BENCH_MESHES=a.off,b.obj restricts the meshes; LQ_FIELD_BENCH_SOLVERS=smoothest
// restricts the solvers; LQ_FIELD_BENCH_SCALES=0,0.01 the scales; LQ_FIELD_BENCH_DIFFUSION=1 uses
// the diffusion filter instead of the geodesic Gaussian (LQ_FIELD_BENCH_DIFFUSION_ABOVE=30000: for
// meshes with more faces than that). Meshes are read with the project's reader (non-manifold
// repair on, as lq-normals --repair-non-manifold).
#include <chrono>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>


#include "lq/field/compute_cross_field.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/formats/read_mesh.h"
#include "test_meshes.h"

namespace lq {
namespace {

std::vector<std::string> split(const char* s, const std::vector<std::string>& fallback) {
  if (!s || !*s) return fallback;
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

int run_bench() {
  int failures = 0;
  const auto meshes = split(std::getenv("LQ_FIELD_BENCH_MESHES"),
                            {"bumpy_small_2k.off", "cad_block_1146164.off", "bunny_closed_6k.obj",
                             "fandisk.off", "camelhead_boundary.off", "rocker_arm.obj",
                             "fertility_genus4.off", "input_wheel_boltdisk.off",
                             "dragon_statue_clean_25k.off", "stanford_bunny_raw_scan.obj",
                             "stanford_dragon_50k.obj", "lionstatue_scan.obj",
                             "lucy_statuette_100k.ply", "igea_scan_268k.ply"});
  const auto solvers = split(std::getenv("LQ_FIELD_BENCH_SOLVERS"), {"smoothest", "miq"});
  const auto scales = split(std::getenv("LQ_FIELD_BENCH_SCALES"), {"0", "0.01", "0.02", "0.05"});
  // Diffusion filter for meshes with more faces than this (the Gaussian's balls get expensive).
  const char* above = std::getenv("LQ_FIELD_BENCH_DIFFUSION_ABOVE");
  const long diffusion_above = above ? std::atol(above) : (std::getenv("LQ_FIELD_BENCH_DIFFUSION") ? 0 : 1L << 40);
  std::printf("| mesh | F | chi | s/diag | sigma | normals s | solver | singularities (+1/-1/other) | index sum | eff chi | solve s | total s |\n");
  for (const std::string& name : meshes) {
    formats::ReadOptions ro;
    ro.repair_non_manifold = true;
    std::unique_ptr<formats::InputMesh> in;
    try {
      in = std::make_unique<formats::InputMesh>(formats::read_mesh(test::shared_data(name), ro));
    } catch (const std::exception& e) {
      std::printf("| %s | unreadable: %s |\n", name.c_str(), e.what());
      continue;
    }
    const TriMesh& mesh = in->mesh;
    const double diag = bounding_box_diagonal(mesh);
    for (const std::string& sc : scales) {
      const double s = std::stod(sc) * diag, sigma = s / 2;
      const auto t0 = std::chrono::steady_clock::now();
      Eigen::MatrixX3d N;
      if (sigma == 0) {
        N = face_normals(mesh);
        for (int f = 0; f < N.rows(); ++f)
          if (N.row(f).squaredNorm() == 0) N.row(f) << 0, 0, 1;  // degenerate faces
      } else {
        NormalFilterOptions o;
        o.sigma = sigma;
        o.threads = 2;
        if (static_cast<long>(mesh.n_faces()) > diffusion_above) o.method = NormalFilterOptions::Method::Diffusion;
        N = filter_normals(mesh, o);
      }
      const double t_normals = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const std::string& solver : solvers) {
        FieldOptions fo;
        fo.solver = solver == "miq" ? FieldSolver::Miq : FieldSolver::Smoothest;
        fo.sigma = sigma;
        FieldStats st;
        try {
          compute_cross_field(mesh, N, fo, {}, &st);
        } catch (const std::exception& e) {
          std::printf("| %s | %zu | | %s | | | %s | error: %s |\n", name.c_str(), mesh.n_faces(),
                      sc.c_str(), solver.c_str(), e.what());
          continue;
        }
        const int plus = st.singularities_by_quarters[1], minus = st.singularities_by_quarters[-1];
        std::printf("| %s | %d | %d | %s | %.4g | %.2f | %s | %d (%d/%d/%d) | %.2f | %.2f | %.2f | %.2f |\n",
                    name.c_str(), st.faces, st.euler_characteristic, sc.c_str(), sigma, t_normals,
                    solver.c_str(), st.singularities, plus, minus, st.singularities - plus - minus,
                    st.index_sum_quarters / 4.0, st.effective_euler_characteristic,
                    st.seconds_solve, st.seconds);
        std::fflush(stdout);
        if (sigma == 0 && st.index_sum_quarters != 4 * st.euler_characteristic) {
          std::printf("  CHECK FAILED: %s %s index sum != chi at sigma 0\n", name.c_str(), solver.c_str());
          ++failures;
        }
      }
    }
  }
  return failures;
}

}  // namespace
}  // namespace lq

int main() { return lq::run_bench() == 0 ? 0 : 1; }
