#include "lq/solver/sparse_cholesky.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/SparseCholesky>

#ifdef LQ_HAVE_CHOLMOD
#include <cholmod.h>
#endif

#include "lq/util/errors.h"

namespace lq {

namespace {

// Exposes the factor stored by Eigen's SimplicialLDLT (strictly lower, unit diagonal implied,
// rows sorted in every column), which inverse_block() walks directly.
class ExposedLdlt
    : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> {
 public:
  const Eigen::SparseMatrix<double>& raw_factor() const { return this->m_matrix; }
};

// A lower triangular factor by columns, as both backends provide it, plus the derived elimination
// tree used for sparse forward substitution. Column c holds count[c] entries: row indices from
// rows + row_begin[c], values from values + value_begin[c] (the two differ in CHOLMOD's supernodal
// layout, where a supernode's columns share one row list and store a dense block).
struct FactorWalk {
  int n = 0;
  std::vector<long long> row_begin, value_begin;
  std::vector<int> count;
  const int* rows = nullptr;
  const double* values = nullptr;
  std::vector<double> diag;    // L_cc (1 for a unit factor)
  std::vector<double> pivot;   // weight of position c in A^{-1} = P^T L^-T D^-1 L^-1 P (D or 1)
  std::vector<int> parent;     // elimination tree: smallest off-diagonal row of column c, or -1
  std::vector<int> position;   // position[j] = row of original index j in the permuted factor
  double nnz_l = 0;            // stored entries of L with its diagonal: the cost of one solve

  void resize(int size) {
    n = size;
    row_begin.resize(size);
    value_begin.resize(size);
    count.resize(size);
    position.resize(size);
    diag.assign(size, 1.0);
    pivot.assign(size, 1.0);
  }

  void derive_tree() {
    parent.assign(n, -1);
    for (int c = 0; c < n; ++c) {
      int best = std::numeric_limits<int>::max();
      const int* r = rows + row_begin[c];
      for (int e = 0; e < count[c]; ++e)
        if (r[e] > c && r[e] < best) best = r[e];
      parent[c] = best == std::numeric_limits<int>::max() ? -1 : best;
    }
  }

  // w = L^{-1} e_pos, as (positions ascending, values). Only the tree path of pos is non-zero,
  // because the pattern of column c of L lies on the ancestors of c.
  void forward(int pos, std::vector<double>& work, std::vector<int>& path_out,
               std::vector<double>& values_out) const {
    path_out.clear();
    for (int c = pos; c != -1; c = parent[c]) path_out.push_back(c);
    work[pos] = 1.0;
    for (int c : path_out) {
      double xc = work[c] / diag[c];
      work[c] = xc;
      if (xc == 0.0) continue;
      const int* r = rows + row_begin[c];
      const double* v = values + value_begin[c];
      for (int e = 0; e < count[c]; ++e)
        if (r[e] != c) work[r[e]] -= v[e] * xc;
    }
    values_out.resize(path_out.size());
    for (size_t k = 0; k < path_out.size(); ++k) {
      values_out[k] = work[path_out[k]];
      work[path_out[k]] = 0.0;
    }
  }
};

}  // namespace

struct SparseCholesky::Impl {
  Eigen::Index n = -1, nnz = -1;
  bool ok = false;
  // Eigen backend.
  std::unique_ptr<ExposedLdlt> ldlt;
#ifdef LQ_HAVE_CHOLMOD
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  bool common_started = false;

  ~Impl() {
    if (common_started) {
      if (factor) cholmod_free_factor(&factor, &common);
      cholmod_finish(&common);
    }
  }

  static cholmod_sparse view(const Eigen::SparseMatrix<double>& A) {
    cholmod_sparse s{};
    s.nrow = static_cast<size_t>(A.rows());
    s.ncol = static_cast<size_t>(A.cols());
    s.nzmax = static_cast<size_t>(A.nonZeros());
    s.p = const_cast<int*>(A.outerIndexPtr());
    s.i = const_cast<int*>(A.innerIndexPtr());
    s.x = const_cast<double*>(A.valuePtr());
    s.stype = 1;  // symmetric, upper triangle read
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }

  void start_common() {
    if (common_started) return;
    cholmod_start(&common);
    // AUTO: simplicial for thin factors (chains, small systems), supernodal (BLAS) for wide ones.
    common.supernodal = CHOLMOD_AUTO;
    common.print = 0;
    common.error_handler = nullptr;
    common_started = true;
  }

  // The pivot ratio of CHOLMOD's factor, or none when a pivot is not positive.
  std::optional<double> cholmod_pivot_ratio() {
    if (common.status == CHOLMOD_NOT_POSDEF || factor->minor < factor->n) return std::nullopt;
    if (factor->is_super || factor->is_ll)
      return cholmod_rcond(factor, &common);  // squared for LL^T: a pivot ratio
    // Simplicial LDL^T does not stop at negative pivots: check D (first entry of each column).
    const int* p = static_cast<const int*>(factor->p);
    const double* x = static_cast<const double*>(factor->x);
    double dmin = std::numeric_limits<double>::infinity(), dmax = 0;
    for (size_t j = 0; j < factor->n; ++j) {
      dmin = std::min(dmin, x[p[j]]);
      dmax = std::max(dmax, x[p[j]]);
    }
    if (!(dmin > 0) || !std::isfinite(dmax)) return std::nullopt;
    return dmin / dmax;
  }

  // Numeric factorization by CHOLMOD, analysing A first when its pattern is new.
  std::optional<double> factorize_cholmod(const Eigen::SparseMatrix<double>& A, bool new_pattern, int& analyses) {
    start_common();
    cholmod_sparse sparse = view(A);
    if (new_pattern || !factor) {
      if (factor) cholmod_free_factor(&factor, &common);
      factor = cholmod_analyze(&sparse, &common);
      ++analyses;
      if (!factor) throw SolverError("CHOLMOD analysis failed (status " + std::to_string(common.status) + ")");
      n = A.rows();
      nnz = A.nonZeros();
    }
    int done = cholmod_factorize(&sparse, factor, &common);
    if (!done || common.status == CHOLMOD_OUT_OF_MEMORY)
      throw SolverError("CHOLMOD factorization failed (status " + std::to_string(common.status) + ")");
    return cholmod_pivot_ratio();
  }

  // The walk of CHOLMOD's factor as it is, without a copy: supernodal LL^T (each supernode a dense
  // column-major block under one row list, its first rows its own columns) or simplicial LL^T /
  // LDL^T (diagonal entry first in every column; D there for LDL^T).
  FactorWalk cholmod_walk() const {
    const int size = static_cast<int>(n);
    const int* perm = static_cast<const int*>(factor->Perm);
    FactorWalk walk;
    walk.resize(size);
    walk.values = static_cast<const double*>(factor->x);
    if (factor->is_super) {
      const int* super = static_cast<const int*>(factor->super);
      const int* pi = static_cast<const int*>(factor->pi);
      const int* px = static_cast<const int*>(factor->px);
      walk.rows = static_cast<const int*>(factor->s);
      for (size_t s = 0; s < factor->nsuper; ++s) {
        const int nsrow = pi[s + 1] - pi[s];
        for (int c = super[s]; c < super[s + 1]; ++c) {
          const int offset = c - super[s];  // the column's diagonal row within the block
          walk.row_begin[c] = static_cast<long long>(pi[s]) + offset;
          walk.value_begin[c] = static_cast<long long>(px[s]) + static_cast<long long>(offset) * nsrow + offset;
          walk.count[c] = nsrow - offset;
          walk.diag[c] = walk.values[walk.value_begin[c]];
          walk.nnz_l += walk.count[c];
        }
      }
    } else {
      const int* p = static_cast<const int*>(factor->p);
      const int* nz = static_cast<const int*>(factor->nz);
      walk.rows = static_cast<const int*>(factor->i);
      for (int c = 0; c < size; ++c) {
        walk.row_begin[c] = walk.value_begin[c] = p[c];
        walk.count[c] = nz[c];
        walk.nnz_l += nz[c];
        for (int e = p[c]; e < p[c] + nz[c]; ++e) {
          if (walk.rows[e] != c) continue;
          if (factor->is_ll)
            walk.diag[c] = walk.values[e];
          else
            walk.pivot[c] = walk.values[e];
        }
      }
    }
    for (int c = 0; c < size; ++c) walk.position[perm ? perm[c] : c] = c;
    return walk;
  }
#endif

  // Numeric factorization by Eigen, analysing A first when its pattern is new.
  std::optional<double> factorize_eigen(const Eigen::SparseMatrix<double>& A, bool new_pattern, int& analyses) {
    if (!ldlt) ldlt = std::make_unique<ExposedLdlt>();
    if (new_pattern) {
      ldlt->analyzePattern(A);
      ++analyses;
      n = A.rows();
      nnz = A.nonZeros();
    }
    ldlt->factorize(A);
    if (ldlt->info() != Eigen::Success) return std::nullopt;
    const Eigen::VectorXd& D = ldlt->vectorD();
    if (D.size() == 0) return 1.0;
    double dmin = D.minCoeff(), dmax = D.maxCoeff();
    if (!(dmin > 0) || !std::isfinite(dmax)) return std::nullopt;
    return dmin / dmax;
  }

  // Operations of one numeric factorization: the sum of the squared column counts of L.
  double flops() const {
#ifdef LQ_HAVE_CHOLMOD
    if (factor) return common.fl;
#endif
    if (!ldlt) return 0;
    const Eigen::SparseMatrix<double>& L = ldlt->raw_factor();
    double sum = 0;
    for (Eigen::Index c = 0; c < L.outerSize(); ++c) {
      const double count = 1.0 + L.outerIndexPtr()[c + 1] - L.outerIndexPtr()[c];
      sum += count * count;
    }
    return sum;
  }

  // The walk of Eigen's unit LDL^T factor.
  FactorWalk eigen_walk() const {
    const int size = static_cast<int>(n);
    const Eigen::SparseMatrix<double>& L = ldlt->raw_factor();
    FactorWalk walk;
    walk.resize(size);
    for (int c = 0; c < size; ++c) {
      walk.row_begin[c] = walk.value_begin[c] = L.outerIndexPtr()[c];
      walk.count[c] = L.outerIndexPtr()[c + 1] - L.outerIndexPtr()[c];
    }
    walk.rows = L.innerIndexPtr();
    walk.values = L.valuePtr();
    walk.nnz_l = static_cast<double>(L.nonZeros()) + size;
    const Eigen::VectorXd& D = ldlt->vectorD();
    walk.pivot.assign(D.data(), D.data() + size);
    const auto& P = ldlt->permutationP().indices();  // (P x)[P(j)] = x[j]
    for (int j = 0; j < size; ++j) walk.position[j] = P(j);
    return walk;
  }
};

SparseCholesky::SparseCholesky(Backend backend) : impl_(std::make_unique<Impl>()) {
#ifdef LQ_HAVE_CHOLMOD
  backend_ = backend == Backend::Cholmod ? Backend::Cholmod : Backend::Eigen;
#else
  backend_ = Backend::Eigen;
#endif
}

SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

bool SparseCholesky::factorize(const Eigen::SparseMatrix<double>& A_in) {
  if (A_in.rows() != A_in.cols()) throw SolverError("sparse Cholesky: matrix is not square");
  const Eigen::SparseMatrix<double>* Ap = &A_in;
  Eigen::SparseMatrix<double> compressed;
  if (!A_in.isCompressed()) {
    compressed = A_in;
    compressed.makeCompressed();
    Ap = &compressed;
  }
  const Eigen::SparseMatrix<double>& A = *Ap;
  Impl& m = *impl_;
  const bool new_pattern = A.rows() != m.n || A.nonZeros() != m.nnz;
  m.ok = false;
  pivot_ratio_ = 0;
  ++factorizations_;

  if (A.rows() == 0) {
    m.n = 0;
    m.nnz = 0;
    m.ok = true;
    pivot_ratio_ = 1;
    return true;
  }
  std::optional<double> ratio;
#ifdef LQ_HAVE_CHOLMOD
  if (backend_ == Backend::Cholmod)
    ratio = m.factorize_cholmod(A, new_pattern, analyses_);
  else
#endif
    ratio = m.factorize_eigen(A, new_pattern, analyses_);
  if (new_pattern) factorization_flops_ = m.flops();
  if (!ratio) return false;
  pivot_ratio_ = *ratio;
  m.ok = pivot_ratio_ >= singular_pivot_ratio;
  return m.ok;
}

bool SparseCholesky::supernodal() const {
#ifdef LQ_HAVE_CHOLMOD
  return backend_ == Backend::Cholmod && impl_->ok && impl_->factor && impl_->factor->is_super;
#else
  return false;
#endif
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  const Impl& m = *impl_;
  if (!m.ok) throw SolverError("sparse Cholesky: solve without a successful factorization");
  if (b.size() != m.n) throw SolverError("sparse Cholesky: right-hand side of wrong size");
  if (m.n == 0) return Eigen::VectorXd();
#ifdef LQ_HAVE_CHOLMOD
  if (backend_ == Backend::Cholmod) {
    Impl& mm = const_cast<Impl&>(m);  // CHOLMOD's common workspace is mutable state
    Eigen::VectorXd rhs = b;
    cholmod_dense B{};
    B.nrow = static_cast<size_t>(m.n);
    B.ncol = 1;
    B.nzmax = static_cast<size_t>(m.n);
    B.d = static_cast<size_t>(m.n);
    B.x = rhs.data();
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, mm.factor, &B, &mm.common);
    if (!X) throw SolverError("CHOLMOD solve failed");
    Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(X->x), m.n);
    cholmod_free_dense(&X, &mm.common);
    return x;
  }
#endif
  return m.ldlt->solve(b);
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  const Impl& m = *impl_;
  if (!m.ok) throw SolverError("sparse Cholesky: solve without a successful factorization");
  if (B.rows() != m.n) throw SolverError("sparse Cholesky: right-hand side of wrong size");
  if (m.n == 0 || B.cols() == 0) return Eigen::MatrixXd(m.n, B.cols());
#ifdef LQ_HAVE_CHOLMOD
  if (backend_ == Backend::Cholmod) {
    Impl& mm = const_cast<Impl&>(m);
    Eigen::MatrixXd rhs = B;
    cholmod_dense D{};
    D.nrow = static_cast<size_t>(m.n);
    D.ncol = static_cast<size_t>(B.cols());
    D.nzmax = D.nrow * D.ncol;
    D.d = D.nrow;
    D.x = rhs.data();
    D.xtype = CHOLMOD_REAL;
    D.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, mm.factor, &D, &mm.common);
    if (!X) throw SolverError("CHOLMOD solve failed");
    Eigen::MatrixXd x = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(X->x), m.n, B.cols());
    cholmod_free_dense(&X, &mm.common);
    return x;
  }
#endif
  return m.ldlt->solve(B);
}

namespace {

// cnt[c]: how many of the forward paths of `indices` pass through position c (= requested
// positions in c's subtree); children precede parents, so one ascending sweep accumulates it.
std::vector<int> path_counts(const FactorWalk& walk, const std::vector<int>& indices) {
  std::vector<int> cnt(walk.n, 0);
  for (int i : indices) cnt[walk.position[i]] += 1;
  for (int c = 0; c < walk.n; ++c)
    if (walk.parent[c] >= 0) cnt[walk.parent[c]] += cnt[c];
  return cnt;
}

// Two ways to the block: sparse forward paths and their products (cost ~ pairs, partly in
// GEMM), or dense solves of k unit vectors (cost ~ k * 4 nnz(L)); long thin elimination trees
// (a chain ordered by AMD) favour the latter.
bool paths_are_cheaper(const FactorWalk& walk, const std::vector<int>& cnt, int k) {
  double path_entries = 0, path_pairs = 0;
  for (int c = 0; c < walk.n; ++c) {
    path_entries += cnt[c];
    path_pairs += 0.5 * static_cast<double>(cnt[c]) * cnt[c];
  }
  const double cost_paths = 0.3 * path_pairs + 2.0 * path_entries;
  const double cost_dense = static_cast<double>(k) * (4.0 * walk.nnz_l + 2.0 * walk.n);
  const bool paths_fit = path_entries * 12.0 < 1.0e9;
  return paths_fit && !(cost_dense < cost_paths);
}

// The block by dense solves of the unit vectors, in batches.
Eigen::MatrixXd inverse_block_by_solves(const SparseCholesky& chol, int n, const std::vector<int>& indices) {
  const int k = static_cast<int>(indices.size());
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(k, k);
  const int batch = 32;
  for (int a0 = 0; a0 < k; a0 += batch) {
    int nb = std::min(batch, k - a0);
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, nb);
    for (int t = 0; t < nb; ++t) E(indices[a0 + t], t) = 1.0;
    Eigen::MatrixXd X = chol.solve(E);
    for (int t = 0; t < nb; ++t)
      for (int b = 0; b < k; ++b) S(b, a0 + t) = X(indices[b], t);
  }
  return 0.5 * (S + S.transpose());
}

// The rows of W = D^{-1/2} L^{-1} P E_I in compressed form: row c holds the pairs (a, w_a[c]) at
// begin[c]..begin[c+1].
struct PathRows {
  std::vector<long long> begin;
  std::vector<int> src;
  std::vector<double> val;
};

PathRows path_rows(const FactorWalk& walk, const std::vector<int>& indices, const std::vector<int>& cnt) {
  const int n = walk.n;
  PathRows W;
  W.begin.assign(n + 1, 0);
  for (int c = 0; c < n; ++c) W.begin[c + 1] = W.begin[c] + cnt[c];
  W.src.resize(static_cast<size_t>(W.begin[n]));
  W.val.resize(static_cast<size_t>(W.begin[n]));
  std::vector<long long> fill(W.begin.begin(), W.begin.end() - 1);
  std::vector<double> work(n, 0.0);
  std::vector<int> path;
  std::vector<double> vals;
  for (int a = 0; a < static_cast<int>(indices.size()); ++a) {
    walk.forward(walk.position[indices[a]], work, path, vals);
    for (size_t t = 0; t < path.size(); ++t) {
      int c = path[t];
      long long slot = fill[c]++;
      W.src[slot] = a;
      W.val[slot] = vals[t] / std::sqrt(walk.pivot[c]);
    }
  }
  return W;
}

// S = sum_c W[c,:]^T W[c,:]; crowded rows (the top separators every path crosses) go through
// a dense rank update, the others pair by pair. Lower triangle only, mirrored at the end.
Eigen::MatrixXd gram_of_rows(const PathRows& W, int n, int k) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(k, k);
  const int dense_row_min = std::max(16, k / 4);
  const int block_rows = 128;
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(k, block_rows);
  int in_block = 0;
  auto flush = [&]() {
    if (in_block == 0) return;
    S.selfadjointView<Eigen::Lower>().rankUpdate(block.leftCols(in_block), 1.0);
    block.leftCols(in_block).setZero();
    in_block = 0;
  };
  for (int c = 0; c < n; ++c) {
    const long long b0 = W.begin[c], b1 = W.begin[c + 1];
    if (b1 == b0) continue;
    if (b1 - b0 >= dense_row_min) {
      for (long long e = b0; e < b1; ++e) block(W.src[e], in_block) = W.val[e];
      if (++in_block == block_rows) flush();
      continue;
    }
    for (long long e = b0; e < b1; ++e)
      for (long long f = b0; f < b1; ++f) {
        int ra = W.src[e], rb = W.src[f];
        if (ra >= rb) S(ra, rb) += W.val[e] * W.val[f];
      }
  }
  flush();
  S.triangularView<Eigen::StrictlyUpper>() = S.transpose();
  return S;
}

}  // namespace

Eigen::MatrixXd SparseCholesky::inverse_block(const std::vector<int>& indices) {
  Impl& m = *impl_;
  if (!m.ok) throw SolverError("sparse Cholesky: inverse_block without a successful factorization");
  const int n = static_cast<int>(m.n);
  const int k = static_cast<int>(indices.size());
  for (int a = 0; a < k; ++a)
    if (indices[a] < 0 || indices[a] >= n) throw SolverError("inverse_block: index out of range");
  if (k == 0) return Eigen::MatrixXd(0, 0);
#ifdef LQ_HAVE_CHOLMOD
  FactorWalk walk = backend_ == Backend::Cholmod ? m.cholmod_walk() : m.eigen_walk();
#else
  FactorWalk walk = m.eigen_walk();
#endif
  walk.derive_tree();
  const std::vector<int> cnt = path_counts(walk, indices);
  if (!paths_are_cheaper(walk, cnt, k)) return inverse_block_by_solves(*this, n, indices);
  return gram_of_rows(path_rows(walk, indices, cnt), n, k);
}

}  // namespace lq
