// Numerical rank of the columns of a sparse matrix, and which columns depend on earlier ones, by
// SuiteSparseQR (Davis 2011, ACM TOMS 38(1):8) with its rank detection (Heath 1982, SIAM J. Sci. Stat.
// Comput. 3(2):223): the columns are factorized in their given order; a column whose norm after the
// Householder reflections of the earlier columns is at most the tolerance is dead (a combination of earlier
// columns, up to the tolerance) and leaves no pivot in R. Private to the nlp layer (the SuiteSparse headers
// stay in column_rank.cpp).
#pragma once

#include <Eigen/SparseCore>
#include <utility>
#include <vector>

namespace crutchgait::nlp {

struct ColumnRank {
  int rank = 0;
  double largest_column_norm = 0.0;
  int largest_column = -1;  ///< where it is (-1 without columns)
  double tolerance = 0.0;   ///< absolute: relative tolerance x largest column norm
  std::vector<int> dead;    ///< the dependent columns, in column order
  std::vector<int> live;    ///< the pivot columns, in column order (live[i] has its pivot in row i of R)
  Eigen::SparseMatrix<double> r;  ///< R of A = Q R (columns in A's order; rank rows)
};

/// Factorizes `a` (columns in their given order, no fill-reducing permutation, so a dead column depends on
/// earlier columns only). `relative_tolerance` x the largest column norm is SuiteSparseQR's tolerance.
/// Throws std::runtime_error when SuiteSparseQR fails (e.g. out of memory).
ColumnRank columnRank(const Eigen::SparseMatrix<double>& a, double relative_tolerance);

/// For dead column `column`: the coefficients c of the earlier live columns with a(:, column) = sum c_i
/// a(:, live_i) up to the dropped part (at most the tolerance), as (column, coefficient) pairs; exact zeros
/// left out. From R by back substitution: R(0:k, live before column) c = R(0:k, column).
std::vector<std::pair<int, double>> earlierCombination(const ColumnRank& rank, int column);

}  // namespace crutchgait::nlp
