#include "crutchgait/ocp/node_evaluation.hpp"

namespace crutchgait::ocp {

NodeValues evaluateNodeFunctions(const Phase& phase, const NodeInput<ADScalar>& in) {
  const auto unset = [](std::size_t size) {
    return Vector<ADScalar>::Constant(static_cast<int>(size), Phase::nan());
  };
  NodeValues v{unset(phase.states().size()), unset(phase.pathConstraints().size()),
               unset(phase.integrals().size())};
  std::string writer;
  NodeOutput<ADScalar> out{
      {v.dynamics, "dynamics", &writer}, {v.path, "path", &writer}, {v.integrands, "integrands", &writer}};
  for (const NamedNodeFunction& f : phase.nodeFunctions()) {
    writer = "phase '" + phase.name() + "', " + f.name;
    f.function(in, out);
  }
  return v;
}

}  // namespace crutchgait::ocp
