#include "lq/param/repair_injectivity.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <string>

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

//! The budget shared by all rounds.
struct Budget {
  double deadline = 0;  // cpu_seconds()
  bool timed = false;
  int newton_left = 0;
  double work_left = 0;  // face-steps: faces of the region summed over Newton steps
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

//! Newton steps on E_ε from y until the decrease stalls; returns the steps taken.
int newton_descent(const repair::ReducedUntangling& R, double epsilon, const RepairOptions& o,
                   SparseCholesky& chol, Eigen::VectorXd& y, Budget& budget) {
  std::vector<int> diagonal;
  Eigen::SparseMatrix<double> Hs;
  int steps = 0;
  for (; steps < o.max_newton_iterations && !budget.exhausted(); ++steps) {
    --budget.newton_left;
    budget.work_left -= double(R.faces());
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> H;
    const double E = R.assemble(y, epsilon, o.lambda, g, H);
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
      En = R.energy(yn, epsilon, o.lambda);
      if (En <= E + 1e-4 * alpha * slope) break;
    }
    if (!(En < E)) break;
    y = yn;
    if (E - En <= 1e-6 * std::abs(E)) break;
  }
  return steps;
}

//! Bad faces among all faces, counted on the full map of y.
int bad_faces(const repair::ReducedUntangling& R, const CutMesh& cut, const std::vector<char>& flip,
              const std::vector<char>& no_frame, const Eigen::VectorXd& y) {
  const Eigen::VectorXd area = repair::signed_uv_areas(cut, R.map(y));
  int n = 0;
  for (Eigen::Index f = 0; f < area.size(); ++f) n += !no_frame[f] && repair::is_bad(area[f], flip[f]);
  return n;
}

//! The ε loop of Garanzha et al. 2021 on one region; returns the reduced variables with the fewest
//! bad faces seen (the latest of equals).
Eigen::VectorXd untangle(const repair::ReducedUntangling& R, const CutMesh& cut, const std::vector<char>& flip,
                         const std::vector<char>& no_frame, const RepairOptions& o, Budget& budget,
                         RepairStats& st) {
  SparseCholesky chol(o.linear_solver);
  Eigen::VectorXd y = R.y0(), best_y = y;
  int best_bad = bad_faces(R, cut, flip, no_frame, y), since_best = 0;
  // ε in units of det J (1 at the ideal map): start soft, as the paper does.
  double epsilon = o.initial_epsilon;
  for (int outer = 0; outer < o.max_outer_iterations && !budget.exhausted(); ++outer) {
    ++st.outer_iterations;
    const double E_prev = R.energy(y, epsilon, o.lambda);
    st.newton_iterations += newton_descent(R, epsilon, o, chol, y, budget);
    st.epsilon = epsilon;
    const int bad = bad_faces(R, cut, flip, no_frame, y);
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
    const double E = R.energy(y, epsilon, o.lambda), D_min = R.min_det(y);
    const double sigma = std::max(1 - E / E_prev, 0.1);
    const double mu = (1 - sigma) * untangling_chi(D_min, epsilon);
    epsilon = D_min < mu ? std::min(2 * std::sqrt(mu * (mu - D_min)), o.max_epsilon_ratio * epsilon) : 1e-10;
  }
  return best_y;
}

double constraint_residual(const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                           const std::vector<int>& fixed, const Eigen::VectorXd& x, const Eigen::VectorXd& x0) {
  double r = C.rows() ? (C * x - d).cwiseAbs().maxCoeff() : 0.0;
  for (int i : fixed) r = std::max(r, std::abs(x[i] - x0[i]));
  return r;
}

void validate(const TriMesh& mesh, const CutMesh& cut, const Eigen::VectorXd& S, const Eigen::SparseMatrix<double>& C,
              const Eigen::VectorXd& d, const std::vector<int>& fixed, const Eigen::VectorXd& x0) {
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  if (Eigen::Index(cut.corner_copy.size()) != 3 * nf || S.size() != nf)
    throw InputError("injectivity repair: cut mesh or target lengths of another mesh");
  if (C.cols() != x0.size() || C.rows() != d.size() || x0.size() < 2 * cut.copies())
    throw InputError("injectivity repair: constraint sizes do not match the map");
  for (int i : fixed)
    if (i < 0 || i >= x0.size()) throw InputError("injectivity repair: fixed variable " + std::to_string(i) + " out of range");
}

}  // namespace

Eigen::VectorXd repair_injectivity(const TriMesh& mesh, const CutMesh& cut, const ProjectedCross& cross,
                                   const Eigen::VectorXd& target_length, const Eigen::SparseMatrix<double>& C,
                                   const Eigen::VectorXd& d, const std::vector<int>& fixed,
                                   const Eigen::VectorXd& x0, const RepairOptions& options, RepairStats* stats) {
  const auto t0 = Clock::now();
  validate(mesh, cut, target_length, C, d, fixed, x0);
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
    budget.newton_left = options.max_total_newton_iterations;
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
        const Eigen::VectorXd xn = R.map(untangle(R, cut, flip, no_frame, options, budget, st));
        const repair::OrientationCounts now = repair::count_orientation(cross, flip, no_frame, repair::signed_uv_areas(cut, xn));
        // A round that orients no more faces ends the repair: what it could not untangle (cones
        // rounded onto one integer point) a wider region does not either, at a far higher cost.
        if (!(now.bad < best.bad && now.unintended <= before.unintended)) break;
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
