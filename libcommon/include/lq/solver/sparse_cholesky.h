#pragma once
//! \file sparse_cholesky.h
//! \brief A sparse symmetric positive definite factorization A = P^T L L^T P with a reusable
//! symbolic analysis, used by the mixed-integer solver (mixed_integer_solver.h) for its relaxed
//! solve, its re-solves after rounding and the exact inverse blocks of its dense rounding phase.
//!
//! Two interchangeable backends, same results up to round-off:
//! - Backend::Eigen: Eigen::SimplicialLDLT with AMD ordering; the default. It has no analysis
//!   beyond AMD and no supernodal overhead, which is what pays on small and very sparse systems.
//! - Backend::Cholmod: CHOLMOD LL^T / LDL^T (SuiteSparse, supernodal or simplicial as CHOLMOD
//!   decides, BLAS for supernodes); for larger or denser systems. Available when the library
//!   was built with LQ_HAVE_CHOLMOD, else it silently means Eigen.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace lq {

//! \brief Sparse Cholesky factorization with symbolic analysis kept across numeric refactorizations
//! of matrices with the same sparsity pattern.
class SparseCholesky {
 public:
  enum class Backend {
    Default,  //!< Eigen (see above)
    Cholmod,  //!< CHOLMOD; falls back to Eigen if the build has no CHOLMOD
    Eigen,    //!< Eigen::SimplicialLDLT, AMD ordering
  };

  explicit SparseCholesky(Backend backend = Backend::Default);
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  //! \brief Numeric factorization of A; the symbolic analysis is redone only when A's size or
  //! number of stored entries differs from the previous call (so keep explicit zeros to reuse it).
  //! \param[in] A n by n, symmetric (both triangles stored; only the upper one is read), compressed.
  //! \return false if A is not numerically positive definite: a pivot broke down, or
  //!         (min diag L / max diag L)^2 < singular_pivot_ratio. The factor is then unusable.
  bool factorize(const Eigen::SparseMatrix<double>& A);

  //! \brief x = A^{-1} b for the last successful factorization. \param[in] b n.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  //! \brief X = A^{-1} B, several right-hand sides at once. \param[in] B n by k.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  //! \brief The dense block (A^{-1})_{I,I} for the indices I. Either by sparse forward
  //! substitutions w_i = D^{-1/2} L^{-1} P e_i (only the elimination-tree path of i is touched)
  //! and (A^{-1})_{ij} = w_i . w_j, accumulated row by row of W (dense rank updates for the rows
  //! near the root that every path crosses), or, when the tree is long and thin, by dense solves
  //! of the unit vectors in batches: whichever a cost estimate from the tree says is cheaper.
  //! Walks the factor as it is stored (no copy), so it needs no memory beyond the k by k block
  //! and the paths.
  //! \param[in] indices k distinct indices in [0,n). \return k by k, symmetric.
  Eigen::MatrixXd inverse_block(const std::vector<int>& indices);

  //! \brief min pivot / max pivot of the last factorization: a cheap estimate
  //! of the reciprocal condition number.
  double pivot_ratio() const { return pivot_ratio_; }

  //! \brief Pivot ratio below which factorize() reports the matrix as singular.
  double singular_pivot_ratio = 1e-14;

  //! \brief The backend actually used (never Default).
  Backend backend() const { return backend_; }

  //! \brief Floating-point operations of one numeric factorization with the current analysis
  //! (sum over the factor's columns of their squared entry counts; 0 before any factorization).
  double factorization_flops() const { return factorization_flops_; }

  //! \brief Whether the last factorization is CHOLMOD's supernodal one (inverse_block() walks its
  //! dense supernode blocks in place; no simplicial copy of the factor is made).
  bool supernodal() const;

  //! \brief Number of symbolic analyses and numeric factorizations done so far.
  int analyses() const { return analyses_; }
  int factorizations() const { return factorizations_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Backend backend_;
  double pivot_ratio_ = 0;
  int analyses_ = 0;
  int factorizations_ = 0;
  double factorization_flops_ = 0;
};

}  // namespace lq
