// Benchmark of the lq-normals core (libcommon/src/normals), built by CMake like the product (the
// same lq_normals library, CHOLMOD included): times filter_normals on one mesh, for each method
// and each scale s (a fraction of the bounding-box diagonal, σ = s/2), and prints the angles
// between the methods. A benchmark, not a test; scripts/bench-normals runs it (and subdivides
// the mesh first with bench_subdivide).
//
// usage: bench_normals MESH [--threads T] [--scales "0.01 0.03"] [--steps K]
//                      [--methods "gaussian diffusion exact"] [--cluster-radius C]
//                      [--diffusion-solver iterative|direct]
//   "exact" runs the Gaussian with one geodesic ball per face too and prints the angles between
//   it and the clustered one; --cluster-radius sets NormalFilterOptions::cluster_radius.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lq/formats/read_mesh.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"

namespace lq {
namespace {

struct BenchArgs {
  std::string mesh;
  std::vector<double> scales{0.01, 0.03};
  std::string methods = "gaussian diffusion";
  NormalFilterOptions options;  // threads, steps, cluster radius and solver as given
};

BenchArgs parse_args(int argc, char** argv) {
  BenchArgs a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const bool has_value = i + 1 < argc;
    if (flag == "--threads" && has_value) {
      a.options.threads = std::atoi(argv[++i]);
    } else if (flag == "--steps" && has_value) {
      a.options.diffusion_steps = std::atoi(argv[++i]);
    } else if (flag == "--cluster-radius" && has_value) {
      a.options.cluster_radius = std::atof(argv[++i]);
    } else if (flag == "--methods" && has_value) {
      a.methods = argv[++i];
    } else if (flag == "--diffusion-solver" && has_value) {
      const std::string s = argv[++i];
      if (s != "iterative" && s != "direct") throw std::runtime_error("--diffusion-solver: iterative or direct");
      a.options.diffusion_solver =
          s == "direct" ? NormalFilterOptions::Solver::Direct : NormalFilterOptions::Solver::Iterative;
    } else if (flag == "--scales" && has_value) {
      a.scales.clear();
      std::istringstream ss(argv[++i]);
      for (double s; ss >> s;) a.scales.push_back(s);
    } else if (flag.rfind("--", 0) != 0 && a.mesh.empty()) {
      a.mesh = flag;
    } else {
      throw std::runtime_error("unknown or incomplete argument " + flag);
    }
  }
  if (a.mesh.empty()) throw std::runtime_error("no mesh given");
  return a;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

double cpu_seconds_since(std::clock_t c0) { return double(std::clock() - c0) / CLOCKS_PER_SEC; }

// Prints each phase of the diffusion (assembling, factorizing, diffusing) once, with its start time.
Progress phase_printer() {
  auto last = std::make_shared<std::string>();
  const auto t0 = std::chrono::steady_clock::now();
  return [last, t0](double x, const std::string& phase) {
    if (phase != *last)
      std::fprintf(stderr, "  [%s at %.2f, %.2f s]\n", phase.c_str(), x,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    *last = phase;
    return true;
  };
}

void run_scale(const TriMesh& mesh, const BenchArgs& args, double frac, double diag) {
  const bool run_g = args.methods.find("gaussian") != std::string::npos;
  const bool run_d = args.methods.find("diffusion") != std::string::npos;
  const bool run_e = args.methods.find("exact") != std::string::npos;
  NormalFilterOptions o = args.options;
  o.sigma = frac * diag / 2;
  o.method = NormalFilterOptions::Method::Gaussian;
  NormalFilterStats g;
  Eigen::MatrixX3d g_normals;
  if (run_g || run_e) {
    const std::clock_t c0 = std::clock();
    g_normals = filter_normals(mesh, o, {}, &g);
    std::printf("gaussian  s=%.0f%% sigma=%.4g: %.2f s wall (%.2f s cpu), %.0f faces/s, threads %d, "
                "mean ball %.0f faces, flipped %d, angle n-n^ mean %.2f max %.1f deg, peak RSS %.0f MB\n",
                100 * frac, o.sigma, g.seconds, cpu_seconds_since(c0), mesh.n_faces() / g.seconds, g.threads,
                g.mean_ball_faces, g.flipped_faces, g.mean_angle_deg, g.max_angle_deg, peak_rss_mb());
    std::printf("  cluster radius %.2f of r, %.1f faces per chart\n", o.cluster_radius, g.mean_cluster_faces);
    std::fflush(stdout);
  }
  if (run_e) {
    NormalFilterOptions e = o;
    e.cluster_radius = 0;
    NormalFilterStats x;
    const Eigen::MatrixX3d x_normals = filter_normals(mesh, e, {}, &x);
    const Eigen::Vector3d st = normal_angle_stats_deg(x_normals, g_normals);
    std::printf("exact     s=%.0f%%: %.2f s wall, ratio exact/clustered %.2f; angle exact-clustered "
                "mean %.4f, 95%% %.4f, max %.2f deg; flipped %d vs %d; mean ball %.0f faces\n",
                100 * frac, x.seconds, x.seconds / g.seconds, st[0], st[2], st[1], x.flipped_faces, g.flipped_faces,
                x.mean_ball_faces);
    std::fflush(stdout);
  }
  if (!run_d) return;
  o.method = NormalFilterOptions::Method::Diffusion;
  const std::clock_t c0 = std::clock();
  NormalFilterStats d;
  const Eigen::MatrixX3d d_normals = filter_normals(mesh, o, phase_printer(), &d);
  std::printf("diffusion s=%.0f%% sigma=%.4g steps=%d solver=%s: %.2f s wall (%.2f s cpu), %.0f faces/s, "
              "flipped %d, angle n-n^ mean %.2f max %.1f deg, peak RSS %.0f MB\n",
              100 * frac, o.sigma, o.diffusion_steps,
              o.diffusion_solver == NormalFilterOptions::Solver::Direct ? "direct" : "iterative", d.seconds,
              cpu_seconds_since(c0), mesh.n_faces() / d.seconds, d.flipped_faces, d.mean_angle_deg,
              d.max_angle_deg, peak_rss_mb());
  if (run_g) {
    const Eigen::Vector3d st = normal_angle_stats_deg(g_normals, d_normals);
    std::printf("gaussian vs diffusion s=%.0f%%: mean %.3f deg, 95%% %.3f deg, max %.2f deg\n", 100 * frac, st[0],
                st[2], st[1]);
  }
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  const BenchArgs args = parse_args(argc, argv);
  formats::ReadOptions read;
  read.repair_non_manifold = true;  // a benchmark of the filter, not of the input policy
  const formats::InputMesh in = formats::read_mesh(args.mesh, read);
  const double diag = bounding_box_diagonal(in.mesh);
  std::printf("mesh %s: %zu faces, %zu vertices, diagonal %.4g, mean edge %.4g\n", args.mesh.c_str(),
              in.mesh.n_faces(), in.mesh.n_vertices(), diag, mean_edge_length(in.mesh));
  for (double frac : args.scales) run_scale(in.mesh, args, frac, diag);
  return 0;
}

}  // namespace
}  // namespace lq

int main(int argc, char** argv) {
  try {
    return lq::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_normals: %s\n", e.what());
    return 1;
  }
}
