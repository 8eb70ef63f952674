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
#include "lq/param/handle_loops.h"
#include "lq/param/handle_period_check.h"
#include "lq/param/intended_folds.h"
#include "lq/param/map_validity.h"
#include "lq/param/orientation_energy.h"
#include "lq/param/projected_cross.h"
#include "lq/param/rounding_folds.h"
#include "lq/param/seamless_constraints.h"
#include "lq/util/errors.h"
#include "repair_region.h"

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

//! Per-face target edge length S(f): the sizing field, or s everywhere.
Eigen::VectorXd target_lengths(const TriMesh& mesh, const ParamOptions& options) {
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  Eigen::VectorXd S = options.sizing.size() ? options.sizing
                                            : Eigen::VectorXd::Constant(nf, options.edge_length);
  const double diagonal = bounding_box_diagonal(mesh);
  if (diagonal < S.minCoeff())
    throw InputError("parametrization: target edge length " + fmt(S.minCoeff()) +
                     " exceeds the bounding-box diagonal " + fmt(diagonal) +
                     " of the mesh: the whole mesh would be a fraction of one quad");
  return S;
}

//! #V, 1 for the field's singular vertices (index ≠ 0).
std::vector<char> singular_vertices(const TriMesh& mesh, const CrossField& field) {
  std::vector<char> singular(mesh.n_vertices(), 0);
  for (const Singularity& s : field.singularities) singular[s.vertex] = s.quarters != 0 ? 1 : 0;
  return singular;
}

//! The mesh edges of the options' feature vertex pairs.
std::vector<int> feature_edge_indices(const TriMesh& mesh, const ParamOptions& options) {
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
  return features;
}

//! Per-corner (u,v) of the copies' values in x.
//! Everything the cut, the projection and the constraints give, shared by the later steps.
struct MapSetup {
  Eigen::VectorXd S;
  std::vector<char> singular;
  std::vector<int> quarters;  // #V, the field's index in quarter turns
  CutGraph graph;
  CutMesh cut;
  ProjectedCross cross;
  SeamlessConstraints sc;
  std::vector<std::pair<int, int>> cone_pairs;
  std::vector<DualLoop> loops;  // short handle loops, one around each handle first
  std::vector<LoopForm> loop_forms;
};

MapSetup set_up_map(const TriMesh& mesh, const CrossField& field, const ParamOptions& options,
                    const Progress& progress) {
  MapSetup m;
  m.S = target_lengths(mesh, options);
  m.singular = singular_vertices(mesh, field);
  m.quarters = vertex_quarters(mesh, field.singularities);
  const std::vector<int> features = feature_edge_indices(mesh, options);
  report(progress, 0.0, "param: cut graph");
  m.graph = cut_graph(mesh, m.singular, field.period_jump);
  m.cut = cut_mesh(mesh, m.graph.cut);
  m.cross = project_cross(mesh, field, m.graph.face_rotation, options.min_cosine);
  report(progress, 0.1, "param: constraints");
  m.sc = seamless_constraints(mesh, m.graph, m.cut, m.cross, m.singular, features, options.align_boundary);
  m.cone_pairs = nearby_cone_copies(mesh, m.cut, m.singular, m.S);
  if (options.keep_handle_periods || options.report_handle_loops) m.loops = short_handle_loops(mesh);
  for (const DualLoop& loop : m.loops) m.loop_forms.push_back(loop_form(mesh, loop, m.cut, m.sc));
  return m;
}

//! The rounded map of the round with the fewest unintended fold-overs.
struct RoundedMap {
  Eigen::MatrixXd uv, J;
  MixedIntegerResult res;
  double relaxed_energy = 0;
  std::vector<char> degenerate;  // zero-area faces: no orientation to flip
  int rounds_done = 0;
  double seconds_solve = 0;
  int branch_vertices = -1;  // of uv, once counted (map_validity.h)
};

//! Unintended fold-overs of a map: faces without a reversed cross and with area that it flips.
int unintended_folds(const Eigen::MatrixXd& uv, const ProjectedCross& cross, const std::vector<char>& degenerate) {
  int other = 0;
  for (Eigen::Index f = 0; f < uv.rows(); ++f)
    other += !cross.reversed[f] && !degenerate[f] && uv_area(uv, f) < -kDegenerateArea;
  return other;
}

//! Branch points of a map (map_validity.h).
VertexWindings windings_of(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options,
                           const Eigen::MatrixXd& uv, const std::vector<char>& degenerate) {
  return vertex_windings(mesh, uv, m.quarters, degenerate, options.align_boundary);
}

//! What the validity decisions minimise: the unintended fold-overs, plus the branch points if
//! the options count them as invalid.
int invalid_count(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options, RoundedMap& map,
                  const ProjectedCross& targets) {
  const int folds = unintended_folds(map.uv, targets, map.degenerate);
  if (!options.branch_points_invalid) return folds;
  if (map.branch_vertices < 0)
    map.branch_vertices = int(windings_of(mesh, m, options, map.uv, map.degenerate).branch.size());
  return folds + map.branch_vertices;
}

//! Bommes 2009 §5 (local stiffening): faces whose distortion δ_f = ‖J_f − Id‖_F stands out from
//! their neighbours' (the discrete Laplacian of δ) get heavier.
void stiffen(const TriMesh& mesh, const Eigen::MatrixXd& J, const ParamOptions& options, Eigen::VectorXd& weight) {
  Eigen::VectorXd delta(J.rows());
  for (Eigen::Index f = 0; f < J.rows(); ++f) delta[f] = (J.row(f) - Eigen::RowVector4d(1, 0, 0, 1)).norm();
  for (auto f : mesh.faces()) {
    double lap = 0;
    for (auto g : mesh.ff_range(f)) lap += delta[f.idx()] - delta[g.idx()];
    weight[f.idx()] += std::min(options.stiffening_c * std::abs(lap), options.stiffening_max);
  }
}

//! One mixed-integer solve of E_orient with face weights `weight`, its map in `out`.
void solve_round(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options, MixedIntegerOptions& solver,
                 const Eigen::VectorXd& weight, const Progress& sub, RoundedMap& out) {
  const OrientationEnergy E = orientation_energy(mesh, m.cut, m.cross, m.S, weight, m.sc.n_variables);
  out.degenerate = E.degenerate;
  if (options.fold_aware_rounding && !options.solver.folds.active())
    solver.folds = unintended_fold_check(m.cut, m.cross, E.degenerate, options.fold_rings);
  MixedIntegerProblem problem;
  // E = ‖Ax − b‖² = xᵀ(AᵀA)x − 2(Aᵀb)ᵀx + const = ½xᵀHx − gᵀx + const.
  problem.H = 2.0 * Eigen::SparseMatrix<double>(E.A.transpose() * E.A);
  problem.g = 2.0 * (E.A.transpose() * E.b);
  problem.C = m.sc.C;
  problem.d = m.sc.d;
  problem.integer_variables = m.sc.integer_variables;
  const auto ts = std::chrono::steady_clock::now();
  out.res = solve_mixed_integer(problem, solver, sub);
  out.seconds_solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
  // The solver's energy omits the constant bᵀb of ‖Ax − b‖².
  out.relaxed_energy = out.res.relaxed_energy + E.b.squaredNorm();
  out.uv = repair::corner_uv(m.cut, out.res.x);
  if (!out.uv.allFinite()) throw SolverError("parametrization: the mixed-integer solve gave non-finite (u,v)");
  out.J = frame_jacobians(mesh, m.cross, m.S, out.uv);
}

//! The mixed-integer solve, with stiffening rounds if asked. Stiffening targets the fold-overs
//! nobody asked for: keep the round with the fewest, stop when there are none left.
RoundedMap solve_with_stiffening(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options,
                                 const Progress& progress) {
  MixedIntegerOptions solver = options.solver;
  if (options.separate_cones && !solver.check.active()) solver.check = cone_separation_check(m.cone_pairs);
  if (options.keep_handle_periods) solver.check = combine_checks(solver.check, handle_period_check(m.loop_forms));
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(nf);
  RoundedMap now, best;
  int best_other = -1;
  const int rounds = options.stiffening_iterations + 1;
  for (int round = 0; round < rounds; ++round) {
    const double f0 = 0.15 + 0.8 * round / rounds, f1 = 0.15 + 0.8 * (round + 1) / rounds;
    report(progress, f0, "param: solve");
    const Progress sub = [&](double f, const std::string& phase) {
      return progress ? progress(f0 + (f1 - f0) * f, phase) : true;
    };
    solve_round(mesh, m, options, solver, weight, sub, now);
    now.branch_vertices = -1;
    const int other = invalid_count(mesh, m, options, now, m.cross);
    now.rounds_done = round;
    if (best_other < 0 || other < best_other) {
      best_other = other;
      best = now;
    }
    if (round + 1 == rounds || other == 0) break;
    stiffen(mesh, now.J, options, weight);
  }
  best.degenerate = now.degenerate;
  best.rounds_done = now.rounds_done;
  best.seconds_solve = now.seconds_solve;
  return best;
}

//! The injectivity repair of the rounded map with the integers fixed (repair_injectivity.h). With
//! branch points counted as invalid, a repair that leaves more unintended folds and branch points
//! together than the rounded map had is undone: untangling can turn a fold into a branch point.
//! `targets` are the crosses with the refused folds' reversals withdrawn (intended_folds.h).
RepairStats repair_map(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options, std::clock_t cpu0,
                       const Progress& progress, const ProjectedCross& targets, RoundedMap& map, bool& undone) {
  undone = false;
  const RoundedMap rounded = options.branch_points_invalid ? map : RoundedMap{};
  const int invalid_before = options.branch_points_invalid ? invalid_count(mesh, m, options, map, targets) : 0;
  RepairStats repair_stats;
  report(progress, 0.95, "param: injectivity repair");
  RepairOptions ro = options.repair_options;
  if (ro.reject_branch_points) ro.vertex_quarters = m.quarters;  // only the branch-point check reads them
  ro.boundary_aligned = options.align_boundary;
  const double before = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if (options.repair_time_fraction > 0)
    ro.max_seconds = std::max(options.repair_min_seconds, options.repair_time_fraction * before);
  std::vector<int> fixed = m.sc.integer_variables;
  fixed.insert(fixed.end(), m.sc.integer_coordinates.begin(), m.sc.integer_coordinates.end());
  for (Eigen::Index i = 2 * m.cut.copies(); i < m.sc.n_variables; ++i) fixed.push_back(int(i));
  map.res.x = repair_injectivity(mesh, m.cut, targets, m.S, m.sc.C, m.sc.d, fixed, map.res.x, ro, &repair_stats);
  map.uv = repair::corner_uv(m.cut, map.res.x);
  map.J = frame_jacobians(mesh, m.cross, m.S, map.uv);
  map.branch_vertices = -1;
  if (options.branch_points_invalid && repair_stats.accepted &&
      invalid_count(mesh, m, options, map, targets) > invalid_before) {
    const double seconds_solve = map.seconds_solve;
    map = rounded;
    map.seconds_solve = seconds_solve;
    undone = true;
    repair_stats.accepted = false;
    repair_stats.bad_after = repair_stats.bad_before;
    repair_stats.unintended_after = repair_stats.unintended_before;
    repair_stats.max_constraint_residual = 0;
  }
  return repair_stats;
}

//! The folds the map is asked to keep (targets: the crosses with the refused folds' reversals
//! withdrawn), and the repair that aimed at them.
struct FoldTargets {
  ProjectedCross targets;
  IntendedFolds folds;  // of the rounded map; the refused counts include those refused after the repair
  RepairStats repair;
  bool undone = false;
};

void add_refused(const IntendedFolds& more, IntendedFolds& all) {
  all.refused_folds += more.refused_folds;
  all.refused_faces += more.refused_faces;
  all.largest_refused_cells = std::max(all.largest_refused_cells, more.largest_refused_cells);
  for (size_t f = 0; f < more.refused.size(); ++f) all.refused[f] = all.refused[f] || more.refused[f];
}

//! Folds are judged on the rounded map and again on the repaired one: the untangling energy weighs
//! a face by its projected area, small where |nᵀn̂| is, so while it untangles the faces around a
//! small intended fold the repair can stretch that fold far beyond a cell. A fold refused after the
//! repair is withdrawn as well and the repair runs once more, from the repaired map, to unflip it.
//! (Restarting from the rounded map instead, where such a fold is still small, made the first
//! repair stall on the map where this was found: it is not done.)
FoldTargets repair_with_fold_targets(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options,
                                     std::clock_t cpu0, const Progress& progress, RoundedMap& map) {
  FoldTargets t;
  if (!options.refuse_large_folds) {
    t.targets = m.cross;
    if (options.repair) t.repair = repair_map(mesh, m, options, cpu0, progress, t.targets, map, t.undone);
    return t;
  }
  t.folds = classify_folds(mesh, m.cross, m.S, map.uv, map.degenerate);
  t.targets = withdraw_refused_reversals(m.cross, t.folds);
  if (!options.repair) return t;
  const Eigen::MatrixXd rounded_uv = map.uv;
  t.repair = repair_map(mesh, m, options, cpu0, progress, t.targets, map, t.undone);
  const IntendedFolds stretched = classify_folds(mesh, t.targets, m.S, map.uv, map.degenerate);
  if (stretched.refused_folds == 0) return t;
  add_refused(stretched, t.folds);
  t.targets = withdraw_refused_reversals(t.targets, stretched);
  bool undone = false;
  const RepairStats second = repair_map(mesh, m, options, cpu0, progress, t.targets, map, undone);
  RepairStats& r = t.repair;
  // Before: the rounded map against the final targets; after: the second pass.
  r.unintended_before = unintended_folds(rounded_uv, t.targets, map.degenerate);
  r.bad_before += stretched.refused_faces;
  r.bad_after = second.accepted ? second.bad_after : second.bad_before;
  r.unintended_after = second.unintended_after;
  r.rounds += second.rounds;
  r.outer_iterations += second.outer_iterations;
  r.newton_iterations += second.newton_iterations;
  r.region_vertices = std::max(r.region_vertices, second.region_vertices);
  r.parts += second.parts;
  r.parts_accepted += second.parts_accepted;
  r.parts_branch_rejected += second.parts_branch_rejected;
  if (second.accepted) r.epsilon = second.epsilon;
  r.max_constraint_residual = std::max(r.max_constraint_residual, second.max_constraint_residual);
  r.accepted = r.accepted || second.accepted;
  r.seconds += second.seconds;
  t.undone = t.undone || undone;
  return t;
}

//! The flipped flags of the map and its orientation and energy figures; a flip is intended where
//! `targets` (the crosses with the refused folds' reversals withdrawn) keep the reversal.
void orientation_figures(const MapSetup& m, const ProjectedCross& targets, const RoundedMap& map, Parametrization& p,
                         ParamStats& st) {
  const Eigen::Index nf = map.uv.rows();
  p.flipped.assign(nf, 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double area = uv_area(map.uv, f);
    if (std::abs(area) <= kDegenerateArea || map.degenerate[f]) {
      ++st.degenerate;
    } else if (area < -kDegenerateArea) {
      p.flipped[f] = 1;
      ++st.flipped;
      ++(targets.reversed[f] ? st.flipped_intended : st.flipped_other);
    }
    if (m.cross.reversed[f]) ++st.reversed_crosses;
    const double ideal = m.cross.projected_area[f] / (m.S[f] * m.S[f]);
    st.energy += ideal * (map.J.row(f) - Eigen::RowVector4d(1, 0, 0, 1)).squaredNorm();
    st.relative_energy += 2 * ideal;
  }
  st.relative_energy = st.relative_energy > 0 ? st.energy / st.relative_energy : 0;
}

//! The branch points of the returned map and of the rounded one.
void branch_figures(const TriMesh& mesh, const MapSetup& m, const ParamOptions& options, const RoundedMap& map,
                    int rounded_branch, ParamStats& st) {
  const VertexWindings w = windings_of(mesh, m, options, map.uv, map.degenerate);
  st.branch_vertices = int(w.branch.size());
  st.branch_vertices_boundary = w.boundary_branch;
  st.branch_vertices_rounded = rounded_branch < 0 ? st.branch_vertices : rounded_branch;
  st.winding_unjudged_vertices = w.unjudged;
}

//! The largest side of the (u,v) bounding box; a map smaller than one quad is an input error.
double uv_extent(const Eigen::MatrixXd& uv, double edge_length) {
  const Eigen::Index nf = uv.rows();
  Eigen::VectorXd us(3 * nf), vs(3 * nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      us[3 * f + k] = uv(f, 2 * k);
      vs[3 * f + k] = uv(f, 2 * k + 1);
    }
  const double extent = std::max(us.maxCoeff() - us.minCoeff(), vs.maxCoeff() - vs.minCoeff());
  if (!(extent >= 1))
    throw InputError("parametrization: target edge length " + fmt(edge_length) +
                     " is too large for this mesh: the parametrization spans " +
                     fmt(extent) + " grid units, less than one quad");
  return extent;
}

//! The short handle loops: how many, the shortest in units of s, and the non-rotating periods
//! the rounding moved a unit or more from their relaxed values.
void handle_figures(const TriMesh& mesh, const MapSetup& m, const RoundedMap& map, ParamStats& st) {
  st.handle_loops = int(m.loops.size());
  const double mean_s = m.S.mean();
  st.handle_loop_shortest_over_s = m.loops.empty() ? 0 : m.loops.front().length / mean_s;
  for (const LoopForm& f : m.loop_forms) st.handle_loops_rotating += f.rotation != 0;
  const bool relaxed = map.res.relaxed_x.size() == map.res.x.size();
  if (relaxed) st.handle_periods_moved = handle_periods_moved(m.loop_forms, map.res.relaxed_x, map.res.x);
  for (size_t k = 0; k < m.loops.size(); ++k) {
    HandleLoopFigures h;
    h.length_over_s = m.loops[k].length / mean_s;
    h.uv_length = loop_uv_length(mesh, m.loops[k], map.uv);
    h.faces = int(m.loops[k].faces.size());
    h.first_face = m.loops[k].faces.empty() ? -1 : m.loops[k].faces.front();
    h.rotation = m.loop_forms[k].rotation;
    if (relaxed) h.relaxed_translation = loop_period(m.loop_forms[k], map.res.relaxed_x).translation;
    h.translation = loop_period(m.loop_forms[k], map.res.x).translation;
    h.centroid = loop_centroid(mesh, m.loops[k]);
    st.handle_loop_list.push_back(h);
  }
}

//! The cut, constraint and solver figures.
void structure_figures(const TriMesh& mesh, const MapSetup& m, const RoundedMap& map, const RepairStats& repair,
                       ParamStats& st) {
  st.vertex_copies = m.cut.copies();
  for (auto e : mesh.edges())
    if (m.graph.cut[e.idx()]) {
      ++st.cut_edges;
      if (!mesh.is_boundary(e)) ++st.seam_edges;
    }
  st.seam_chains = int(m.sc.chains.size());
  st.singularities = int(std::count(m.singular.begin(), m.singular.end(), 1));
  st.integer_variables = int(m.sc.integer_variables.size());
  st.constraints = int(m.sc.C.rows());
  st.rounding_steps = map.res.rounding_steps;
  st.full_solves = map.res.full_solves;
  st.max_constraint_residual = std::max({map.res.max_constraint_residual, repair.max_constraint_residual,
                                         grid_residual(m.sc, map.res.x, m.cut.copies())});
  st.repair = repair;
  st.stiffening_done = map.rounds_done;
  st.pinned_variables = map.res.zero_energy_variables;
  st.degenerate_faces = int(std::count(map.degenerate.begin(), map.degenerate.end(), 1));
  st.nearby_cone_pairs = int(m.cone_pairs.size());
  st.cones_on_one_point = cones_on_one_point(m.cone_pairs, map.res.x);
  st.cone_rejections = map.res.check_rejections;
  st.cones_kept_apart = map.res.apart_fixed;
  st.fold_rejections = map.res.fold_rejections;
  st.relaxed_energy = map.relaxed_energy;
  handle_figures(mesh, m, map, st);
}

}  // namespace

Parametrization compute_parametrization(const TriMesh& mesh, const CrossField& field,
                                        const ParamOptions& options, const Progress& progress,
                                        ParamStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  validate(mesh, field, options);
  const MapSetup m = set_up_map(mesh, field, options, progress);
  RoundedMap map = solve_with_stiffening(mesh, m, options, progress);
  const int rounded_branch =
      options.repair ? int(windings_of(mesh, m, options, map.uv, map.degenerate).branch.size()) : -1;
  const FoldTargets kept = repair_with_fold_targets(mesh, m, options, cpu0, progress, map);
  const ProjectedCross& targets = kept.targets;
  const IntendedFolds& folds = kept.folds;
  const bool repair_undone = kept.undone;
  const RepairStats& repair = kept.repair;

  Parametrization p;
  p.corner_uv = map.uv;
  p.seam = m.graph.cut;
  ParamStats st;
  orientation_figures(m, targets, map, p, st);
  st.folds = folds.folds;
  st.folds_refused = folds.refused_folds;
  st.fold_faces_refused = folds.refused_faces;
  branch_figures(mesh, m, options, map, rounded_branch, st);
  st.repair_undone_for_branch_points = repair_undone;
  st.uv_extent = uv_extent(map.uv, options.edge_length);
  structure_figures(mesh, m, map, repair, st);
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st.seconds_solve = map.seconds_solve;
  st.seconds_setup = st.seconds - map.seconds_solve;
  st.warnings = param_warnings(st, Eigen::Index(mesh.n_faces()));
  report(progress, 1.0, "param: done");
  if (stats) *stats = st;
  return p;
}

}  // namespace lq
