// A bounds-checked window on the outputs of a node or endpoint function. These functions run only while
// their tape is recorded (once per phase), so the check costs nothing when the NLP is evaluated; it turns a
// write past the end, which would corrupt the heap through a plain Eigen vector, into a ProblemError naming
// the function, the index and the size.
#pragma once

#include <Eigen/Core>
#include <string>

#include "crutchgait/ocp/problem_error.hpp"

namespace crutchgait::ocp {

template <class S>
using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

/// Throws the ProblemError of a write of `what` ("index 5") outside a view of `size` entries at `offset`
/// of the `total` entries named `entries`, by the function named `*writer`.
[[noreturn]] void throwOutputRangeError(const std::string* writer, const std::string& entries,
                                        Eigen::Index offset, Eigen::Index size, Eigen::Index total,
                                        const std::string& what);

template <class S>
class OutputView {
 public:
  using Index = Eigen::Index;

  /// A view of all of `values`; `entries` names them ("path"), `writer` points at the name of the function
  /// writing them (kept up to date by the caller).
  OutputView(Vector<S>& values, std::string entries, const std::string* writer)
      : values_(&values), entries_(std::move(entries)), writer_(writer), size_(values.size()) {}
  OutputView(const OutputView&) = default;
  /// Views are not rebound: assigning writes values (see below).
  OutputView& operator=(const OutputView&) = delete;

  Index size() const { return size_; }
  S& operator[](Index i) const { return (*values_)[offset_ + checked(i)]; }
  S& operator()(Index i) const { return (*this)[i]; }

  OutputView segment(Index start, Index count) const {
    if (start < 0 || count < 0 || start + count > size_)
      fail("entries " + std::to_string(start) + ".." + std::to_string(start + count - 1));
    OutputView part(*this);
    part.offset_ += start;
    part.size_ = count;
    return part;
  }
  OutputView head(Index count) const { return segment(0, count); }
  OutputView tail(Index count) const { return segment(size_ - count, count); }

  /// Writes a whole vector expression of the view's size.
  template <class Derived>
  const OutputView& operator=(const Eigen::MatrixBase<Derived>& values) const {
    if (values.size() != size_) fail(std::to_string(values.size()) + " values");
    values_->segment(offset_, size_) = values;
    return *this;
  }

 private:
  Index checked(Index i) const {
    if (i < 0 || i >= size_) fail("index " + std::to_string(i));
    return i;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throwOutputRangeError(writer_, entries_, offset_, size_, values_->size(), what);
  }

  Vector<S>* values_;
  std::string entries_;
  const std::string* writer_;
  Index offset_ = 0, size_ = 0;
};

}  // namespace crutchgait::ocp
