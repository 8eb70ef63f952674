#include "lq/param/compute_parametrization.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>
#include <string>

#include "lq/mesh/face_geometry.h"
#include "lq/param/cone_separation.h"
#include "lq/param/cut_graph.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/orientation_energy.h"
#include "lq/param/projected_cross.h"
#include "lq/param/rounding_folds.h"
#include "lq/param/seamless_constraints.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

void check_rows(const char* what, Eigen::Index rows, Eigen::Index cols, size_t want_rows,
                Eigen::Index want_cols) {
  if (rows != Eigen::Index(want_rows) || cols != want_cols)
    throw InputError(std::string("cross field: ") + what + " is " + std::to_string(rows) + " by " +
                     std::to_string(cols) + ", expected " + std::to_string(want_rows) + " by " +
                     std::to_string(want_cols) + " (a field of another mesh?)");
}

void validate(const TriMesh& mesh, const CrossField& field, const ParamOptions& o) {
  if (mesh.n_faces() == 0) throw InputError("parametrization: the mesh has no faces");
  if (!(o.edge_length > 0) || !std::isfinite(o.edge_length))
    throw InputError("parametrization: target edge length s = " + fmt(o.edge_length) +
                     " must be a positive finite number (model units)");
  const size_t nf = mesh.n_faces();
  check_rows("normals", field.normals.rows(), field.normals.cols(), nf, 3);
  check_rows("reference", field.reference.rows(), field.reference.cols(), nf, 3);
  check_rows("theta", field.theta.rows(), 1, nf, 1);
  if (field.period_jump.size() != mesh.n_edges())
    throw InputError("cross field: " + std::to_string(field.period_jump.size()) +
                     " period jumps for a mesh of " + std::to_string(mesh.n_edges()) +
                     " edges (a field of another mesh?)");
  if (!field.normals.allFinite() || !field.reference.allFinite() || !field.theta.allFinite())
    throw InputError("cross field: normals, reference or theta contain NaN or infinity");
  for (const Singularity& s : field.singularities)
    if (s.vertex < 0 || size_t(s.vertex) >= mesh.n_vertices())
      throw InputError("cross field: singularity at vertex " + std::to_string(s.vertex) +
                       " of a mesh of " + std::to_string(mesh.n_vertices()) + " vertices");
  if (o.sizing.size() != 0) {
    if (size_t(o.sizing.size()) != nf)
      throw InputError("parametrization: sizing field has " + std::to_string(o.sizing.size()) +
                       " values for " + std::to_string(nf) + " faces");
    for (Eigen::Index i = 0; i < o.sizing.size(); ++i)
      if (!(o.sizing[i] > 0) || !std::isfinite(o.sizing[i]))
        throw InputError("parametrization: sizing S(" + std::to_string(i) + ") = " +
                         fmt(o.sizing[i]) + " must be positive and finite");
  }
  if (o.stiffening_iterations < 0)
    throw InputError("parametrization: stiffening iterations must be >= 0");
  if (!(o.min_cosine > 0) || o.min_cosine > 1)
    throw InputError("parametrization: min_cosine must be in (0,1]");
}

//! Twice the signed (u,v) area of face f.
double uv_area(const Eigen::MatrixXd& uv, Eigen::Index f) {
  return (uv(f, 2) - uv(f, 0)) * (uv(f, 5) - uv(f, 1)) - (uv(f, 4) - uv(f, 0)) * (uv(f, 3) - uv(f, 1));
}

//! Faces whose (u,v) area is below this (grid units², a quad has 1) are collapsed, not flipped:
//! greedy rounding collapses triangles near singularities, and the sign of their area is noise.
constexpr double kDegenerateArea = 1e-10;

//! Greatest violation of the integer-grid-map conditions, measured on x itself.
double grid_residual(const SeamlessConstraints& sc, const Eigen::VectorXd& x, int copies) {
  double r = 0;
  auto frac = [](double v) { return std::abs(v - std::round(v)); };
  for (size_t t = 0; t < sc.chains.size(); ++t) {
    const Eigen::Vector2d tr = x.segment<2>(2 * copies + 2 * t);
    r = std::max({r, frac(tr[0]), frac(tr[1])});
    for (const auto& [A, B] : sc.chains[t].copies) {
      const Eigen::Vector2d gb = x.segment<2>(2 * B), ga = x.segment<2>(2 * A);
      r = std::max(r, (gb - rotate_quarters(ga, sc.chains[t].rotation) - tr).cwiseAbs().maxCoeff());
    }
  }
  for (int k : sc.integer_coordinates) r = std::max(r, frac(x[k]));
  return r;
}

//! The figures of a run that show a broken map, as sentences. The thresholds are properties of
//! any map, not of a mesh: the relative energy of the map that collapses everything is 1.
std::vector<std::string> param_warnings(const ParamStats& st, Eigen::Index faces) {
  std::vector<std::string> w;
  if (st.flipped_other > 0.01 * double(faces))
    w.push_back(std::to_string(st.flipped_other) + " unintended fold-overs (" +
                fmt(100.0 * st.flipped_other / double(faces)) +
                "% of the faces, more than 1%): expect non-quad faces or a wrong genus");
  const double ideal = st.relative_energy > 0 ? st.energy / st.relative_energy : 0;
  const double relaxed_relative = ideal > 0 ? st.relaxed_energy / ideal : 0;
  if (st.relative_energy >= 1 || (st.relative_energy > 0.1 && st.relative_energy > 10 * relaxed_relative))
    w.push_back("the rounded map's relative energy " + fmt(st.relative_energy) +
                " is far above the relaxed map's " + fmt(relaxed_relative) +
                ": the integer constraints distort it badly");
  if (st.pinned_variables > 0)
    w.push_back(std::to_string(st.pinned_variables) +
                " (u,v) variables have no energy and were set to 0 (vertices that no face with "
                "an area reaches?): spikes in the map");
  if (st.cones_on_one_point > 0)
    w.push_back(std::to_string(st.cones_on_one_point) +
                " pairs of nearby singular vertices share an integer point: the map folds there");
  return w;
}

}  // namespace

Parametrization compute_parametrization(const TriMesh& mesh, const CrossField& field,
                                        const ParamOptions& options, const Progress& progress,
                                        ParamStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  validate(mesh, field, options);
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  Eigen::VectorXd S = options.sizing.size() ? options.sizing
                                            : Eigen::VectorXd::Constant(nf, options.edge_length);
  const double diagonal = bounding_box_diagonal(mesh);
  if (diagonal < S.minCoeff())
    throw InputError("parametrization: target edge length " + fmt(S.minCoeff()) +
                     " exceeds the bounding-box diagonal " + fmt(diagonal) +
                     " of the mesh: the whole mesh would be a fraction of one quad");

  std::vector<char> singular(mesh.n_vertices(), 0);
  for (const Singularity& s : field.singularities) singular[s.vertex] = s.quarters != 0 ? 1 : 0;
  std::vector<int> features;
  for (const auto& [a, b] : options.feature_edges) {
    const int n = int(mesh.n_vertices());
    HalfedgeHandle h;
    if (a >= 0 && b >= 0 && a < n && b < n) h = mesh.find_halfedge(VertexHandle(a), VertexHandle(b));
    if (!h.is_valid())
      throw InputError("parametrization: feature edge (" + std::to_string(a) + "," +
                       std::to_string(b) + ") is not an edge of the mesh");
    features.push_back(mesh.edge_handle(h).idx());
  }

  report(progress, 0.0, "param: cut graph");
  const CutGraph graph = cut_graph(mesh, singular, field.period_jump);
  const CutMesh cut = cut_mesh(mesh, graph.cut);
  const ProjectedCross cross = project_cross(mesh, field, graph.face_rotation, options.min_cosine);
  report(progress, 0.1, "param: constraints");
  const SeamlessConstraints sc =
      seamless_constraints(mesh, graph, cut, cross, singular, features, options.align_boundary);
  const std::vector<std::pair<int, int>> cone_pairs = nearby_cone_copies(mesh, cut, singular, S);
  MixedIntegerOptions solver = options.solver;
  if (options.separate_cones && !solver.check.active()) solver.check = cone_separation_check(cone_pairs);

  Eigen::VectorXd weight = Eigen::VectorXd::Ones(nf);
  Eigen::MatrixXd uv(nf, 6), best_uv;
  MixedIntegerResult res, best_res;
  Eigen::MatrixXd J, best_J;
  double seconds_solve = 0, relaxed_energy = 0, best_relaxed = 0;
  std::vector<char> mesh_degenerate;  // zero-area faces: no orientation to flip
  int best_other = -1, rounds_done = 0;
  const int rounds = options.stiffening_iterations + 1;
  for (int round = 0; round < rounds; ++round) {
    const double f0 = 0.15 + 0.8 * round / rounds, f1 = 0.15 + 0.8 * (round + 1) / rounds;
    report(progress, f0, "param: solve");
    const OrientationEnergy E = orientation_energy(mesh, cut, cross, S, weight, sc.n_variables);
    mesh_degenerate = E.degenerate;
    if (options.fold_aware_rounding && !options.solver.folds.active())
      solver.folds = unintended_fold_check(cut, cross, E.degenerate, options.fold_rings);
    MixedIntegerProblem problem;
    // E = ‖Ax − b‖² = xᵀ(AᵀA)x − 2(Aᵀb)ᵀx + const = ½xᵀHx − gᵀx + const.
    problem.H = 2.0 * Eigen::SparseMatrix<double>(E.A.transpose() * E.A);
    problem.g = 2.0 * (E.A.transpose() * E.b);
    problem.C = sc.C;
    problem.d = sc.d;
    problem.integer_variables = sc.integer_variables;
    const Progress sub = [&](double f, const std::string& phase) {
      return progress ? progress(f0 + (f1 - f0) * f, phase) : true;
    };
    const auto ts = std::chrono::steady_clock::now();
    res = solve_mixed_integer(problem, solver, sub);
    seconds_solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    // The solver's energy omits the constant bᵀb of ‖Ax − b‖².
    relaxed_energy = res.relaxed_energy + E.b.squaredNorm();
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) uv.block<1, 2>(f, 2 * k) = res.x.segment<2>(2 * cut.corner_copy[3 * f + k]).transpose();
    if (!uv.allFinite()) throw SolverError("parametrization: the mixed-integer solve gave non-finite (u,v)");
    J = frame_jacobians(mesh, cross, S, uv);
    // Stiffening targets the fold-overs nobody asked for: keep the round with the fewest, stop
    // when there are none left.
    int other = 0;
    for (Eigen::Index f = 0; f < nf; ++f)
      other += !cross.reversed[f] && !mesh_degenerate[f] && uv_area(uv, f) < -kDegenerateArea;
    rounds_done = round;
    if (best_other < 0 || other < best_other) {
      best_other = other;
      best_uv = uv;
      best_res = res;
      best_J = J;
      best_relaxed = relaxed_energy;
    }
    if (round + 1 == rounds || other == 0) break;
    // Bommes 2009 §5 (local stiffening): faces whose distortion δ_f = ‖J_f − Id‖_F stands out from
    // their neighbours' (the discrete Laplacian of δ) get heavier.
    Eigen::VectorXd delta(nf);
    for (Eigen::Index f = 0; f < nf; ++f) delta[f] = (J.row(f) - Eigen::RowVector4d(1, 0, 0, 1)).norm();
    for (auto f : mesh.faces()) {
      double lap = 0;
      for (auto g : mesh.ff_range(f)) lap += delta[f.idx()] - delta[g.idx()];
      weight[f.idx()] += std::min(options.stiffening_c * std::abs(lap), options.stiffening_max);
    }
  }
  uv = best_uv;
  res = best_res;
  J = best_J;
  relaxed_energy = best_relaxed;
  RepairStats repair_stats;
  if (options.repair) {
    report(progress, 0.95, "param: injectivity repair");
    RepairOptions ro = options.repair_options;
    const double before = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    if (options.repair_time_fraction > 0)
      ro.max_seconds = std::max(options.repair_min_seconds, options.repair_time_fraction * before);
    std::vector<int> fixed = sc.integer_variables;
    fixed.insert(fixed.end(), sc.integer_coordinates.begin(), sc.integer_coordinates.end());
    for (Eigen::Index i = 2 * cut.copies(); i < sc.n_variables; ++i) fixed.push_back(int(i));
    res.x = repair_injectivity(mesh, cut, cross, S, sc.C, sc.d, fixed, res.x, ro, &repair_stats);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) uv.block<1, 2>(f, 2 * k) = res.x.segment<2>(2 * cut.corner_copy[3 * f + k]).transpose();
    J = frame_jacobians(mesh, cross, S, uv);
  }

  Parametrization p;
  p.corner_uv = uv;
  p.seam = graph.cut;
  p.flipped.assign(nf, 0);
  ParamStats st;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double area = uv_area(uv, f);
    if (std::abs(area) <= kDegenerateArea || mesh_degenerate[f]) {
      ++st.degenerate;
    } else if (area < -kDegenerateArea) {
      p.flipped[f] = 1;
      ++st.flipped;
      ++(cross.reversed[f] ? st.flipped_intended : st.flipped_other);
    }
    if (cross.reversed[f]) ++st.reversed_crosses;
    const double ideal = cross.projected_area[f] / (S[f] * S[f]);
    st.energy += ideal * (J.row(f) - Eigen::RowVector4d(1, 0, 0, 1)).squaredNorm();
    st.relative_energy += 2 * ideal;
  }
  st.relative_energy = st.relative_energy > 0 ? st.energy / st.relative_energy : 0;
  Eigen::VectorXd us(3 * nf), vs(3 * nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      us[3 * f + k] = uv(f, 2 * k);
      vs[3 * f + k] = uv(f, 2 * k + 1);
    }
  st.uv_extent = std::max(us.maxCoeff() - us.minCoeff(), vs.maxCoeff() - vs.minCoeff());
  if (!(st.uv_extent >= 1))
    throw InputError("parametrization: target edge length " + fmt(options.edge_length) +
                     " is too large for this mesh: the parametrization spans " +
                     fmt(st.uv_extent) + " grid units, less than one quad");

  st.vertex_copies = cut.copies();
  for (auto e : mesh.edges())
    if (graph.cut[e.idx()]) {
      ++st.cut_edges;
      if (!mesh.is_boundary(e)) ++st.seam_edges;
    }
  st.seam_chains = int(sc.chains.size());
  st.singularities = int(std::count(singular.begin(), singular.end(), 1));
  st.integer_variables = int(sc.integer_variables.size());
  st.constraints = int(sc.C.rows());
  st.rounding_steps = res.rounding_steps;
  st.full_solves = res.full_solves;
  st.max_constraint_residual = std::max({res.max_constraint_residual, repair_stats.max_constraint_residual,
                                         grid_residual(sc, res.x, cut.copies())});
  st.repair = repair_stats;
  st.stiffening_done = rounds_done;
  st.pinned_variables = res.zero_energy_variables;
  st.degenerate_faces = int(std::count(mesh_degenerate.begin(), mesh_degenerate.end(), 1));
  st.nearby_cone_pairs = int(cone_pairs.size());
  st.cones_on_one_point = cones_on_one_point(cone_pairs, res.x);
  st.cone_rejections = res.check_rejections;
  st.cones_kept_apart = res.apart_fixed;
  st.fold_rejections = res.fold_rejections;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st.seconds_solve = seconds_solve;
  st.seconds_setup = st.seconds - seconds_solve;
  st.relaxed_energy = relaxed_energy;
  st.warnings = param_warnings(st, nf);
  report(progress, 1.0, "param: done");
  if (stats) *stats = st;
  return p;
}

}  // namespace lq
