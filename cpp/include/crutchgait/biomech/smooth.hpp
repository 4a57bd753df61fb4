// Smooth (C-infinity) replacements for the switches of contact and muscle laws, templated on the scalar so
// CppAD can tape them without branching on scalar values. Each takes its smoothing constant explicitly;
// the error each introduces relative to the exact switch is stated next to it.
#pragma once

#include <cmath>

namespace crutchgait::biomech::smooth {

/// |x| ≈ sqrt(x² + ε²). Always ≥ |x|; error ≤ ε (at x = 0), ≈ ε²/(2|x|) for |x| ≫ ε.
template <class S>
S abs(const S& x, double eps) {
  using std::sqrt;
  return sqrt(x * x + eps * eps);
}

/// max(0, x) ≈ (x + sqrt(x² + ε²))/2. Strictly positive; error ≤ ε/2 (at x = 0), ≈ ε²/(4|x|) for |x| ≫ ε.
template <class S>
S positivePart(const S& x, double eps) {
  using std::sqrt;
  return 0.5 * (x + sqrt(x * x + eps * eps));
}

/// d/dx positivePart(x, ε) = (1 + x/sqrt(x² + ε²))/2, in (0, 1); used for exact time derivatives.
template <class S>
S positivePartSlope(const S& x, double eps) {
  using std::sqrt;
  return 0.5 * (1.0 + x / sqrt(x * x + eps * eps));
}

/// max(a, b) ≈ (a + b + sqrt((a − b)² + ε²))/2. Error ≤ ε/2 (at a = b), ≈ ε²/(4|a − b|) away from it.
template <class S>
S max(const S& a, const S& b, double eps) {
  using std::sqrt;
  const S d = a - b;
  return 0.5 * (a + b + sqrt(d * d + eps * eps));
}

/// min(a, b) ≈ (a + b − sqrt((a − b)² + ε²))/2. Error ≤ ε/2 (at a = b), ≈ ε²/(4|a − b|) away from it.
template <class S>
S min(const S& a, const S& b, double eps) {
  using std::sqrt;
  const S d = a - b;
  return 0.5 * (a + b - sqrt(d * d + eps * eps));
}

/// Heaviside step H(x) ≈ (1 + tanh(x/w))/2, w = transition half-width. Error < 0.12 for |x| < w,
/// < 1.8e-2 at |x| = 2w, < 3.4e-4 at |x| = 4w (= e^{-2|x|/w} asymptotically).
template <class S>
S step(const S& x, double width) {
  using std::tanh;
  return 0.5 + 0.5 * tanh(x / width);
}

/// x^{3/2} for x > 0 written as x·sqrt(x) (CppAD's pow would tape log/exp and fail at x = 0).
template <class S>
S pow1p5(const S& x) {
  using std::sqrt;
  return x * sqrt(x);
}

}  // namespace crutchgait::biomech::smooth
