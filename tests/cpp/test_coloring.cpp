// Colourings that compress sparse derivatives: every nonzero must be read back exactly from the
// compressed matrix, on random patterns and on patterns whose best colouring is known.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <set>

#include "crutchgait/transcription/coloring.hpp"

using namespace crutchgait::transcription;

namespace {

SparsityPattern randomPattern(std::size_t rows, std::size_t cols, double density, unsigned seed,
                              bool symmetric) {
  std::mt19937 rng(seed);
  // Symmetric patterns keep their diagonal more often (as Hessians do): probability about twice the density.
  std::bernoulli_distribution keep(density), keep_diagonal(std::min(1.0, 2.0 * density));
  std::set<std::pair<std::size_t, std::size_t>> entries;
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = symmetric ? i : 0; j < cols; ++j)
      if (symmetric && i == j ? keep_diagonal(rng) : keep(rng)) {
        entries.insert({i, j});
        if (symmetric) entries.insert({j, i});
      }
  SparsityPattern p{rows, cols, {}, {}};
  for (const auto& [i, j] : entries) p.rows.push_back(i), p.cols.push_back(j);
  return p;
}

/// Values for the pattern (symmetric ones mirrored), compressed by the colouring, read back, compared.
void checkRecovery(const SparsityPattern& p, const CompressedPattern& c, bool symmetric, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p.row_count), static_cast<Eigen::Index>(p.col_count));
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    if (symmetric && p.rows[k] > p.cols[k]) continue;
    a(p.rows[k], p.cols[k]) = u(rng);
    if (symmetric) a(p.cols[k], p.rows[k]) = a(p.rows[k], p.cols[k]);
  }
  Eigen::MatrixXd seeds = Eigen::MatrixXd::Zero(a.cols(), static_cast<Eigen::Index>(c.color_count));
  REQUIRE(c.color.size() == p.col_count);
  for (std::size_t j = 0; j < p.col_count; ++j) seeds(j, c.color[j]) = 1.0;
  const Eigen::MatrixXd compressed = a * seeds;
  REQUIRE(c.source_row.size() == p.rows.size());
  for (std::size_t k = 0; k < p.rows.size(); ++k)
    CHECK(compressed(c.source_row[k], c.source_color[k]) == a(p.rows[k], p.cols[k]));
}

}  // namespace

TEST_CASE("column compression recovers every Jacobian nonzero of random patterns") {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const SparsityPattern p = randomPattern(5 + seed * 3, 4 + seed * 2, 0.05 + 0.02 * seed, seed, false);
    const CompressedPattern c = compressColumns(p);
    checkRecovery(p, c, false, seed);
    CHECK(c.color_count <= p.col_count);
  }
}

TEST_CASE("star colouring recovers every Hessian nonzero of random symmetric patterns") {
  for (unsigned seed = 0; seed < 30; ++seed) {
    const std::size_t n = 3 + seed * 2;
    const SparsityPattern p = randomPattern(n, n, 0.03 + 0.01 * seed, 100 + seed, true);
    const CompressedPattern c = compressSymmetric(p);
    checkRecovery(p, c, true, seed);
    CHECK(c.color_count <= n);
  }
}

TEST_CASE("star colouring needs two colours for an arrowhead, column compression needs one per column") {
  // One variable coupled to every other (like a time variable): its column shares a row with all.
  const std::size_t n = 12;
  SparsityPattern p{n, n, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    p.rows.push_back(i), p.cols.push_back(i);
    if (i > 0) p.rows.push_back(0), p.cols.push_back(i), p.rows.push_back(i), p.cols.push_back(0);
  }
  const CompressedPattern star = compressSymmetric(p);
  CHECK(star.color_count == 2);
  checkRecovery(p, star, true, 7);
  CHECK(compressColumns(p).color_count == n);
}

TEST_CASE("colourings reject malformed patterns with the offending entry") {
  SparsityPattern outside{3, 3, {0, 3}, {0, 1}};
  CHECK_THROWS_WITH_AS(compressColumns(outside), doctest::Contains("(3, 1) outside 3 x 3"),
                       std::invalid_argument);
  SparsityPattern lopsided{3, 3, {0, 1}, {1, 1}};
  CHECK_THROWS_WITH_AS(compressSymmetric(lopsided), doctest::Contains("(0, 1) is listed but (1, 0) is not"),
                       std::invalid_argument);
  SparsityPattern rectangular{3, 4, {}, {}};
  CHECK_THROWS_WITH_AS(compressSymmetric(rectangular), doctest::Contains("not square"),
                       std::invalid_argument);
}
