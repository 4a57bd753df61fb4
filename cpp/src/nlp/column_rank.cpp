#include "column_rank.hpp"

#include <SuiteSparseQR.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "single_threaded_blas.hpp"

namespace crutchgait::nlp {
namespace {

using Long = SuiteSparse_long;

/// CHOLMOD's workspace for the lifetime of one factorization (its long-integer interface, as
/// SuiteSparseQR<double> uses).
class CholmodWorkspace {
 public:
  CholmodWorkspace() {
    cholmod_l_start(&common_);
    common_.print = 0;  // errors come back as exceptions, not as lines on stderr
  }
  ~CholmodWorkspace() { cholmod_l_finish(&common_); }
  CholmodWorkspace(const CholmodWorkspace&) = delete;
  CholmodWorkspace& operator=(const CholmodWorkspace&) = delete;
  cholmod_common* get() { return &common_; }

 private:
  cholmod_common common_{};
};

/// A CHOLMOD copy of a compressed column-major Eigen matrix, freed with the workspace's allocator.
class CholmodSparse {
 public:
  CholmodSparse(const Eigen::SparseMatrix<double>& a, cholmod_common* common) : common_(common) {
    matrix_ = cholmod_l_allocate_sparse(a.rows(), a.cols(), a.nonZeros(), /*sorted=*/1, /*packed=*/1,
                                        /*stype=*/0, CHOLMOD_REAL, common);
    if (!matrix_) throw std::runtime_error("SuiteSparseQR: cannot allocate the active-row matrix");
    auto* p = static_cast<Long*>(matrix_->p);
    auto* i = static_cast<Long*>(matrix_->i);
    auto* x = static_cast<double*>(matrix_->x);
    for (Eigen::Index c = 0; c <= a.cols(); ++c) p[c] = a.outerIndexPtr()[c];
    std::copy(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), i);
    std::copy(a.valuePtr(), a.valuePtr() + a.nonZeros(), x);
  }
  ~CholmodSparse() { cholmod_l_free_sparse(&matrix_, common_); }
  CholmodSparse(const CholmodSparse&) = delete;
  CholmodSparse& operator=(const CholmodSparse&) = delete;
  cholmod_sparse* get() { return matrix_; }
  cholmod_sparse** address() { return &matrix_; }

 private:
  cholmod_sparse* matrix_ = nullptr;
  cholmod_common* common_;
};

/// An owned CHOLMOD sparse result (R), copied into Eigen.
Eigen::SparseMatrix<double> toEigen(const cholmod_sparse& m) {
  const auto* p = static_cast<const Long*>(m.p);
  const auto* i = static_cast<const Long*>(m.i);
  const auto* x = static_cast<const double*>(m.x);
  const auto* nz = static_cast<const Long*>(m.nz);
  std::vector<Eigen::Triplet<double>> entries;
  for (Long c = 0; c < static_cast<Long>(m.ncol); ++c) {
    const Long end = m.packed ? p[c + 1] : p[c] + nz[c];
    for (Long k = p[c]; k < end; ++k)
      if (x[k] != 0.0) entries.emplace_back(static_cast<int>(i[k]), static_cast<int>(c), x[k]);
  }
  Eigen::SparseMatrix<double> out(static_cast<Eigen::Index>(m.nrow), static_cast<Eigen::Index>(m.ncol));
  out.setFromTriplets(entries.begin(), entries.end());
  return out;
}

/// Sets the largest column norm and its column.
void findLargestColumn(const Eigen::SparseMatrix<double>& a, ColumnRank& out) {
  for (Eigen::Index c = 0; c < a.outerSize(); ++c) {
    const double norm = a.col(c).norm();
    if (norm <= out.largest_column_norm) continue;
    out.largest_column_norm = norm;
    out.largest_column = static_cast<int>(c);
  }
}

/// The rows of R are the pivots in column order ("squeezed" R of a fixed ordering): a column is live when
/// it reaches the next row of R, dead when all its entries lie in rows of earlier pivots.
void classifyColumns(ColumnRank& out) {
  int next_row = 0;
  for (Eigen::Index c = 0; c < out.r.cols(); ++c) {
    int last_row = -1;
    for (Eigen::SparseMatrix<double>::InnerIterator it(out.r, c); it; ++it)
      last_row = std::max(last_row, static_cast<int>(it.row()));
    if (last_row >= next_row) {
      if (last_row != next_row)
        throw std::runtime_error("SuiteSparseQR: column " + std::to_string(c) + " of R reaches row " +
                                 std::to_string(last_row) + ", expected its pivot in row " +
                                 std::to_string(next_row));
      out.live.push_back(static_cast<int>(c));
      ++next_row;
    } else {
      out.dead.push_back(static_cast<int>(c));
    }
  }
  if (next_row != out.rank)
    throw std::runtime_error("SuiteSparseQR: rank " + std::to_string(out.rank) + " but " +
                             std::to_string(next_row) + " pivot columns in R");
}

}  // namespace

ColumnRank columnRank(const Eigen::SparseMatrix<double>& a_in, double relative_tolerance) {
  Eigen::SparseMatrix<double> a = a_in;
  a.makeCompressed();
  ColumnRank out;
  findLargestColumn(a, out);
  out.tolerance = relative_tolerance * std::max(out.largest_column_norm, 1e-300);
  if (a.cols() == 0) return out;
  useSingleThreadedBlas();
  CholmodWorkspace workspace;
  CholmodSparse matrix(a, workspace.get());
  cholmod_sparse* r = nullptr;
  Long* permutation = nullptr;
  const Long rank = SuiteSparseQR<double>(SPQR_ORDERING_FIXED, out.tolerance, /*econ=*/0, matrix.get(), &r,
                                          &permutation, workspace.get());
  bool identity = true;
  for (Eigen::Index c = 0; permutation && c < a.cols(); ++c) identity = identity && permutation[c] == c;
  if (permutation) cholmod_l_free(a.cols(), sizeof(Long), permutation, workspace.get());
  const int status = workspace.get()->status;
  if (rank < 0 || !r || !identity) {
    cholmod_l_free_sparse(&r, workspace.get());
    throw std::runtime_error(identity ? "SuiteSparseQR failed (CHOLMOD status " + std::to_string(status) + ")"
                                      : "SuiteSparseQR permuted the columns of a fixed ordering");
  }
  out.rank = static_cast<int>(rank);
  out.r = toEigen(*r);
  cholmod_l_free_sparse(&r, workspace.get());
  classifyColumns(out);
  return out;
}

std::vector<std::pair<int, double>> earlierCombination(const ColumnRank& rank, int column) {
  const int k = static_cast<int>(std::lower_bound(rank.live.begin(), rank.live.end(), column) -
                                 rank.live.begin());  // live columns before `column`
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
  for (Eigen::SparseMatrix<double>::InnerIterator it(rank.r, column); it; ++it)
    if (it.row() < k) c[it.row()] = it.value();
  for (int i = k - 1; i >= 0; --i) {
    if (c[i] == 0.0) continue;
    double diagonal = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(rank.r, rank.live[i]); it; ++it)
      if (it.row() == i) diagonal = it.value();
    c[i] /= diagonal;
    for (Eigen::SparseMatrix<double>::InnerIterator it(rank.r, rank.live[i]); it; ++it)
      if (it.row() < i) c[it.row()] -= it.value() * c[i];
  }
  std::vector<std::pair<int, double>> out;
  for (int i = 0; i < k; ++i)
    if (c[i] != 0.0) out.emplace_back(rank.live[i], c[i]);
  return out;
}

}  // namespace crutchgait::nlp
