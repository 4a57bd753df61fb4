// Python view of the multibody layer: a Model with named bodies, coordinates and points, and its
// algorithms evaluated on numpy arrays (one state of shape (nq,) or many of shape (N, nq)).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/io/model_file.hpp"
#include "crutchgait/io/osim_export.hpp"
#include "crutchgait/io/urdf_export.hpp"
#include "crutchgait/multibody.hpp"

namespace py = pybind11;
using namespace crutchgait::multibody;

namespace crutchgait::python {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// States as rows: (nq,) → one row; (N, nq) → N rows. Names the argument when the shape is wrong.
struct Batch {
  RowMatrix rows;
  bool single = false;
};

Batch toBatch(const Array& a, int n, const char* name) {
  Batch b;
  if (a.ndim() == 1 && a.shape(0) == n) {
    b.single = true;
    b.rows = Eigen::Map<const RowMatrix>(a.data(), 1, n);
  } else if (a.ndim() == 2 && a.shape(1) == n) {
    b.rows = Eigen::Map<const RowMatrix>(a.data(), a.shape(0), n);
  } else {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n) + ",) or (N, " +
                          std::to_string(n) + "), got " + shape + ")");
  }
  return b;
}

py::array rowsToArray(const RowMatrix& m, bool single) {
  if (single) return py::array_t<double>(m.cols(), m.data());
  return py::array_t<double>({m.rows(), m.cols()}, m.data());
}

void requireSameRows(const Batch& a, const Batch& b, const char* name) {
  if (a.rows.rows() != b.rows.rows())
    throw py::value_error(std::string(name) + ": has " + std::to_string(b.rows.rows()) + " rows, expected " +
                          std::to_string(a.rows.rows()) + " (as many as q)");
}

/// A constant Model plus its own workspace.
class PyModel {
 public:
  explicit PyModel(ModelSpec spec) : model_(std::make_shared<const Model>(std::move(spec))), data_(*model_) {}

  const Model& model() const { return *model_; }

  py::array inverseDynamics(const Array& q, const Array& qd, const Array& qdd, const py::object& external) {
    const int n = model_->nq();
    const Batch bq = toBatch(q, n, "q"), bv = toBatch(qd, n, "qd"), ba = toBatch(qdd, n, "qdd");
    requireSameRows(bq, bv, "qd");
    requireSameRows(bq, ba, "qdd");
    const std::vector<ExternalInput> inputs = externalInputs(external, bq.rows.rows());
    std::vector<ExternalForce<double>> forces(inputs.size());
    RowMatrix tau(bq.rows.rows(), n);
    for (Eigen::Index k = 0; k < bq.rows.rows(); ++k) {
      for (size_t e = 0; e < inputs.size(); ++e) forces[e] = inputs[e].at(k);
      tau.row(k) =
          multibody::inverseDynamics<double>(*model_, data_, bq.rows.row(k).transpose(),
                                             bv.rows.row(k).transpose(), ba.rows.row(k).transpose(), forces)
              .transpose();
    }
    return rowsToArray(tau, bq.single);
  }

  py::array forwardDynamics(const Array& q, const Array& qd, const Array& tau) {
    const int n = model_->nq();
    const Batch bq = toBatch(q, n, "q"), bv = toBatch(qd, n, "qd"), bt = toBatch(tau, n, "tau");
    requireSameRows(bq, bv, "qd");
    requireSameRows(bq, bt, "tau");
    RowMatrix qdd(bq.rows.rows(), n);
    for (Eigen::Index k = 0; k < bq.rows.rows(); ++k)
      qdd.row(k) = multibody::forwardDynamics<double>(*model_, data_, bq.rows.row(k).transpose(),
                                                      bv.rows.row(k).transpose(), bt.rows.row(k).transpose())
                       .transpose();
    return rowsToArray(qdd, bq.single);
  }

  py::array massMatrix(const Array& q) {
    const int n = model_->nq();
    const Batch bq = toBatch(q, n, "q");
    const Eigen::Index rows = bq.rows.rows();
    py::array_t<double> out(std::vector<py::ssize_t>{rows, n, n});
    double* dst = out.mutable_data();
    for (Eigen::Index k = 0; k < rows; ++k) {
      const RowMatrix m = multibody::massMatrix<double>(*model_, data_, bq.rows.row(k).transpose());
      std::copy(m.data(), m.data() + n * n, dst + k * n * n);
    }
    if (bq.single) return out[py::int_(0)].cast<py::array>();
    return out;
  }

  /// name → {"rotation": (N,3,3), "position": (N,3)} for every body.
  py::dict forwardKinematics(const Array& q) {
    const Batch bq = toBatch(q, model_->nq(), "q");
    const Eigen::Index rows = bq.rows.rows();
    std::vector<py::array_t<double>> rot, pos;
    for (int b = 0; b < model_->numBodies(); ++b) {
      rot.emplace_back(std::vector<py::ssize_t>{rows, 3, 3});
      pos.emplace_back(std::vector<py::ssize_t>{rows, 3});
    }
    for (Eigen::Index k = 0; k < rows; ++k) {
      multibody::forwardKinematics<double>(*model_, data_, bq.rows.row(k).transpose());
      for (int b = 0; b < model_->numBodies(); ++b) {
        const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r =
            multibody::bodyRotation<double>(*model_, data_, b);
        const Vec3 p = multibody::bodyPointPosition<double>(*model_, data_, b, Vec3::Zero());
        std::copy(r.data(), r.data() + 9, rot[b].mutable_data() + 9 * k);
        std::copy(p.data(), p.data() + 3, pos[b].mutable_data() + 3 * k);
      }
    }
    py::dict out;
    for (int b = 0; b < model_->numBodies(); ++b) {
      py::dict pose;
      pose["rotation"] = bq.single ? rot[b][py::int_(0)] : py::object(rot[b]);
      pose["position"] = bq.single ? pos[b][py::int_(0)] : py::object(pos[b]);
      out[py::str(model_->bodies()[b].name)] = pose;
    }
    return out;
  }

  /// name → (N,3) world positions (or velocities, with qd) of the named points.
  py::dict points(const Array& q, const py::object& qd, bool velocities) {
    const int n = model_->nq();
    const Batch bq = toBatch(q, n, "q");
    Batch bv;
    if (velocities) {
      bv = toBatch(qd.cast<Array>(), n, "qd");
      requireSameRows(bq, bv, "qd");
    }
    const Eigen::Index rows = bq.rows.rows();
    const int np = static_cast<int>(model_->points().size());
    std::vector<RowMatrix> values(np, RowMatrix(rows, 3));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < rows; ++k) {
      if (velocities)
        multibody::forwardKinematics<double>(*model_, data_, bq.rows.row(k).transpose(),
                                             bv.rows.row(k).transpose(), zero);
      else
        multibody::forwardKinematics<double>(*model_, data_, bq.rows.row(k).transpose());
      for (int p = 0; p < np; ++p)
        values[p].row(k) = velocities ? multibody::pointVelocity<double>(*model_, data_, p).transpose()
                                      : multibody::pointPosition<double>(*model_, data_, p).transpose();
    }
    py::dict out;
    for (int p = 0; p < np; ++p) out[py::str(model_->points()[p].name)] = rowsToArray(values[p], bq.single);
    return out;
  }

  py::array centerOfMass(const Array& q) {
    const Batch bq = toBatch(q, model_->nq(), "q");
    RowMatrix com(bq.rows.rows(), 3);
    for (Eigen::Index k = 0; k < bq.rows.rows(); ++k) {
      multibody::forwardKinematics<double>(*model_, data_, bq.rows.row(k).transpose());
      com.row(k) = multibody::centerOfMass<double>(*model_, data_).transpose();
    }
    return rowsToArray(com, bq.single);
  }

  /// Kinetic energy when qd is given, potential energy otherwise.
  py::object energy(const Array& q, const py::object& qd) {
    const int n = model_->nq();
    const bool kinetic = !qd.is_none();
    const Batch bq = toBatch(q, n, "q");
    const Batch bv = kinetic ? toBatch(qd.cast<Array>(), n, "qd") : bq;
    requireSameRows(bq, bv, "qd");
    RowMatrix e(bq.rows.rows(), 1);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < bq.rows.rows(); ++k) {
      const Eigen::VectorXd v = kinetic ? Eigen::VectorXd(bv.rows.row(k).transpose()) : zero;
      multibody::forwardKinematics<double>(*model_, data_, bq.rows.row(k).transpose(), v, zero);
      e(k, 0) = kinetic ? multibody::kineticEnergy<double>(*model_, data_)
                        : multibody::potentialEnergy<double>(*model_, data_);
    }
    if (bq.single) return py::float_(e(0, 0));
    return py::array_t<double>(e.rows(), e.data());
  }

 private:
  /// One external force from Python: body name, point in the body frame, force and moment in world
  /// coordinates, each either constant (3,) or per state (N, 3).
  struct ExternalInput {
    int body;
    RowMatrix point, force, moment;
    ExternalForce<double> at(Eigen::Index k) const {
      ExternalForce<double> f;
      f.body = body;
      f.point = point.row(point.rows() == 1 ? 0 : k).transpose();
      f.force = force.row(force.rows() == 1 ? 0 : k).transpose();
      f.moment = moment.row(moment.rows() == 1 ? 0 : k).transpose();
      return f;
    }
  };

  std::vector<ExternalInput> externalInputs(const py::object& external, Eigen::Index rows) const {
    std::vector<ExternalInput> inputs;
    if (external.is_none()) return inputs;
    for (const py::handle item : external) {
      const py::dict d = item.cast<py::dict>();
      for (const auto& kv : d) {
        const std::string key = kv.first.cast<std::string>();
        if (key != "body" && key != "point" && key != "force" && key != "moment")
          throw py::value_error("external_forces: unknown key '" + key +
                                "' (expected body, point, force, moment)");
      }
      if (!d.contains("body") || !d.contains("force"))
        throw py::value_error("external_forces: each entry needs 'body' and 'force'");
      ExternalInput in;
      in.body = model_->bodyIndex(d["body"].cast<std::string>());
      auto vec = [&](const char* key) {
        if (!d.contains(key)) return RowMatrix(RowMatrix::Zero(1, 3));
        const Batch b = toBatch(d[key].cast<Array>(), 3, (std::string("external_forces.") + key).c_str());
        if (!b.single && b.rows.rows() != rows)
          throw py::value_error(std::string("external_forces.") + key + ": has " +
                                std::to_string(b.rows.rows()) + " rows, expected " + std::to_string(rows));
        return b.rows;
      };
      in.point = vec("point");
      in.force = vec("force");
      in.moment = vec("moment");
      inputs.push_back(std::move(in));
    }
    return inputs;
  }

  std::shared_ptr<const Model> model_;
  Data<double> data_;
};

py::list coordinateList(const Model& m) {
  py::list out;
  for (const Coordinate& c : m.coordinates()) {
    py::dict d;
    d["name"] = c.name;
    d["type"] = c.type == MotionType::Rotation ? "rotation" : "translation";
    d["default"] = c.default_value;
    d["lower"] = c.lower;
    d["upper"] = c.upper;
    d["joint"] = m.joints()[c.joint].name;
    out.append(d);
  }
  return out;
}

py::list bodyList(const Model& m) {
  py::list out;
  for (int b = 0; b < m.numBodies(); ++b) {
    const BodySpec& spec = m.bodies()[b];
    py::dict d;
    d["name"] = spec.name;
    d["mass"] = spec.mass;
    d["com"] = Eigen::Vector3d(spec.com);
    d["inertia"] = Eigen::Matrix3d(spec.inertia);
    for (const JointSpec& j : m.joints())
      if (j.child == spec.name) {
        d["parent"] = j.parent;
        d["joint"] = j.name;
      }
    out.append(d);
  }
  return out;
}

py::dict pointDict(const Model& m) {
  py::dict out;
  for (const PointSpec& p : m.points()) {
    py::dict d;
    d["body"] = p.body;
    d["location"] = Eigen::Vector3d(p.location);
    d["radius"] = p.radius;
    out[py::str(p.name)] = d;
  }
  return out;
}

biomech::Sex parseSex(const std::string& sex) {
  if (sex == "female") return biomech::Sex::Female;
  if (sex == "male") return biomech::Sex::Male;
  throw py::value_error("sex: unknown value '" + sex + "': expected 'female' or 'male'");
}

std::shared_ptr<PyModel> buildModel(double height, double mass, const std::string& sex,
                                    const std::string& dimension, double crutch_length, double crutch_mass,
                                    const std::string& name) {
  if (!(height >= 0.5 && height <= 2.5))
    throw py::value_error("height: " + std::to_string(height) + " m: expected [0.5, 2.5]");
  if (!(mass >= 10.0 && mass <= 300.0))
    throw py::value_error("mass: " + std::to_string(mass) + " kg: expected [10, 300]");
  biomech::CrutchOptions crutch;
  crutch.length_m = crutch_length;
  crutch.mass_kg = crutch_mass;
  const biomech::Subject subject{name, height, mass, parseSex(sex)};
  return std::make_shared<PyModel>(
      biomech::buildHumanModelSpec(subject, biomech::parseDimension(dimension), crutch));
}

}  // namespace

void bindMultibody(py::module_& m) {
  py::register_exception<ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<io::ExportError>(m, "ExportError", PyExc_ValueError);

  py::class_<PyModel, std::shared_ptr<PyModel>>(m, "Model",
                                                "A multibody model (constant) with its workspace.")
      .def_property_readonly("name", [](const PyModel& p) { return p.model().name(); })
      .def_property_readonly("nq", [](const PyModel& p) { return p.model().nq(); })
      .def_property_readonly("total_mass", [](const PyModel& p) { return p.model().totalMass(); })
      .def_property_readonly("gravity", [](const PyModel& p) { return Eigen::Vector3d(p.model().gravity()); })
      .def_property_readonly("coordinate_names",
                             [](const PyModel& p) {
                               std::vector<std::string> names;
                               for (const Coordinate& c : p.model().coordinates()) names.push_back(c.name);
                               return names;
                             })
      .def_property_readonly("body_names",
                             [](const PyModel& p) {
                               std::vector<std::string> names;
                               for (const BodySpec& b : p.model().bodies()) names.push_back(b.name);
                               return names;
                             })
      .def_property_readonly("point_names",
                             [](const PyModel& p) {
                               std::vector<std::string> names;
                               for (const PointSpec& pt : p.model().points()) names.push_back(pt.name);
                               return names;
                             })
      .def_property_readonly(
          "coordinates", [](const PyModel& p) { return coordinateList(p.model()); },
          "Coordinates in order: name, type, default, lower, upper, joint.")
      .def_property_readonly(
          "bodies", [](const PyModel& p) { return bodyList(p.model()); },
          "Bodies: name, mass, com, inertia (about the com), parent, joint.")
      .def_property_readonly(
          "points", [](const PyModel& p) { return pointDict(p.model()); },
          "Named body-fixed points: body, location, radius.")
      .def("default_configuration",
           [](const PyModel& p) { return Eigen::VectorXd(p.model().defaultConfiguration()); })
      .def(
          "bounds",
          [](const PyModel& p) {
            return py::make_tuple(Eigen::VectorXd(p.model().lowerBounds()),
                                  Eigen::VectorXd(p.model().upperBounds()));
          },
          "(lower, upper) coordinate ranges.")
      .def("inverse_dynamics", &PyModel::inverseDynamics, py::arg("q"), py::arg("qd"), py::arg("qdd"),
           py::arg("external_forces") = py::none(),
           "Generalized forces tau = M qdd + h - J^T f_ext. external_forces: list of dicts with 'body', "
           "'force' "
           "(world, (3,) or (N,3)), optional 'point' (body frame) and 'moment' (world).")
      .def("forward_dynamics", &PyModel::forwardDynamics, py::arg("q"), py::arg("qd"), py::arg("tau"))
      .def("mass_matrix", &PyModel::massMatrix, py::arg("q"))
      .def("forward_kinematics", &PyModel::forwardKinematics, py::arg("q"),
           "Body poses: name -> {'rotation': world_R_body, 'position': body origin in world}.")
      .def(
          "point_positions", [](PyModel& p, const Array& q) { return p.points(q, py::none(), false); },
          py::arg("q"))
      .def(
          "point_velocities",
          [](PyModel& p, const Array& q, const Array& qd) { return p.points(q, qd, true); }, py::arg("q"),
          py::arg("qd"))
      .def("center_of_mass", &PyModel::centerOfMass, py::arg("q"))
      .def(
          "kinetic_energy", [](PyModel& p, const Array& q, const Array& qd) { return p.energy(q, qd); },
          py::arg("q"), py::arg("qd"))
      .def(
          "potential_energy", [](PyModel& p, const Array& q) { return p.energy(q, py::none()); },
          py::arg("q"), "Gravitational potential energy, zero at the world origin.")
      .def(
          "save",
          [](const PyModel& p, const std::string& path) { io::writeModelFile(p.model().spec(), path); },
          py::arg("path"), "Write the model as a TOML model file (docs/model_format.md).")
      .def("to_toml", [](const PyModel& p) { return io::modelToToml(p.model().spec()); })
      .def(
          "export_urdf", [](const PyModel& p, const std::string& path) { io::writeUrdf(p.model(), path); },
          py::arg("path"), "Write the model as URDF (e.g. for Pinocchio).")
      .def(
          "export_osim", [](const PyModel& p, const std::string& path) { io::writeOsim(p.model(), path); },
          py::arg("path"), "Write the model as an OpenSim 4 .osim file.")
      .def("__repr__", [](const PyModel& p) {
        return "<crutchgait.Model '" + p.model().name() + "': " + std::to_string(p.model().numBodies()) +
               " bodies, " + std::to_string(p.model().nq()) + " coordinates>";
      });

  m.def("build_model", &buildModel, py::arg("height"), py::arg("mass"), py::arg("sex"), py::arg("dimension"),
        py::arg("crutch_length") = 0.0, py::arg("crutch_mass") = 0.5, py::arg("name") = "subject");
  m.def("reference_subject_names", &biomech::referenceSubjectNames);
  m.def(
      "reference_model",
      [](const std::string& subject, const std::string& dimension) {
        return std::make_shared<PyModel>(biomech::buildHumanModelSpec(biomech::referenceSubject(subject),
                                                                      biomech::parseDimension(dimension)));
      },
      py::arg("subject"), py::arg("dimension"));
  m.def(
      "load_model",
      [](const std::string& path) { return std::make_shared<PyModel>(io::readModelFile(path)); },
      py::arg("path"));
  m.def(
      "model_from_toml",
      [](const std::string& text, const std::string& source) {
        return std::make_shared<PyModel>(io::parseModelToml(text, source));
      },
      py::arg("text"), py::arg("source") = "<string>");
}

}  // namespace crutchgait::python
