// Bindings of the arm: model, dynamics and energies, modal analysis, scenarios, simulation.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/control/command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

ArmParameters armParameters(const std::vector<LinkParameters>& links, double payload_mass,
                            double payload_inertia, double gravity, bool geometric_stiffening,
                            const std::optional<std::vector<double>>& load_configuration) {
  ArmParameters parameters;
  parameters.links = links;
  parameters.payload.mass = payload_mass;
  parameters.payload.inertia = payload_inertia;
  parameters.gravity = gravity;
  parameters.geometric_stiffening = geometric_stiffening;
  parameters.load_configuration = load_configuration.value_or(std::vector<double>());
  return parameters;
}

ModeShapes parseModeShapes(const std::string& name) {
  return parseName(kModeShapesNames, name, "mode_shapes");
}

// Python indices count from 0, prose from 1: the message says both.
py::index_error linkIndexError(int link, int count) {
  // An explicit constructor: a braced return would not compile.
  return py::index_error(  // NOLINT(modernize-return-braced-init-list)
      "link: expected an index from 0 to " + std::to_string(count - 1) + " (links 1 to " +
      std::to_string(count) + "), got " + std::to_string(link));
}

// One unit for frequencies across the Python API: Hz, or rad/s when asked for by name.
double frequencyUnitScale(const std::string& unit) {
  if (unit == "Hz") {
    return 1.0 / (2.0 * std::numbers::pi);
  }
  if (unit == "rad/s") {
    return 1.0;
  }
  throw InputError("unit: expected 'Hz' or 'rad/s', got '" + unit + "'");
}

std::string modeShapesName(ModeShapes shapes) {
  return std::string(nameOf(kModeShapesNames, shapes));
}

/// phi_ij(x) (or a derivative) of link i's modes at the points x: one row per mode.
Eigen::MatrixXd modeShapes(const ArmModel& arm, int link, const Eigen::VectorXd& x,
                           int derivative) {
  const Model& model = arm.model();
  if (link < 0 || link >= model.linkCount()) {
    throw linkIndexError(link, model.linkCount());
  }
  if (derivative < 0 || derivative > 2) {
    throw py::value_error("derivative: expected 0 (shape), 1 (slope) or 2 (curvature)");
  }
  const LinkModel& link_model = model.link(link);
  Eigen::MatrixXd values(link_model.modes, x.size());
  for (int j = 0; j < link_model.modes; ++j) {
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      if (!(x(k) >= 0.0 && x(k) <= link_model.parameters.length)) {
        throw py::value_error("x: expected positions along the link in [0, " +
                              std::to_string(link_model.parameters.length) + "] m");
      }
      const ModeShapeValue value = link_model.shapes[static_cast<std::size_t>(j)].evaluate(x(k));
      values(j, k) = derivative == 0   ? value.value
                     : derivative == 1 ? value.slope
                                       : value.curvature;
    }
  }
  return values;
}

/// Points along every link (world frame) for the state q, into `out` (links x points x 2).
void linkPoints(ArmModel& arm, const Eigen::VectorXd& q, int points_per_link,
                py::detail::unchecked_mutable_reference<double, 3>& out, double weight,
                bool accumulate) {
  const Model& model = arm.model();
  updateKinematics(model, arm.workspace(), q);
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const LinkState& state = arm.workspace().links[static_cast<std::size_t>(i)];
    const Eigen::Vector2d along(std::cos(state.absolute_angle), std::sin(state.absolute_angle));
    const Eigen::Vector2d normal(-along.y(), along.x());
    for (int k = 0; k < points_per_link; ++k) {
      const double x = link.parameters.length * k / (points_per_link - 1);
      double u = 0.0;
      for (int j = 0; j < link.modes; ++j) {
        u += link.shapes[static_cast<std::size_t>(j)].evaluate(x).value *
             q(link.coordinate_offset + 1 + j);
      }
      const Eigen::Vector2d point = state.origin + x * along + u * normal;
      out(i, k, 0) = weight * point.x() + (accumulate ? out(i, k, 0) : 0.0);
      out(i, k, 1) = weight * point.y() + (accumulate ? out(i, k, 1) : 0.0);
    }
  }
}

/// Points along every deformed link (world frame). With a magnification k the drawing is the
/// undeformed arm at the same hub angles plus k times the deviation of the true arm from it, so
/// the links stay joined and k = 1 is the true shape.
py::array_t<double> deformedPoints(ArmModel& arm, const Eigen::VectorXd& q, int points_per_link,
                                   double magnification) {
  arm.checkCoordinates(q, "q");
  if (points_per_link < 2) {
    throw py::value_error("points_per_link: expected at least 2");
  }
  const Model& model = arm.model();
  py::array_t<double> result({model.linkCount(), points_per_link, 2});
  auto out = result.mutable_unchecked<3>();
  linkPoints(arm, q, points_per_link, out, magnification, false);
  if (magnification != 1.0) {
    Eigen::VectorXd rigid = Eigen::VectorXd::Zero(q.size());
    for (int index : model.jointIndices()) {
      rigid(index) = q(index);
    }
    linkPoints(arm, rigid, points_per_link, out, 1.0 - magnification, true);
  }
  return result;
}

/// Generalised forces from joint torques (size N) or generalised forces (size n).
Eigen::VectorXd appliedForces(const ArmModel& arm, const std::optional<Eigen::VectorXd>& torques) {
  const Model& model = arm.model();
  Eigen::VectorXd forces = Eigen::VectorXd::Zero(model.coordinateCount());
  if (!torques) {
    return forces;
  }
  if (torques->size() == model.coordinateCount()) {
    return *torques;
  }
  if (torques->size() != model.linkCount()) {
    throw py::value_error("torques: expected " + std::to_string(model.linkCount()) +
                          " joint torques or " + std::to_string(model.coordinateCount()) +
                          " generalised forces, got " + std::to_string(torques->size()));
  }
  for (int i = 0; i < model.linkCount(); ++i) {
    forces(model.jointIndices()[static_cast<std::size_t>(i)]) = (*torques)(i);
  }
  return forces;
}

py::dict energies(ArmModel& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  arm.checkCoordinates(q, "q");
  arm.checkCoordinates(v, "v");
  const double kinetic = kineticEnergy(arm.model(), arm.workspace(), q, v);
  const double elastic = elasticEnergy(arm.model(), q);
  const double gravity = gravityEnergy(arm.model(), arm.workspace(), q);
  py::dict result;
  result["kinetic"] = kinetic;
  result["elastic"] = elastic;
  result["gravity"] = gravity;
  result["total"] = kinetic + elastic + gravity;
  return result;
}

py::dict modesToDict(const ModalAnalysis& analysis) {
  Eigen::VectorXd frequencies(static_cast<Eigen::Index>(analysis.modes.size()));
  Eigen::VectorXd damping(frequencies.size());
  Eigen::VectorXd elastic(frequencies.size());
  for (std::size_t k = 0; k < analysis.modes.size(); ++k) {
    frequencies(static_cast<Eigen::Index>(k)) = analysis.modes[k].frequency_hz;
    damping(static_cast<Eigen::Index>(k)) = analysis.modes[k].damping_ratio;
    elastic(static_cast<Eigen::Index>(k)) = analysis.modes[k].elastic_energy_fraction;
  }
  py::dict result;
  result["frequency_hz"] = frequencies;
  result["damping_ratio"] = damping;
  result["elastic_energy_fraction"] = elastic;
  result["real_eigenvalues"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
      analysis.real_eigenvalues.data(),
      static_cast<Eigen::Index>(analysis.real_eigenvalues.size())));
  result["equilibrium"] = analysis.equilibrium;
  return result;
}

}  // namespace

void bindArm(py::module_& m) {
  py::class_<LinkParameters>(m, "LinkParameters",
                             "What a user specifies of one link (SI units). modes = 0 makes the "
                             "link rigid.")
      .def(py::init([](double length, double mass_per_length, double flexural_rigidity, int modes,
                       double hub_inertia, double modal_damping, double tip_mass,
                       double tip_inertia, const std::string& mode_shapes, double thickness,
                       std::vector<double> stations) {
             LinkParameters link;
             link.length = length;
             link.mass_per_length = mass_per_length;
             link.flexural_rigidity = flexural_rigidity;
             link.modes = modes;
             link.hub_inertia = hub_inertia;
             link.modal_damping = modal_damping;
             link.tip_mass = tip_mass;
             link.tip_inertia = tip_inertia;
             link.mode_shapes = parseModeShapes(mode_shapes);
             link.thickness = thickness;
             link.stations = std::move(stations);
             return link;
           }),
           py::arg("length"), py::arg("mass_per_length"), py::arg("flexural_rigidity") = 0.0,
           py::kw_only(), py::arg("modes") = 2, py::arg("hub_inertia") = 0.0,
           py::arg("modal_damping") = 0.0, py::arg("tip_mass") = 0.0, py::arg("tip_inertia") = 0.0,
           py::arg("mode_shapes") = "clamped_free", py::arg("thickness") = 0.0,
           py::arg("stations") = std::vector<double>(),
           "length [m], mass_per_length [kg/m], flexural_rigidity EI [N m^2], modes (assumed "
           "modes), hub_inertia [kg m^2], modal_damping (ratio of every mode), tip_mass [kg] and "
           "tip_inertia [kg m^2] fixed to the tip (a motor's stator), mode_shapes 'clamped_free' "
           "or 'clamped_mass' (the cantilever carrying everything outboard), thickness [m] of the "
           "section across the bending plane (for the surface strain; 0 unknown), stations [m "
           "from the root] where the bending moment (and strain) are output.")
      .def_static(
          "from_section",
          [](double length, double density, double youngs_modulus, double width, double thickness,
             int modes, double hub_inertia, double modal_damping, double tip_mass,
             double tip_inertia, const std::string& mode_shapes, std::vector<double> stations) {
            LinkParameters link;
            link.thickness = thickness;
            link.stations = std::move(stations);
            link.tip_mass = tip_mass;
            link.tip_inertia = tip_inertia;
            link.mode_shapes = parseModeShapes(mode_shapes);
            link.length = length;
            link.mass_per_length = density * width * thickness;
            link.flexural_rigidity =
                youngs_modulus * width * thickness * thickness * thickness / 12.0;
            link.modes = modes;
            link.hub_inertia = hub_inertia;
            link.modal_damping = modal_damping;
            return link;
          },
          py::arg("length"), py::arg("density"), py::arg("youngs_modulus"), py::arg("width"),
          py::arg("thickness"), py::kw_only(), py::arg("modes") = 2, py::arg("hub_inertia") = 0.0,
          py::arg("modal_damping") = 0.0, py::arg("tip_mass") = 0.0, py::arg("tip_inertia") = 0.0,
          py::arg("mode_shapes") = "clamped_free", py::arg("stations") = std::vector<double>(),
          "A rectangular strip bending across its thickness: rhoA = rho w t, EI = E w t^3 / 12, "
          "and the thickness kept for the surface strain.")
      .def_readwrite("length", &LinkParameters::length)
      .def_readwrite("mass_per_length", &LinkParameters::mass_per_length)
      .def_readwrite("flexural_rigidity", &LinkParameters::flexural_rigidity)
      .def_readwrite("modes", &LinkParameters::modes)
      .def_readwrite("hub_inertia", &LinkParameters::hub_inertia)
      .def_readwrite("modal_damping", &LinkParameters::modal_damping)
      .def_readwrite("tip_mass", &LinkParameters::tip_mass)
      .def_readwrite("tip_inertia", &LinkParameters::tip_inertia)
      .def_readwrite("thickness", &LinkParameters::thickness)
      .def_readwrite("stations", &LinkParameters::stations)
      .def("__copy__", [](const LinkParameters& link) { return LinkParameters(link); })
      .def(
          "__deepcopy__",
          [](const LinkParameters& link, const py::dict&) { return LinkParameters(link); },
          py::arg("memo"))
      .def(py::pickle(
          [](const LinkParameters& link) {
            return py::make_tuple(link.length, link.mass_per_length, link.flexural_rigidity,
                                  link.modes, link.hub_inertia, link.modal_damping, link.tip_mass,
                                  link.tip_inertia, modeShapesName(link.mode_shapes),
                                  link.thickness, link.stations);
          },
          [](const py::tuple& state) {
            if (state.size() != 11) {
              throw py::value_error("LinkParameters: a pickled state of 11 fields expected");
            }
            LinkParameters link;
            link.length = state[0].cast<double>();
            link.mass_per_length = state[1].cast<double>();
            link.flexural_rigidity = state[2].cast<double>();
            link.modes = state[3].cast<int>();
            link.hub_inertia = state[4].cast<double>();
            link.modal_damping = state[5].cast<double>();
            link.tip_mass = state[6].cast<double>();
            link.tip_inertia = state[7].cast<double>();
            link.mode_shapes = parseModeShapes(state[8].cast<std::string>());
            link.thickness = state[9].cast<double>();
            link.stations = state[10].cast<std::vector<double>>();
            return link;
          }))
      .def_property(
          "mode_shapes",
          [](const LinkParameters& link) { return modeShapesName(link.mode_shapes); },
          [](LinkParameters& link, const std::string& name) {
            link.mode_shapes = parseModeShapes(name);
          })
      .def("__repr__", [](const LinkParameters& link) {
        return "LinkParameters(length=" + std::to_string(link.length) +
               ", mass_per_length=" + std::to_string(link.mass_per_length) +
               ", flexural_rigidity=" + std::to_string(link.flexural_rigidity) +
               ", modes=" + std::to_string(link.modes) +
               ", hub_inertia=" + std::to_string(link.hub_inertia) +
               ", modal_damping=" + std::to_string(link.modal_damping) +
               ", tip_mass=" + std::to_string(link.tip_mass) +
               ", tip_inertia=" + std::to_string(link.tip_inertia) + ", mode_shapes='" +
               modeShapesName(link.mode_shapes) + "', thickness=" + std::to_string(link.thickness) +
               ")";
      });

  py::class_<ArmModel>(m, "Model",
                       "The arm model, built and validated once from its parameters. Algorithms "
                       "(mass_matrix, forward_dynamics, ...) take it as their first argument.")
      .def(py::init([](const std::vector<LinkParameters>& links, double payload_mass,
                       double payload_inertia, double gravity, bool geometric_stiffening,
                       const std::optional<std::vector<double>>& load_configuration) {
             return std::make_unique<ArmModel>(
                 Model::build(armParameters(links, payload_mass, payload_inertia, gravity,
                                            geometric_stiffening, load_configuration)));
           }),
           py::arg("links"), py::kw_only(), py::arg("payload_mass") = 0.0,
           py::arg("payload_inertia") = 0.0, py::arg("gravity") = 0.0,
           py::arg("geometric_stiffening") = false, py::arg("load_configuration") = py::none(),
           "Links base to tip; payload at the last tip (mass [kg], inertia [kg m^2]); gravity "
           "[m/s^2] along -y; geometric_stiffening: the links' axial shortening and its "
           "centrifugal stiffening; load_configuration: the hub angles [rad] at which "
           "clamped-mass links lump their distal load (None: straight). Raises "
           "flexarm.InputError naming the bad parameter.")
      .def_static(
          "from_scenario",
          [](const std::string& path) {
            return std::make_unique<ArmModel>(Model::build(loadScenario(path).arm));
          },
          py::arg("path"), "The arm of a scenario file (its `arm:` block).")
      .def_property_readonly("link_count", [](const ArmModel& a) { return a.model().linkCount(); })
      .def_property_readonly(
          "coordinate_count", [](const ArmModel& a) { return a.model().coordinateCount(); },
          "n: links plus all modes")
      .def_property_readonly(
          "joint_indices", [](const ArmModel& a) { return a.model().jointIndices(); },
          "index of theta_i in q, per link")
      .def_property_readonly(
          "coordinate_names", [](const ArmModel& a) { return a.model().coordinateNames(); },
          "theta_1, d_1_1, ..., the names of timeseries.csv's columns")
      .def_property_readonly("links",
                             [](const ArmModel& a) { return a.model().parameters().links; })
      .def_property_readonly("link_lengths",
                             [](const ArmModel& a) {
                               std::vector<double> lengths;
                               for (const LinkModel& link : a.model().links()) {
                                 lengths.push_back(link.parameters.length);
                               }
                               return lengths;
                             })
      .def_property_readonly("modes_per_link",
                             [](const ArmModel& a) {
                               std::vector<int> modes;
                               for (const LinkModel& link : a.model().links()) {
                                 modes.push_back(link.modes);
                               }
                               return modes;
                             })
      .def_property_readonly("payload_mass",
                             [](const ArmModel& a) { return a.model().payload().mass; })
      .def_property_readonly("payload_inertia",
                             [](const ArmModel& a) { return a.model().payload().inertia; })
      .def_property_readonly(
          "geometric_stiffening", [](const ArmModel& a) { return a.model().geometricStiffening(); },
          "whether the links' foreshortening (centrifugal stiffening) is modelled")
      .def_property_readonly("gravity", [](const ArmModel& a) { return a.model().gravity(); })
      .def_property_readonly(
          "total_mass", [](const ArmModel& a) { return a.model().totalMass(); },
          "links and payload, kg")
      .def_property_readonly(
          "reach", [](const ArmModel& a) { return a.model().reach(); },
          "sum of the link lengths, m")
      .def(
          "natural_frequencies",
          [](const ArmModel& a, int link, const std::string& unit) {
            if (link < 0 || link >= a.model().linkCount()) {
              throw linkIndexError(link, a.model().linkCount());
            }
            return Eigen::VectorXd(a.model().link(link).natural_frequencies *
                                   frequencyUnitScale(unit));
          },
          py::arg("link"), py::kw_only(), py::arg("unit") = "Hz",
          "Natural frequencies of one link as a cantilever carrying everything outboard of it "
          "(its tip mass, the later links and the payload, as rigid loads at its tip), from its "
          "own modes, lowest first, in Hz (unit='rad/s' for angular frequencies); link counts "
          "from 0. For clamped-mass modes these are the shapes' own frequencies; for "
          "clamped-free modes under a load, the Rayleigh-Ritz frequencies of the loaded link "
          "(without a load, the shapes' own). modal_damping gives each of these modes its ratio.")
      .def("mode_shapes", &modeShapes, py::arg("link"), py::arg("x"), py::arg("derivative") = 0,
           "phi_ij(x) of link `link` (0-based) at positions x [m] along it: an array (modes, "
           "len(x)); derivative 1 gives phi', 2 phi''. Clamped-free shapes are normalised so that "
           "|phi_ij(L)| = 2; clamped-mass shapes are not normalised (the coefficient of "
           "cosh(beta x) - cos(beta x) is 1; docs/model.md, \"Clamped-mass modes\").")
      .def("deformed_points", &deformedPoints, py::arg("q"), py::arg("points_per_link") = 21,
           py::arg("magnification") = 1.0,
           "Points of every link in the world frame for the state q: an array (links, "
           "points_per_link, 2), m. With magnification k: the straight arm at the same hub "
           "angles plus k times the true arm's deviation from it (links stay joined; 1 is the "
           "true shape).")
      .def("__repr__", [](const ArmModel& a) {
        return "flexarm.Model(" + std::to_string(a.model().linkCount()) + " links, " +
               std::to_string(a.model().coordinateCount()) + " coordinates)";
      });

  m.def(
      "mass_matrix",
      [](ArmModel& a, const Eigen::VectorXd& q) {
        a.checkCoordinates(q, "q");
        massMatrix(a.model(), a.workspace(), q);
        return Eigen::MatrixXd(a.workspace().mass_matrix);
      },
      py::arg("model"), py::arg("q"), "Generalised inertia I(q) (n x n, symmetric).");
  m.def(
      "forward_dynamics",
      [](ArmModel& a, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
         const std::optional<Eigen::VectorXd>& torques) {
        a.checkCoordinates(q, "q");
        a.checkCoordinates(v, "v");
        const Eigen::VectorXd forces = appliedForces(a, torques);
        forwardDynamics(a.model(), a.workspace(), q, v, forces);
        return Eigen::VectorXd(a.workspace().accelerations);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("torques") = py::none(),
      "q'' for the state (q, v) under joint torques (N entries) or generalised forces (n "
      "entries), with gravity, elasticity and modal damping. O(N) articulated-body recursion.");
  m.def(
      "inverse_dynamics",
      [](ArmModel& a, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
         const Eigen::VectorXd& acc) {
        a.checkCoordinates(q, "q");
        a.checkCoordinates(v, "v");
        a.checkCoordinates(acc, "a");
        inverseDynamics(a.model(), a.workspace(), q, v, acc);
        return Eigen::VectorXd(a.workspace().generalized_forces);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
      "Generalised forces Q = I a + h + g + K q + D v producing the acceleration a.");
  m.def(
      "velocity_products",
      [](ArmModel& a, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
        a.checkCoordinates(q, "q");
        a.checkCoordinates(v, "v");
        velocityProducts(a.model(), a.workspace(), q, v);
        return Eigen::VectorXd(a.workspace().generalized_forces);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), "The velocity-product vector h(q, v).");
  m.def(
      "gravity_forces",
      [](ArmModel& a, const Eigen::VectorXd& q) {
        a.checkCoordinates(q, "q");
        gravityForces(a.model(), a.workspace(), q);
        return Eigen::VectorXd(a.workspace().generalized_forces);
      },
      py::arg("model"), py::arg("q"), "The generalised gravity force g(q) = dV_g/dq.");
  m.def(
      "elastic_forces",
      [](ArmModel& a, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
        a.checkCoordinates(q, "q");
        a.checkCoordinates(v, "v");
        Eigen::VectorXd forces(a.model().coordinateCount());
        elasticForces(a.model(), q, v, forces);
        return forces;
      },
      py::arg("model"), py::arg("q"), py::arg("v"), "K q + D v (zero on the theta rows).");
  m.def("energies", &energies, py::arg("model"), py::arg("q"), py::arg("v"),
        "Energies of the state, J: a dict with kinetic, elastic, gravity (zero at y = 0), total.");
  m.def(
      "tip_position",
      [](ArmModel& a, const Eigen::VectorXd& q) {
        a.checkCoordinates(q, "q");
        return Eigen::Vector2d(tipPosition(a.model(), a.workspace(), q));
      },
      py::arg("model"), py::arg("q"), "The last link's tip (x, y), m, deflection included.");
  m.def(
      "tip_jacobian",
      [](ArmModel& a, const Eigen::VectorXd& q) {
        a.checkCoordinates(q, "q");
        tipJacobian(a.model(), a.workspace(), q);
        return Eigen::MatrixXd(a.workspace().tip_jacobian);
      },
      py::arg("model"), py::arg("q"), "d(tip)/dq, 2 x n.");
  m.def(
      "tip_deflections",
      [](ArmModel& a, const Eigen::VectorXd& q) {
        a.checkCoordinates(q, "q");
        Eigen::VectorXd deflections(a.model().linkCount());
        tipDeflections(a.model(), q, deflections);
        return deflections;
      },
      py::arg("model"), py::arg("q"), "u_i(L_i) of every link, m.");
  m.def(
      "closed_loop_modes",
      [](ArmModel& a, const Eigen::VectorXd& theta, const std::optional<Eigen::VectorXd>& kp,
         const std::optional<Eigen::VectorXd>& kd) {
        a.checkJoints(theta, "theta");
        JointImpedance impedance;
        if (kp.has_value() != kd.has_value()) {
          throw py::value_error("kp, kd: give both PD gains or neither (free joints)");
        }
        if (kp) {
          a.checkJoints(*kp, "kp");
          a.checkJoints(*kd, "kd");
          impedance.stiffness = *kp;
          impedance.damping = *kd;
        }
        return modesToDict(closedLoopModes(a.model(), a.workspace(), theta, impedance));
      },
      py::arg("model"), py::arg("theta"), py::arg("kp") = py::none(), py::arg("kd") = py::none(),
      "Modes of the arm linearised at rest at hub angles theta [rad] with PD gains as joint "
      "stiffness and damping (none: free joints): a dict with frequency_hz, damping_ratio and "
      "elastic_energy_fraction (arrays, lowest first; the last the share of each mode's energy "
      "in the links' bending, at least 0.5 for a link mode), real_eigenvalues [1/s] and the "
      "equilibrium q.");
  m.def(
      "rotating_modes",
      [](ArmModel& a, const Eigen::VectorXd& theta, double hub_rate) {
        a.checkJoints(theta, "theta");
        try {
          return modesToDict(rotatingModes(a.model(), a.workspace(), theta, hub_rate));
        } catch (const InputError& error) {
          throw InputError(std::string("hub_rate: ") + error.what());
        }
      },
      py::arg("model"), py::arg("theta"), py::arg("hub_rate"),
      "Modes of the links about a steady rotation: the first hub turning at hub_rate [rad/s], "
      "the other joints held at theta [rad]; the same dict as closed_loop_modes, the equilibrium "
      "with the steady centrifugal deflections.");
  m.def(
      "clamped_frequencies",
      [](ArmModel& a, const Eigen::VectorXd& theta, const std::string& unit) {
        a.checkJoints(theta, "theta");
        return Eigen::VectorXd(clampedFrequencies(a.model(), a.workspace(), theta) *
                               frequencyUnitScale(unit));
      },
      py::arg("model"), py::arg("theta"), py::kw_only(), py::arg("unit") = "Hz",
      "Natural frequencies of the undamped arm with every joint held at theta, lowest first, in Hz "
      "(unit='rad/s' for angular frequencies).");

  py::class_<Scenario>(m, "Scenario", "A scenario file, read and validated.")
      .def_readonly("source", &Scenario::source)
      .def(
          "model",
          [](const Scenario& s) { return std::make_unique<ArmModel>(Model::build(s.arm)); },
          "The arm of the scenario, as a Model.")
      .def(
          "initial_state",
          [](const Scenario& s) {
            const Model model = Model::build(s.arm);
            Eigen::VectorXd q, v;
            initialState(s, model, q, v);
            return py::make_tuple(q, v);
          },
          "(q0, v0) of the scenario.")
      .def_property_readonly("kp",
                             [](const Scenario& s) -> std::optional<Eigen::VectorXd> {
                               if (!s.control) {
                                 return std::nullopt;
                               }
                               return s.control->kp;
                             })
      .def_property_readonly("kd",
                             [](const Scenario& s) -> std::optional<Eigen::VectorXd> {
                               if (!s.control) {
                                 return std::nullopt;
                               }
                               return s.control->kd;
                             })
      .def_property_readonly("duration", [](const Scenario& s) { return s.simulation.duration; })
      .def_property_readonly("output_step",
                             [](const Scenario& s) { return s.simulation.output_step; })
      .def_property_readonly("rtol", [](const Scenario& s) { return s.simulation.rtol; })
      .def_property_readonly("atol", [](const Scenario& s) { return s.simulation.atol; })
      .def("__repr__", [](const Scenario& s) { return "flexarm.Scenario('" + s.source + "')"; });
  m.def(
      "load_scenario", [](const std::string& path) { return loadScenario(path); }, py::arg("path"),
      "Reads and validates a scenario file; raises flexarm.InputError('FILE: key: expected "
      "...') on anything malformed.");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& source) {
        return parseScenario(text, source);
      },
      py::arg("text"), py::arg("source") = "<string>",
      "The same from YAML text; `source` names it in messages.");
}

}  // namespace flexarm::python
