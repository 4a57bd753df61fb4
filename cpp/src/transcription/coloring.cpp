#include "crutchgait/transcription/coloring.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace crutchgait::transcription {

namespace {

constexpr std::size_t kUncolored = static_cast<std::size_t>(-1);
using AdjacencyLists = std::vector<std::vector<std::size_t>>;

void checkEntries(const SparsityPattern& p) {
  if (p.rows.size() != p.cols.size())
    throw std::invalid_argument("sparsity pattern: " + std::to_string(p.rows.size()) + " rows but " +
                                std::to_string(p.cols.size()) + " columns listed");
  for (std::size_t k = 0; k < p.rows.size(); ++k)
    if (p.rows[k] >= p.row_count || p.cols[k] >= p.col_count)
      throw std::invalid_argument("sparsity pattern: entry (" + std::to_string(p.rows[k]) + ", " +
                                  std::to_string(p.cols[k]) + ") outside " + std::to_string(p.row_count) +
                                  " x " + std::to_string(p.col_count));
}

/// Marks colour `c` as forbidden for the vertex `stamp` (grown as needed).
void forbid(std::vector<std::size_t>& forbidden, std::size_t c, std::size_t stamp) {
  if (c >= forbidden.size()) forbidden.resize(c + 1, kUncolored);
  forbidden[c] = stamp;
}

/// The smallest colour not marked with `stamp` in `forbidden` (grown as needed).
std::size_t smallestAllowed(std::vector<std::size_t>& forbidden, std::size_t stamp) {
  std::size_t c = 0;
  while (c < forbidden.size() && forbidden[c] == stamp) ++c;
  if (c == forbidden.size()) forbidden.push_back(kUncolored);
  return c;
}

std::size_t countColors(const std::vector<std::size_t>& color) {
  std::size_t count = 0;
  for (std::size_t c : color) count = std::max(count, c + 1);
  return count;
}

}  // namespace

CompressedPattern compressColumns(const SparsityPattern& pattern) {
  checkEntries(pattern);
  AdjacencyLists columns_of_row(pattern.row_count), rows_of_column(pattern.col_count);
  for (std::size_t k = 0; k < pattern.rows.size(); ++k) {
    columns_of_row[pattern.rows[k]].push_back(pattern.cols[k]);
    rows_of_column[pattern.cols[k]].push_back(pattern.rows[k]);
  }
  CompressedPattern out;
  out.color.assign(pattern.col_count, kUncolored);
  std::vector<std::size_t> forbidden;
  for (std::size_t j = 0; j < pattern.col_count; ++j) {
    for (std::size_t i : rows_of_column[j])
      for (std::size_t k : columns_of_row[i])
        if (out.color[k] != kUncolored) forbid(forbidden, out.color[k], j);
    out.color[j] = smallestAllowed(forbidden, j);
  }
  out.color_count = countColors(out.color);
  out.source_row = pattern.rows;
  for (std::size_t j : pattern.cols) out.source_color.push_back(out.color[j]);
  return out;
}

namespace {

/// Gebremedhin, Manne & Pothen (2005), Algorithm 4.1: v may not take the colour of a neighbour, nor of a
/// vertex two steps away through an uncoloured neighbour, nor a colour that would close a two-coloured
/// path on four vertices.
std::vector<std::size_t> starColoring(const AdjacencyLists& neighbours) {
  const std::size_t n = neighbours.size();
  std::vector<std::size_t> color(n, kUncolored), forbidden;
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t w : neighbours[v]) {
      if (color[w] != kUncolored) forbid(forbidden, color[w], v);
      for (std::size_t x : neighbours[w]) {
        if (x == v || color[x] == kUncolored) continue;
        if (color[w] == kUncolored) {
          forbid(forbidden, color[x], v);
          continue;
        }
        for (std::size_t y : neighbours[x])
          if (y != w && color[y] == color[w]) {
            forbid(forbidden, color[x], v);
            break;
          }
      }
    }
    color[v] = smallestAllowed(forbidden, v);
  }
  return color;
}

}  // namespace

CompressedPattern compressSymmetric(const SparsityPattern& pattern) {
  checkEntries(pattern);
  const std::size_t n = pattern.row_count;
  if (pattern.col_count != n)
    throw std::invalid_argument("symmetric pattern: " + std::to_string(n) + " x " +
                                std::to_string(pattern.col_count) + " is not square");
  AdjacencyLists structure(n), neighbours(n);  // structure includes the diagonal
  for (std::size_t k = 0; k < pattern.rows.size(); ++k) {
    structure[pattern.rows[k]].push_back(pattern.cols[k]);
    if (pattern.rows[k] != pattern.cols[k]) neighbours[pattern.rows[k]].push_back(pattern.cols[k]);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : neighbours[i])
      if (std::find(neighbours[j].begin(), neighbours[j].end(), i) == neighbours[j].end())
        throw std::invalid_argument("symmetric pattern: (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is listed but (" + std::to_string(j) + ", " + std::to_string(i) +
                                    ") is not");
  CompressedPattern out;
  out.color = starColoring(neighbours);
  out.color_count = countColors(out.color);
  // C(i, c) holds H(i, j) alone when j is the only column of colour c in row i's structure.
  const auto alone = [&](std::size_t i, std::size_t j) {
    for (std::size_t k : structure[i])
      if (k != j && out.color[k] == out.color[j]) return false;
    return true;
  };
  for (std::size_t k = 0; k < pattern.rows.size(); ++k) {
    const std::size_t i = pattern.rows[k], j = pattern.cols[k];
    if (alone(i, j)) {
      out.source_row.push_back(i);
      out.source_color.push_back(out.color[j]);
    } else if (alone(j, i)) {
      out.source_row.push_back(j);
      out.source_color.push_back(out.color[i]);
    } else {
      throw std::logic_error("star colouring: H(" + std::to_string(i) + ", " + std::to_string(j) +
                             ") cannot be recovered");
    }
  }
  return out;
}

}  // namespace crutchgait::transcription
