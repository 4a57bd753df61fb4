// Graph colourings that compress sparse derivatives: columns of one colour are seeded together in one
// forward direction, and every nonzero is read back from the compressed result.
#pragma once

#include <cstddef>
#include <vector>

namespace crutchgait::transcription {

/// A sparsity pattern: entry k is (rows[k], cols[k]).
struct SparsityPattern {
  std::size_t row_count = 0, col_count = 0;
  std::vector<std::size_t> rows, cols;
};

/// A colouring of the columns, and for every nonzero k where to read it in the compressed matrix
/// C = A S (S the seed matrix of the colours): C(source_row[k], source_color[k]).
struct CompressedPattern {
  std::vector<std::size_t> color;  ///< per column
  std::size_t color_count = 0;
  std::vector<std::size_t> source_row, source_color;  ///< per nonzero
};

/// Columns that share no row get one colour (greedy colouring of the column intersection graph, i.e. a
/// partial distance-2 colouring of the bipartite graph); every nonzero A(i, j) is C(i, colour(j)).
CompressedPattern compressColumns(const SparsityPattern& pattern);

/// Star colouring of a symmetric pattern (Gebremedhin, Manne & Pothen 2005, Algorithm 4.1): adjacent
/// columns differ and every path on four vertices uses at least three colours, so each nonzero H(i, j)
/// is C(i, colour(j)) or, by symmetry, C(j, colour(i)). Typically needs far fewer colours than
/// compressColumns on a Hessian whose dense block couples to many otherwise independent variables.
/// The pattern must be square and symmetric (both triangles listed); throws std::invalid_argument if not.
CompressedPattern compressSymmetric(const SparsityPattern& pattern);

}  // namespace crutchgait::transcription
