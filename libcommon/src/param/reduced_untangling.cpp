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
  fr.reflected.assign(size_t(nf), 0);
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
      fr.reflected[size_t(f)] = 1;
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
    keeps_frame_.push_back(frames.reflected.empty() || !frames.reflected[f]);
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

namespace {

const Eigen::Vector4d kIdentity(1, 0, 0, 1);

}  // namespace

double ReducedUntangling::energy(const Eigen::VectorXd& y, double epsilon, double lambda, double rotation) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  double E = 0;
  for (size_t k = 0; k < face_.size(); ++k) {
    const Eigen::Vector4d j = G_[k] * corner_values(xl, k);
    const double r = keeps_frame_[k] && rotation > 0 ? rotation : 0.0;  // as assemble() adds it
    E += w_[k] * (untangling_energy(j, lambda, epsilon) + r * (j - kIdentity).squaredNorm());
  }
  return E;
}

Eigen::VectorXd ReducedUntangling::signed_areas(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  Eigen::VectorXd area(Eigen::Index(face_.size()));
  for (size_t k = 0; k < face_.size(); ++k) {
    const Eigen::Matrix<double, 6, 1> u = corner_values(xl, k);
    area[Eigen::Index(k)] = (u[2] - u[0]) * (u[5] - u[1]) - (u[4] - u[0]) * (u[3] - u[1]);
  }
  return area;
}

std::vector<ReducedUntangling> ReducedUntangling::split(bool separate) const {
  // Union-find over the reduced variables: the variables of one face belong together.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> Pr = Pl_;
  std::vector<int> parent(size_t(y0_.size()));
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  const auto root = [&](int i) {
    while (parent[size_t(i)] != i) {
      parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
      i = parent[size_t(i)];
    }
    return i;
  };
  std::vector<int> face_root(face_.size(), -1);
  for (size_t k = 0; k < face_.size(); ++k)
    for (int a = 0; a < 6; ++a)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Pr, local_[k][a]); it; ++it) {
        const int r = root(separate ? int(it.col()) : 0);
        if (face_root[k] < 0) {
          face_root[k] = r;
        } else if (r != root(face_root[k])) {
          parent[size_t(r)] = root(face_root[k]);
        }
      }
  std::vector<int> part_of(parent.size(), -1);
  std::vector<ReducedUntangling> parts;
  std::vector<std::vector<size_t>> faces_of;
  for (size_t k = 0; k < face_.size(); ++k) {
    const int r = root(face_root[k]);
    if (part_of[size_t(r)] < 0) {
      part_of[size_t(r)] = int(parts.size());
      parts.emplace_back(ReducedUntangling());
      faces_of.emplace_back();
    }
    faces_of[size_t(part_of[size_t(r)])].push_back(k);
  }
  for (size_t p = 0; p < parts.size(); ++p) {
    ReducedUntangling& part = parts[p];
    std::vector<int> row_of(size_t(Pl_.rows()), -1), col_of(size_t(y0_.size()), -1), rows;
    for (size_t k : faces_of[p]) {
      std::array<int, 6> loc;
      for (int a = 0; a < 6; ++a) {
        const int i = local_[k][a];
        if (row_of[size_t(i)] < 0) {
          row_of[size_t(i)] = int(rows.size());
          rows.push_back(i);
        }
        loc[size_t(a)] = row_of[size_t(i)];
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Pr, i); it; ++it)
          if (col_of[size_t(it.col())] < 0) {
            col_of[size_t(it.col())] = int(part.variables_.size());
            part.variables_.push_back(int(it.col()));
          }
      }
      part.face_.push_back(face_[k]);
      part.local_.push_back(loc);
      part.G_.push_back(G_[k]);
      part.w_.push_back(w_[k]);
      part.keeps_frame_.push_back(keeps_frame_[k]);
    }
    // The whole problem's order of the variables: one part is then the whole problem exactly.
    std::sort(part.variables_.begin(), part.variables_.end());
    for (size_t c = 0; c < part.variables_.size(); ++c) col_of[size_t(part.variables_[c])] = int(c);
    std::vector<Eigen::Triplet<double>> t;
    part.ql_.resize(Eigen::Index(rows.size()));
    for (size_t r = 0; r < rows.size(); ++r) {
      part.ql_[Eigen::Index(r)] = ql_[rows[r]];
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Pr, rows[r]); it; ++it)
        t.emplace_back(int(r), col_of[size_t(it.col())], it.value());
    }
    part.Pl_.resize(Eigen::Index(rows.size()), Eigen::Index(part.variables_.size()));
    part.Pl_.setFromTriplets(t.begin(), t.end());
    part.y0_.resize(Eigen::Index(part.variables_.size()));
    for (size_t c = 0; c < part.variables_.size(); ++c) part.y0_[Eigen::Index(c)] = y0_[part.variables_[c]];
    part.build_hessian_scatter();
  }
  return parts;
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

double ReducedUntangling::assemble(const Eigen::VectorXd& y, double epsilon, double lambda, double rotation,
                                   Eigen::VectorXd& gradient, Eigen::SparseMatrix<double>& hessian) const {
  const Eigen::VectorXd xl = Pl_ * y + ql_;
  Eigen::VectorXd gl = Eigen::VectorXd::Zero(xl.size());
  hessian = hessian_pattern_;
  double* H = hessian.valuePtr();
  double E = 0;
  for (size_t k = 0; k < face_.size(); ++k) {
    Eigen::Vector4d gj;
    Eigen::Matrix4d Hj;
    const Eigen::Vector4d j = G_[k] * corner_values(xl, k);
    E += w_[k] * untangling_energy(j, lambda, epsilon, gj, Hj);
    if (keeps_frame_[k] && rotation > 0) {
      E += w_[k] * rotation * (j - kIdentity).squaredNorm();
      gj += 2 * rotation * (j - kIdentity);
      Hj.diagonal().array() += 2 * rotation;
    }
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
