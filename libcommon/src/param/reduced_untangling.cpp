#include "reduced_untangling.h"

#include <algorithm>
#include <limits>

#include "lq/param/orientation_energy.h"
#include "lq/param/untangling_energy.h"
#include "lq/solver/constraint_elimination.h"

namespace lq::repair {

FaceFrames face_frames(const TriMesh& mesh, const ProjectedCross& cross, const Eigen::VectorXd& target_length,
                       const std::vector<char>& flip) {
  const Eigen::Index nf = Eigen::Index(mesh.n_faces());
  FaceFrames fr;
  fr.G.assign(size_t(nf), Eigen::Matrix<double, 4, 6>::Zero());
  fr.weight.setZero(nf);
  // J is linear in the corner (u,v): the Jacobian of a unit coordinate is a column of G.
  for (int col = 0; col < 6; ++col) {
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(nf, 6);
    unit.col(col).setOnes();
    const Eigen::MatrixXd J = frame_jacobians(mesh, cross, target_length, unit);
    for (Eigen::Index f = 0; f < nf; ++f) fr.G[f].col(col) = J.row(f).transpose();
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (fr.G[f].isZero(0)) continue;
    fr.weight[f] = cross.projected_area[f] / (target_length[f] * target_length[f]);
    // A reversed cross the map did not flip: reflect the frame (w̄_1 -> -w̄_1) so that the face is
    // asked to keep its orientation.
    if (cross.reversed[f] && !flip[f]) {
      fr.G[f].row(1) *= -1;
      fr.G[f].row(3) *= -1;
    }
  }
  return fr;
}

namespace {

//! [pins; C] x = [x0 pins; d]: the pinned coordinates first, so that they are the ones eliminated.
void pinned_constraints(const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                        const std::vector<int>& pins, const Eigen::VectorXd& x0,
                        Eigen::SparseMatrix<double>& Ca, Eigen::VectorXd& da) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(pins.size() + size_t(C.nonZeros()));
  da.resize(Eigen::Index(pins.size()) + C.rows());
  for (size_t r = 0; r < pins.size(); ++r) {
    t.emplace_back(int(r), pins[r], 1.0);
    da[Eigen::Index(r)] = x0[pins[r]];
  }
  const int off = int(pins.size());
  for (int k = 0; k < C.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(C, k); it; ++it)
      t.emplace_back(off + int(it.row()), int(it.col()), it.value());
  da.tail(C.rows()) = d;
  Ca.resize(da.size(), C.cols());
  Ca.setFromTriplets(t.begin(), t.end());
}

}  // namespace

ReducedUntangling::ReducedUntangling(const CutMesh& cut, const FaceFrames& frames,
                                     const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                                     const std::vector<int>& fixed, const std::vector<char>& movable_vertex,
                                     const Eigen::VectorXd& x0) {
  const Eigen::Index n = x0.size();
  std::vector<char> pinned(size_t(n), 0);
  for (int i : fixed) pinned[i] = 1;
  for (int c = 0; c < cut.copies(); ++c)
    if (!movable_vertex[cut.copy_vertex[c]]) pinned[2 * c] = pinned[2 * c + 1] = 1;
  std::vector<int> pins;
  for (Eigen::Index i = 0; i < n; ++i)
    if (pinned[i]) pins.push_back(int(i));
  Eigen::SparseMatrix<double> Ca;
  Eigen::VectorXd da;
  pinned_constraints(C, d, pins, x0, Ca, da);
  const ConstraintElimination el = eliminate_constraints(Ca, da, {});
  P_ = el.P;
  q_ = el.q;
  y0_.resize(Eigen::Index(el.free_variables.size()));
  for (size_t k = 0; k < el.free_variables.size(); ++k) y0_[Eigen::Index(k)] = x0[el.free_variables[k]];

  // The coordinates that depend on y, and the faces that read one of them.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> Pr = P_;
  std::vector<char> moves(size_t(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) moves[i] = Pr.outerIndexPtr()[i + 1] > Pr.outerIndexPtr()[i];
  std::vector<int> row_of(size_t(n), -1), rows;
  const size_t nf = cut.corner_copy.size() / 3;
  for (size_t f = 0; f < nf; ++f) {
    if (!(frames.weight[Eigen::Index(f)] > 0)) continue;
    bool any = false;
    for (int k = 0; k < 3 && !any; ++k)
      any = moves[2 * cut.corner_copy[3 * f + k]] || moves[2 * cut.corner_copy[3 * f + k] + 1];
    if (!any) continue;
    std::array<int, 6> loc;
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 2; ++a) {
        const int i = 2 * cut.corner_copy[3 * f + k] + a;
        if (row_of[i] < 0) {
          row_of[i] = int(rows.size());
          rows.push_back(i);
        }
        loc[2 * k + a] = row_of[i];
      }
    face_.push_back(int(f));
    local_.push_back(loc);
    G_.push_back(frames.G[f]);
    w_.push_back(frames.weight[Eigen::Index(f)]);
  }
  std::vector<Eigen::Triplet<double>> t;
  ql_.resize(Eigen::Index(rows.size()));
  for (size_t r = 0; r < rows.size(); ++r) {
    ql_[Eigen::Index(r)] = q_[rows[r]];
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Pr, rows[r]); it; ++it)
      t.emplace_back(int(r), int(it.col()), it.value());
  }
  Pl_.resize(Eigen::Index(rows.size()), y0_.size());
  Pl_.setFromTriplets(t.begin(), t.end());
  build_hessian_scatter();
}

void ReducedUntangling::build_hessian_scatter() {
  // Most local coordinates are one reduced variable (coefficient 1); a coordinate eliminated by a
  // seam or boundary row is a short combination. Each face's 6x6 block then lands on a fixed set
  // of entries of Pᵀ H P, found once here instead of by a sparse triple product per Newton step.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> Pr = Pl_;
  const Eigen::Index n = y0_.size();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(36 * face_.size() + size_t(n));
  for (Eigen::Index i = 0; i < n; ++i) t.emplace_back(int(i), int(i), 0.0);
  for (size_t k = 0; k < face_.size(); ++k)
    for (int a = 0; a < 6; ++a)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ia(Pr, local_[k][a]); ia; ++ia)
        for (int b = 0; b < 6; ++b)
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ib(Pr, local_[k][b]); ib; ++ib)
            t.emplace_back(int(ia.col()), int(ib.col()), 0.0);
  hessian_pattern_.resize(n, n);
  hessian_pattern_.setFromTriplets(t.begin(), t.end());
  hessian_pattern_.makeCompressed();
  const int* outer = hessian_pattern_.outerIndexPtr();
  const int* inner = hessian_pattern_.innerIndexPtr();
  const auto position = [&](int row, int col) {
    return int(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner);
  };
  scatter_.clear();
  scatter_begin_.assign(face_.size() + 1, 0);
  for (size_t k = 0; k < face_.size(); ++k) {
    scatter_begin_[k] = scatter_.size();
    for (int a = 0; a < 6; ++a)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ia(Pr, local_[k][a]); ia; ++ia)
        for (int b = 0; b < 6; ++b)
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ib(Pr, local_[k][b]); ib; ++ib)
            scatter_.push_back({position(int(ia.col()), int(ib.col())), 6 * a + b, ia.value() * ib.value()});
  }
  scatter_begin_[face_.size()] = scatter_.size();
}

Eigen::Matrix<double, 6, 1> ReducedUntangling::corner_values(const Eigen::VectorXd& xl, size_t k) const {
  Eigen::Matrix<double, 6, 1> u;
  for (int i = 0; i < 6; ++i) u[i] = xl[local_[k][i]];
  return u;
}

double ReducedUntangling::energy(const Eigen::VectorXd& y, double epsilon, double lambda) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  double E = 0;
  for (size_t k = 0; k < face_.size(); ++k)
    E += w_[k] * untangling_energy(G_[k] * corner_values(xl, k), lambda, epsilon);
  return E;
}

double ReducedUntangling::min_det(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  double m = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < face_.size(); ++k) {
    const Eigen::Vector4d j = G_[k] * corner_values(xl, k);
    m = std::min(m, j[0] * j[3] - j[1] * j[2]);
  }
  return m;
}

double ReducedUntangling::assemble(const Eigen::VectorXd& y, double epsilon, double lambda,
                                   Eigen::VectorXd& gradient, Eigen::SparseMatrix<double>& hessian) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  Eigen::VectorXd gl = Eigen::VectorXd::Zero(xl.size());
  hessian = hessian_pattern_;
  double* H = hessian.valuePtr();
  double E = 0;
  for (size_t k = 0; k < face_.size(); ++k) {
    Eigen::Vector4d gj;
    Eigen::Matrix4d Hj;
    E += w_[k] * untangling_energy(G_[k] * corner_values(xl, k), lambda, epsilon, gj, Hj);
    const Eigen::Matrix<double, 6, 1> gu = w_[k] * G_[k].transpose() * gj;
    const Eigen::Matrix<double, 6, 6, Eigen::RowMajor> Hu = w_[k] * G_[k].transpose() * Hj * G_[k];
    for (int a = 0; a < 6; ++a) gl[local_[k][a]] += gu[a];
    for (size_t e = scatter_begin_[k]; e < scatter_begin_[k + 1]; ++e)
      H[scatter_[e].pos] += scatter_[e].coeff * Hu.data()[scatter_[e].ab];
  }
  gradient = Pl_.transpose() * gl;
  return E;
}

}  // namespace lq::repair
