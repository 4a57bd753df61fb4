#include "crutchgait/transcription/compiled_tape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace crutchgait::transcription {

namespace {

namespace graph = CppAD::graph;

enum Op : std::uint8_t {
  kAbs,
  kAcos,
  kAcosh,
  kAdd,
  kAsin,
  kAsinh,
  kAtan,
  kAtanh,
  kAzmul,
  kCexpEq,
  kCexpLe,
  kCexpLt,
  kCos,
  kCosh,
  kDiv,
  kErf,
  kErfc,
  kExp,
  kExpm1,
  kLog1p,
  kLog,
  kMul,
  kNeg,
  kPow,
  kSign,
  kSin,
  kSinh,
  kSqrt,
  kSub,
  kSum,
  kTan,
  kTanh
};

/// Our instruction for a CppAD graph operator with one result; -1 for comparisons (no result, only
/// CppAD's compare-change bookkeeping); throws for operators the interpreter does not run.
int instructionFor(graph::graph_op_enum op) {
  switch (op) {
    case graph::abs_graph_op:
      return kAbs;
    case graph::acos_graph_op:
      return kAcos;
    case graph::acosh_graph_op:
      return kAcosh;
    case graph::add_graph_op:
      return kAdd;
    case graph::asin_graph_op:
      return kAsin;
    case graph::asinh_graph_op:
      return kAsinh;
    case graph::atan_graph_op:
      return kAtan;
    case graph::atanh_graph_op:
      return kAtanh;
    case graph::azmul_graph_op:
      return kAzmul;
    case graph::cexp_eq_graph_op:
      return kCexpEq;
    case graph::cexp_le_graph_op:
      return kCexpLe;
    case graph::cexp_lt_graph_op:
      return kCexpLt;
    case graph::cos_graph_op:
      return kCos;
    case graph::cosh_graph_op:
      return kCosh;
    case graph::div_graph_op:
      return kDiv;
    case graph::erf_graph_op:
      return kErf;
    case graph::erfc_graph_op:
      return kErfc;
    case graph::exp_graph_op:
      return kExp;
    case graph::expm1_graph_op:
      return kExpm1;
    case graph::log1p_graph_op:
      return kLog1p;
    case graph::log_graph_op:
      return kLog;
    case graph::mul_graph_op:
      return kMul;
    case graph::neg_graph_op:
      return kNeg;
    case graph::pow_graph_op:
      return kPow;
    case graph::sign_graph_op:
      return kSign;
    case graph::sin_graph_op:
      return kSin;
    case graph::sinh_graph_op:
      return kSinh;
    case graph::sqrt_graph_op:
      return kSqrt;
    case graph::sub_graph_op:
      return kSub;
    case graph::sum_graph_op:
      return kSum;
    case graph::tan_graph_op:
      return kTan;
    case graph::tanh_graph_op:
      return kTanh;
    case graph::comp_eq_graph_op:
    case graph::comp_le_graph_op:
    case graph::comp_lt_graph_op:
    case graph::comp_ne_graph_op:
      return -1;
    default:
      break;
  }
  throw std::invalid_argument("compiled tape: CppAD operator '" +
                              std::string(CppAD::local::graph::op_enum2name[op]) +
                              "' is not supported (atomic and discrete functions and print are not)");
}

/// CppAD's sign (NaN gives -1).
double sign(double x) {
  return x > 0.0 ? 1.0 : x == 0.0 ? 0.0 : -1.0;
}

/// CppAD writes node 0 for a value made by an operator its graph form lacks (release builds skip the
/// assertion), so an argument 0, or one not yet computed, means the graph does not describe the tape.
void checkNode(std::size_t node, std::size_t computed) {
  if (node == 0 || node >= computed)
    throw std::invalid_argument("compiled tape: CppAD's graph of the tape refers to node " +
                                std::to_string(node) + " (of " + std::to_string(computed) +
                                " computed): the tape holds an operator CppAD's graph form does not have");
}

/// One operation as read from the graph, with its arguments as graph nodes.
struct GraphOperation {
  std::uint8_t op;
  std::vector<std::size_t> args;
};

template <class F>
void unary(std::uint32_t n, double* out, const double* r, const std::uint32_t* a, F f) {
  for (std::uint32_t i = 0; i < n; ++i) out[i] = f(r[a[i]]);
}

template <class F>
void binary(std::uint32_t n, double* out, const double* r, const std::uint32_t* a, const std::uint32_t* b,
            F f) {
  for (std::uint32_t i = 0; i < n; ++i) out[i] = f(r[a[i]], r[b[i]]);
}

template <class Compare>
void conditional(std::uint32_t n, double* out, const double* r, const std::uint32_t* a,
                 const std::uint32_t* b, const std::uint32_t* c, const std::uint32_t* d, Compare compare) {
  for (std::uint32_t i = 0; i < n; ++i) out[i] = compare(r[a[i]], r[b[i]]) ? r[c[i]] : r[d[i]];
}

}  // namespace

CompiledTape::CompiledTape(CppAD::ADFun<double>& f) {
  CppAD::cpp_graph g;
  f.to_graph(g);
  dynamics_ = g.n_dynamic_ind_get();
  inputs_ = g.n_variable_ind_get();
  const std::size_t constants = g.constant_vec_size();
  // Node numbering of CppAD graphs: 0 unused, then dynamics, inputs, constants, operator results.
  first_result_ = static_cast<std::uint32_t>(1 + dynamics_ + inputs_ + constants);
  std::vector<GraphOperation> graph_ops;
  std::vector<std::size_t> level(first_result_, 0);
  CppAD::cpp_graph::const_iterator itr;
  for (std::size_t k = 0; k < g.operator_vec_size(); ++k) {
    // Advancing the iterator decodes the next operator, so it must never step past the last one.
    if (k == 0)
      itr = g.begin();
    else
      ++itr;
    const auto value = *itr;
    const int op = instructionFor(value.op_enum);
    if (op < 0) continue;
    if (value.n_result != 1) throw std::logic_error("compiled tape: an operator with more than one result");
    const auto& args = *value.arg_node_ptr;
    GraphOperation operation{static_cast<std::uint8_t>(op), {args.data(), args.data() + args.size()}};
    std::size_t deepest = 0;
    for (std::size_t arg : operation.args) {
      checkNode(arg, level.size());
      deepest = std::max(deepest, level[arg]);
    }
    level.push_back(deepest + 1);
    graph_ops.push_back(std::move(operation));
  }
  operations_ = graph_ops.size();
  if (first_result_ + operations_ > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("compiled tape: " + std::to_string(operations_) +
                                " operations are more than 32-bit register numbers address");

  // Execution order: by level, then by kind; stable, so ties keep CppAD's order.
  std::vector<std::uint32_t> order(operations_);
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto key = [&](std::uint32_t k) { return std::make_pair(level[first_result_ + k], graph_ops[k].op); };
  std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return key(x) < key(y); });
  std::vector<std::uint32_t> register_of(first_result_ + operations_);
  for (std::uint32_t k = 0; k < first_result_; ++k) register_of[k] = k;
  for (std::uint32_t slot = 0; slot < operations_; ++slot)
    register_of[first_result_ + order[slot]] = first_result_ + slot;

  a_.assign(operations_, 0), b_.assign(operations_, 0), c_.assign(operations_, 0), d_.assign(operations_, 0);
  for (std::uint32_t slot = 0; slot < operations_; ++slot) {
    const GraphOperation& operation = graph_ops[order[slot]];
    if (operation.op == kSum) {
      c_[slot] = static_cast<std::uint32_t>(sum_terms_.size());
      d_[slot] = static_cast<std::uint32_t>(operation.args.size());
      for (std::size_t arg : operation.args) sum_terms_.push_back(register_of[arg]);
    } else {
      std::vector<std::uint32_t>* slots[] = {&a_, &b_, &c_, &d_};
      for (std::size_t i = 0; i < operation.args.size(); ++i)
        (*slots[i])[slot] = register_of[operation.args[i]];
    }
    if (groups_.empty() || key(order[groups_.back().begin]) != key(order[slot]))
      groups_.push_back({operation.op, slot, slot});
    groups_.back().end = slot + 1;
  }
  if (sum_terms_.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("compiled tape: too many summands for 32-bit indices");
  for (std::size_t k = 0; k < g.dependent_vec_size(); ++k) {
    checkNode(g.dependent_vec_get(k), register_of.size());
    outputs_.push_back(register_of[g.dependent_vec_get(k)]);
  }
  registers_.assign(first_result_ + operations_, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < constants; ++k) registers_[1 + dynamics_ + inputs_ + k] = g.constant_vec_get(k);
}

void CompiledTape::evaluate(const double* dynamic, const double* x, double* y) {
  double* r = registers_.data();
  std::copy(dynamic, dynamic + dynamics_, r + 1);
  std::copy(x, x + inputs_, r + 1 + dynamics_);
  for (const Group& group : groups_) {
    const std::uint32_t n = group.end - group.begin;
    double* out = r + first_result_ + group.begin;
    const std::uint32_t *a = a_.data() + group.begin, *b = b_.data() + group.begin;
    const std::uint32_t *c = c_.data() + group.begin, *d = d_.data() + group.begin;
    switch (group.op) {
      case kAdd:
        binary(n, out, r, a, b, [](double u, double v) { return u + v; });
        break;
      case kSub:
        binary(n, out, r, a, b, [](double u, double v) { return u - v; });
        break;
      case kMul:
        binary(n, out, r, a, b, [](double u, double v) { return u * v; });
        break;
      case kDiv:
        binary(n, out, r, a, b, [](double u, double v) { return u / v; });
        break;
      case kAzmul:
        binary(n, out, r, a, b, [](double u, double v) { return u == 0.0 ? 0.0 : u * v; });
        break;
      case kPow:
        binary(n, out, r, a, b, [](double u, double v) { return std::pow(u, v); });
        break;
      case kSum:
        for (std::uint32_t i = 0; i < n; ++i) {
          double s = 0.0;
          for (std::uint32_t t = c[i]; t < c[i] + d[i]; ++t) s += r[sum_terms_[t]];
          out[i] = s;
        }
        break;
      case kCexpEq:
        conditional(n, out, r, a, b, c, d, [](double u, double v) { return u == v; });
        break;
      case kCexpLe:
        conditional(n, out, r, a, b, c, d, [](double u, double v) { return u <= v; });
        break;
      case kCexpLt:
        conditional(n, out, r, a, b, c, d, [](double u, double v) { return u < v; });
        break;
      case kNeg:
        unary(n, out, r, a, [](double u) { return -u; });
        break;
      case kAbs:
        unary(n, out, r, a, [](double u) { return std::fabs(u); });
        break;
      case kSign:
        unary(n, out, r, a, sign);
        break;
      case kSqrt:
        unary(n, out, r, a, [](double u) { return std::sqrt(u); });
        break;
      case kExp:
        unary(n, out, r, a, [](double u) { return std::exp(u); });
        break;
      case kExpm1:
        unary(n, out, r, a, [](double u) { return std::expm1(u); });
        break;
      case kLog:
        unary(n, out, r, a, [](double u) { return std::log(u); });
        break;
      case kLog1p:
        unary(n, out, r, a, [](double u) { return std::log1p(u); });
        break;
      case kSin:
        unary(n, out, r, a, [](double u) { return std::sin(u); });
        break;
      case kCos:
        unary(n, out, r, a, [](double u) { return std::cos(u); });
        break;
      case kTan:
        unary(n, out, r, a, [](double u) { return std::tan(u); });
        break;
      case kSinh:
        unary(n, out, r, a, [](double u) { return std::sinh(u); });
        break;
      case kCosh:
        unary(n, out, r, a, [](double u) { return std::cosh(u); });
        break;
      case kTanh:
        unary(n, out, r, a, [](double u) { return std::tanh(u); });
        break;
      case kAsin:
        unary(n, out, r, a, [](double u) { return std::asin(u); });
        break;
      case kAcos:
        unary(n, out, r, a, [](double u) { return std::acos(u); });
        break;
      case kAtan:
        unary(n, out, r, a, [](double u) { return std::atan(u); });
        break;
      case kAsinh:
        unary(n, out, r, a, [](double u) { return std::asinh(u); });
        break;
      case kAcosh:
        unary(n, out, r, a, [](double u) { return std::acosh(u); });
        break;
      case kAtanh:
        unary(n, out, r, a, [](double u) { return std::atanh(u); });
        break;
      case kErf:
        unary(n, out, r, a, [](double u) { return std::erf(u); });
        break;
      case kErfc:
        unary(n, out, r, a, [](double u) { return std::erfc(u); });
        break;
    }
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k) y[k] = r[outputs_[k]];
}

}  // namespace crutchgait::transcription
