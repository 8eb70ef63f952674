#include "lq/param/repair_injectivity.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <numeric>
#include <string>

#include "lq/param/map_validity.h"
#include "lq/param/untangling_energy.h"
#include "lq/util/errors.h"
#include "reduced_untangling.h"
#include "repair_region.h"

namespace lq {
namespace {

using Clock = std::chrono::steady_clock;

//! Processor time of the process in seconds: the cap does not shrink when other processes load
//! the machine.
double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

//! The budget shared by all rounds and parts.
struct Budget {
  double deadline = 0;  // cpu_seconds()
  bool timed = false;
  //! Newton steps left, a step on a part counted as the part's share of the region's faces (so
  //! that splitting the region into parts does not change what the cap allows).
  double newton_left = 0;
  double region_faces = 1;
  double work_left = 0;  // face-steps: faces of the part summed over Newton steps
  bool exhausted() const {
    return newton_left <= 0 || work_left <= 0 || (timed && cpu_seconds() > deadline);
  }
};

//! Positions of the diagonal entries in a compressed matrix that stores its whole diagonal (the
//! Hessians of ReducedUntangling do), for the Levenberg shift without building H + σI.
std::vector<int> diagonal_positions(const Eigen::SparseMatrix<double>& H) {
  std::vector<int> pos(size_t(H.cols()));
  const int* outer = H.outerIndexPtr();
  const int* inner = H.innerIndexPtr();
  for (Eigen::Index j = 0; j < H.cols(); ++j)
    pos[size_t(j)] = int(std::lower_bound(inner + outer[j], inner + outer[j + 1], int(j)) - inner);
  return pos;
}

//! The energy one untangling minimises: ε changes per outer iteration, λ and ρ do not.
struct Terms {
  double epsilon, lambda, rotation;
};

//! Newton steps on E_ε from y until the decrease stalls; returns the steps taken.
int newton_descent(const repair::ReducedUntangling& R, const Terms& t, const RepairOptions& o,
                   SparseCholesky& chol, Eigen::VectorXd& y, Budget& budget) {
  std::vector<int> diagonal;
  Eigen::SparseMatrix<double> Hs;
  int steps = 0;
  for (; steps < o.max_newton_iterations && !budget.exhausted(); ++steps) {
    budget.newton_left -= double(R.faces()) / budget.region_faces;
    budget.work_left -= double(R.faces());
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> H;
    const double E = R.assemble(y, t.epsilon, t.lambda, t.rotation, g, H);
    // The projected Hessians can leave directions without curvature (variables of zero-area faces
    // only, or clamped eigenvalues): a small shift keeps the system definite, raised on failure.
    if (diagonal.empty()) diagonal = diagonal_positions(H);
    double mean_diag = 0;
    for (int p : diagonal) mean_diag += std::abs(H.valuePtr()[p]);
    mean_diag = std::max(mean_diag / double(std::max<size_t>(diagonal.size(), 1)), 1e-300);
    bool ok = false;
    for (double shift = 1e-9; shift < 1 && !ok; shift *= 100) {
      Hs = H;
      for (int p : diagonal) Hs.valuePtr()[p] += shift * mean_diag;
      ok = chol.factorize(Hs);
    }
    if (!ok) break;
    const Eigen::VectorXd dy = -chol.solve(g);
    const double slope = g.dot(dy);
    if (!(slope < 0) || !dy.allFinite()) break;
    // Backtracking (Armijo): the energy never goes up, so inverted faces are never created for a
    // small ε, where crossing det J = 0 costs ~1/ε².
    double alpha = 1, En = E;
    Eigen::VectorXd yn;
    for (int k = 0; k < 40; ++k, alpha *= 0.5) {
      yn = y + alpha * dy;
      En = R.energy(yn, t.epsilon, t.lambda, t.rotation);
      if (En <= E + 1e-4 * alpha * slope) break;
    }
    if (!(En < E)) break;
    y = yn;
    if (E - En <= o.newton_tolerance * std::abs(E)) break;
  }
  return steps;
}

//! Faces of part R out of their target orientation, and its unintended flips, at y.
repair::OrientationCounts part_counts(const repair::ReducedUntangling& R, const ProjectedCross& cross,
                                      const std::vector<char>& flip, const Eigen::VectorXd& y) {
  const Eigen::VectorXd area = R.signed_areas(y);
  repair::OrientationCounts n;
  for (size_t k = 0; k < R.faces(); ++k) {
    const int f = R.face(k);
    n.bad += repair::is_bad(area[Eigen::Index(k)], flip[size_t(f)]);
    n.unintended += !cross.reversed[f] && area[Eigen::Index(k)] < -repair::kDegenerateArea;
  }
  return n;
}

//! The ε loop of Garanzha et al. 2021 on one part; returns its variables with the fewest bad
//! faces seen (the latest of equals).
Eigen::VectorXd untangle(const repair::ReducedUntangling& R, const ProjectedCross& cross, const std::vector<char>& flip,
                         const RepairOptions& o, double rotation, Budget& budget, RepairStats& st) {
  SparseCholesky chol(o.linear_solver);
  Eigen::VectorXd y = R.y0(), best_y = y;
  int best_bad = part_counts(R, cross, flip, y).bad, since_best = 0;
  // ε in units of det J (1 at the ideal map). With the converging schedule from the worst
  // inversion, as the paper's code does: a face inverted at many times its target area then starts
  // with a regularization of its size, not with a barrier that only lets the line search creep.
  const double D0 = std::min(R.min_det(y), 0.0), k = o.epsilon_per_min_det;
  Terms t{o.converging_schedule ? std::sqrt(1e-12 + k * k * D0 * D0) : o.initial_epsilon, o.lambda, rotation};
  for (int outer = 0; outer < o.max_outer_iterations && !budget.exhausted(); ++outer) {
    ++st.outer_iterations;
    const double E_prev = R.energy(y, t.epsilon, t.lambda, t.rotation);
    st.newton_iterations += newton_descent(R, t, o, chol, y, budget);
    st.epsilon = t.epsilon;
    const int bad = part_counts(R, cross, flip, y).bad;
    if (bad <= best_bad) {
      since_best = bad < best_bad ? 0 : since_best + 1;
      best_bad = bad;
      best_y = y;
    } else {
      ++since_best;
    }
    // Done, or stuck: faces that no move of the free vertices can orient (two singularities
    // rounded onto one integer point collapse the faces between them) keep D_min <= 0 forever.
    if (bad == 0 || since_best >= o.stall_iterations) break;
    // The paper's rule: ε shrinks as fast as the energy decrease and the worst det allow.
    const double E = R.energy(y, t.epsilon, t.lambda, t.rotation), D_min = R.min_det(y);
    const double sigma = std::max(1 - E / E_prev, 0.1);
    const double mu = (1 - sigma) * untangling_chi(D_min, t.epsilon);
    t.epsilon = D_min < mu ? std::min(2 * std::sqrt(mu * (mu - D_min)), o.max_epsilon_ratio * t.epsilon) : 1e-10;
  }
  return best_y;
}

//! One part's try: its result and whether it beats where it started.
struct PartResult {
  Eigen::VectorXd y;
  bool better = false;
};

PartResult untangle_part(const repair::ReducedUntangling& R, const ProjectedCross& cross, const std::vector<char>& flip,
                         const RepairOptions& o, double rotation, Budget& budget, RepairStats& st) {
  const repair::OrientationCounts before = part_counts(R, cross, flip, R.y0());
  PartResult r{untangle(R, cross, flip, o, rotation, budget, st), false};
  const repair::OrientationCounts after = part_counts(R, cross, flip, r.y);
  r.better = after.bad < before.bad && after.unintended <= before.unintended;
  return r;
}

//! The whole problem's variables with every kept part's result in place.
Eigen::VectorXd assemble_parts(const repair::ReducedUntangling& R, const std::vector<repair::ReducedUntangling>& parts,
                               const std::vector<PartResult>& result) {
  Eigen::VectorXd y = R.y0();
  for (size_t p = 0; p < parts.size(); ++p)
    if (result[p].better)
      for (size_t c = 0; c < parts[p].variables().size(); ++c) y[parts[p].variables()[c]] = result[p].y[Eigen::Index(c)];
  return y;
}

//! 1 for every vertex the winding check (map_validity.h) calls a branch point in the map x.
std::vector<char> branch_flags(const TriMesh& mesh, const CutMesh& cut, const std::vector<char>& no_frame,
                               const RepairOptions& o, const Eigen::VectorXd& x) {
  const VertexWindings w =
      vertex_windings(mesh, repair::corner_uv(cut, x), o.vertex_quarters, no_frame, o.boundary_aligned);
  std::vector<char> branch(mesh.n_vertices(), 0);
  for (int v : w.branch) branch[size_t(v)] = 1;
  return branch;
}

//! Parts that made a branch point the map x_start did not have: tried again with the rotation
//! term, dropped if they still make one. Each pass settles the parts next to the new branch points
//! of the last (a part's vertex can sit on the pinned rim of another part, so a pass can uncover
//! more).
void drop_branch_point_parts(const TriMesh& mesh, const CutMesh& cut, const ProjectedCross& cross,
                          const std::vector<char>& flip, const std::vector<char>& no_frame, const RepairOptions& o,
                          const repair::ReducedUntangling& R, const std::vector<repair::ReducedUntangling>& parts,
                          const Eigen::VectorXd& x_start, Budget& budget, std::vector<PartResult>& result,
                          RepairStats& st) {
  const std::vector<char> before = branch_flags(mesh, cut, no_frame, o, x_start);
  std::vector<char> retried(parts.size(), 0);
  for (size_t pass = 0; pass <= 2 * parts.size(); ++pass) {
    const std::vector<char> now = branch_flags(mesh, cut, no_frame, o, R.map(assemble_parts(R, parts, result)));
    bool changed = false;
    for (size_t p = 0; p < parts.size(); ++p) {
      if (!result[p].better) continue;
      bool makes = false;
      for (size_t k = 0; k < parts[p].faces() && !makes; ++k)
        for (auto v : mesh.fv_range(FaceHandle(parts[p].face(k))))
          makes = makes || (now[size_t(v.idx())] && !before[size_t(v.idx())]);
      if (!makes) continue;
      changed = true;
      if (!retried[p] && o.branch_rotation_weight > 0) {
        retried[p] = 1;
        result[p] = untangle_part(parts[p], cross, flip, o, o.branch_rotation_weight, budget, st);
      } else {
        result[p].better = false;
        ++st.parts_branch_rejected;
      }
    }
    if (!changed) break;
  }
}

//! One round: untangle every part of the region around the bad faces of x; returns the new map.
Eigen::VectorXd repair_round(const TriMesh& mesh, const CutMesh& cut, const ProjectedCross& cross,
                             const std::vector<char>& flip, const std::vector<char>& no_frame,
                             const repair::ReducedUntangling& R, const RepairOptions& o, const Eigen::VectorXd& x,
                             Budget& budget, RepairStats& st) {
  std::vector<repair::ReducedUntangling> parts = R.split(o.separate_parts);
  budget.region_faces = double(std::max<size_t>(R.faces(), 1));
  // Small folds first: a large tangle that eats the budget then leaves the others done.
  std::vector<size_t> order(parts.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return parts[a].faces() < parts[b].faces(); });
  std::vector<PartResult> result(parts.size());
  for (size_t p : order) {
    result[p].y = parts[p].y0();
    if (budget.exhausted() || part_counts(parts[p], cross, flip, parts[p].y0()).bad == 0) continue;
    ++st.parts;
    result[p] = untangle_part(parts[p], cross, flip, o, o.rotation_weight, budget, st);
  }
  if (o.reject_branch_points && !o.vertex_quarters.empty()) drop_branch_point_parts(mesh, cut, cross, flip, no_frame, o, R, parts, x, budget, result, st);
  for (const PartResult& r : result) st.parts_accepted += r.better;
  return R.map(assemble_parts(R, parts, result));
}

double constraint_residual(const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                           const std::vector<int>& fixed, const Eigen::VectorXd& x, const Eigen::VectorXd& x0) {
  double r = C.rows() ? (C * x - d).cwiseAbs().maxCoeff() : 0.0;
  for (int i : fixed) r = std::max(r, std::abs(x[i] - x0[i]));
  return r;
}

void validate(const TriMesh& mesh, const CutMesh& cut, const Eigen::VectorXd& S, const Eigen::SparseMatrix<double>& C,
              const Eigen::VectorXd& d, const std::vector<int>& fixed, const Eigen::VectorXd& x0,
              const RepairOptions& o) {
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  if (Eigen::Index(cut.corner_copy.size()) != 3 * nf || S.size() != nf)
    throw InputError("injectivity repair: cut mesh or target lengths of another mesh");
  if (C.cols() != x0.size() || C.rows() != d.size() || x0.size() < 2 * cut.copies())
    throw InputError("injectivity repair: constraint sizes do not match the map");
  for (int i : fixed)
    if (i < 0 || i >= x0.size()) throw InputError("injectivity repair: fixed variable " + std::to_string(i) + " out of range");
  if (!o.vertex_quarters.empty() && o.vertex_quarters.size() != mesh.n_vertices())
    throw InputError("injectivity repair: vertex indices of another mesh");
}

}  // namespace

Eigen::VectorXd repair_injectivity(const TriMesh& mesh, const CutMesh& cut, const ProjectedCross& cross,
                                   const Eigen::VectorXd& target_length, const Eigen::SparseMatrix<double>& C,
                                   const Eigen::VectorXd& d, const std::vector<int>& fixed,
                                   const Eigen::VectorXd& x0, const RepairOptions& options_in, RepairStats* stats) {
  const auto t0 = Clock::now();
  RepairOptions options = options_in;
  if (options.converging_schedule) {
    options.separate_parts = true;
    options.max_newton_iterations = options.converging_newton_iterations;
    options.max_work = std::max(options.max_work, options.converging_max_work);
  }
  validate(mesh, cut, target_length, C, d, fixed, x0, options);
  RepairStats st;
  const Eigen::VectorXd area0 = repair::signed_uv_areas(cut, x0);
  const std::vector<char> flip = repair::flip_targets(cross, area0);
  const repair::FaceFrames frames = repair::face_frames(mesh, cross, target_length, flip);
  // Faces of zero area in space have no frame and no energy here (lq-param gives them a spring
  // term that holds their coincident corners together): the repair neither counts nor moves them.
  std::vector<char> no_frame(size_t(mesh.n_faces()));
  for (size_t f = 0; f < no_frame.size(); ++f) no_frame[f] = !(frames.weight[Eigen::Index(f)] > 0);
  const repair::OrientationCounts before = repair::count_orientation(cross, flip, no_frame, area0);
  st.bad_before = before.bad;
  st.unintended_before = before.unintended;
  repair::OrientationCounts best = before;
  Eigen::VectorXd x = x0;
  if (before.bad > 0) {
    Budget budget;
    budget.newton_left = double(options.max_total_newton_iterations);
      budget.work_left = options.max_work * double(mesh.n_faces());
    budget.timed = options.max_seconds > 0;
    budget.deadline = cpu_seconds() + options.max_seconds;
    double radius = options.region_radius;
    for (int round = 0; round < options.max_rounds && best.bad > 0 && !budget.exhausted(); ++round, radius *= 2) {
      ++st.rounds;
      const Eigen::VectorXd area = repair::signed_uv_areas(cut, x);
      std::vector<char> bad(size_t(area.size()));
      for (Eigen::Index f = 0; f < area.size(); ++f) bad[f] = !no_frame[f] && repair::is_bad(area[f], flip[f]);
      std::vector<char> movable = repair::region_around(mesh, target_length, bad, radius);
      for (auto f : mesh.faces())
        if (no_frame[f.idx()])
          for (auto v : mesh.fv_range(f)) movable[v.idx()] = 0;
      st.region_vertices = int(std::count(movable.begin(), movable.end(), 1));
      try {
        const repair::ReducedUntangling R(cut, frames, C, d, fixed, movable, x);
        const Eigen::VectorXd xn = repair_round(mesh, cut, cross, flip, no_frame, R, options, x, budget, st);
        const repair::OrientationCounts now = repair::count_orientation(cross, flip, no_frame, repair::signed_uv_areas(cut, xn));
        // A round that orients no more faces ends the repair: what it could not untangle (cones
        // rounded onto one integer point) a wider region does not either, at a far higher cost.
        if (!(now.bad < best.bad)) break;
        best = now;
        x = xn;
      } catch (const SolverError&) {
        break;  // the pins contradict C to round-off: keep what we have
      }
    }
  }
  // Never worse, and the integer-grid conditions exactly as before.
  const double r0 = constraint_residual(C, d, fixed, x0, x0), r = constraint_residual(C, d, fixed, x, x0);
  st.accepted = best.bad < before.bad && r <= std::max(1e-9, 4 * r0);
  if (!st.accepted) {
    x = x0;
    best = before;
  }
  st.bad_after = best.bad;
  st.unintended_after = best.unintended;
  st.max_constraint_residual = st.accepted ? r : r0;
  st.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (stats) *stats = st;
  return x;
}

}  // namespace lq
