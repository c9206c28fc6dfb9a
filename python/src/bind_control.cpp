// Bindings of controllers, commands and the simulation of an arm in code (flexarm.simulate):
// built-in laws (PD, PD with deflection feedback, state feedback), any Python callable as a law,
// commands (tip paths, joint moves, arrays, any of them shaped), prescribed motion, and the
// linearisation and LQR design.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/control/digital_controller.hpp"
#include "flexarm/control/lqr.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

using CommandPointer = std::shared_ptr<const Command>;

// ---- Controller descriptions (what Python holds; the C++ law is made per simulation) ---------

/// Options every law has.
struct ActuatorOptions {
  std::optional<Eigen::VectorXd> torque_limit;
  double sample_rate = 0.0;
  std::string feedforward = "none";
};

struct PdSpec {
  Eigen::VectorXd kp, kd;
  ActuatorOptions options;
};

struct PdDeflectionSpec {
  Eigen::VectorXd kp, kd, deflection_gain, deflection_rate_gain;
  ActuatorOptions options;
};

struct StateFeedbackSpec {
  Eigen::MatrixXd gain;
  std::optional<Eigen::VectorXd> reference;
  std::optional<Eigen::VectorXd> reference_torques;
  ActuatorOptions options;
};

Feedforward parseFeedforward(const std::string& name) {
  return parseName(kFeedforwardNames, name, "feedforward");
}

std::string feedforwardName(const py::object& value) {
  return value.is_none() ? std::string("none") : value.cast<std::string>();
}

/// Any Python callable law(t, q, v) -> tau, called from the integrator (with the GIL taken for
/// the call). Its exception ends the simulation and reaches the caller of simulate.
class CallableController final : public Controller {
 public:
  CallableController(const Model& model, py::function law, const Command* command)
      : Controller(model, command), law_(std::move(law)) {}

 protected:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override {
    const py::gil_scoped_acquire gil;
    const py::object out = law_(t, Eigen::VectorXd(q), Eigen::VectorXd(v));
    const auto tau = out.cast<Eigen::VectorXd>();
    if (tau.size() != torques.size()) {
      throw py::value_error("controller: expected " + std::to_string(torques.size()) +
                            " joint torques from the callable, got " + std::to_string(tau.size()));
    }
    torques = tau;
  }

 private:
  py::function law_;
};

/// flexarm.DigitalController: a Python step(t, y) -> tau on the named measurements.
struct DigitalSpec {
  double rate = 0.0;
  py::function step;
  std::vector<std::string> measurements;
  MeasurementErrors errors;
  std::optional<Eigen::VectorXd> torque_limit;
};

class PythonDigitalController final : public DigitalController {
 public:
  PythonDigitalController(const Model& model, const DigitalSpec& spec, const Command* command)
      : DigitalController(model, spec.rate, spec.measurements, spec.errors, command),
        step_(spec.step) {}

 protected:
  void step(double t, const Eigen::VectorXd& y, Eigen::Ref<Eigen::VectorXd> torques) override {
    const py::gil_scoped_acquire gil;
    py::dict values;
    for (Eigen::Index k = 0; k < y.size(); ++k) {
      values[py::str(measurements()[static_cast<std::size_t>(k)])] = y(k);
    }
    const auto tau = step_(t, values).cast<Eigen::VectorXd>();
    if (tau.size() != torques.size()) {
      throw py::value_error("DigitalController: expected " + std::to_string(torques.size()) +
                            " joint torques from step, got " + std::to_string(tau.size()));
    }
    torques = tau;
  }

 private:
  py::function step_;
};

// Per-measurement errors from None, one number for all, or a dict by measurement name.
std::vector<double> perMeasurement(const py::object& given, const std::vector<std::string>& names,
                                   const char* what) {
  if (given.is_none()) {
    return {};
  }
  if (py::isinstance<py::dict>(given)) {
    const auto values = given.cast<py::dict>();
    std::vector<double> out(names.size(), 0.0);
    for (const auto& [key, value] : values) {
      const auto name = key.cast<std::string>();
      const auto found = std::find(names.begin(), names.end(), name);
      if (found == names.end()) {
        throw py::value_error(std::string(what) + ": '" + name + "' is not a measurement");
      }
      out[static_cast<std::size_t>(found - names.begin())] = value.cast<double>();
    }
    return out;
  }
  // Parentheses, not braces: n copies of the value, not a list of two.
  return std::vector<double>(names.size(),  // NOLINT(modernize-return-braced-init-list)
                             given.cast<double>());
}

/// A Python callable motion(t) -> (theta, dtheta, ddtheta) as the prescribed command.
class CallableMotion final : public Command {
 public:
  CallableMotion(py::function motion, int joints) : motion_(std::move(motion)), joints_(joints) {}
  [[nodiscard]] int jointCount() const override { return joints_; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    const py::gil_scoped_acquire gil;
    const auto values = motion_(t).cast<py::tuple>();
    if (values.size() != 3) {
      throw py::value_error("prescribed: expected (theta, dtheta, ddtheta) from the callable");
    }
    const auto put = [&](Eigen::Ref<Eigen::VectorXd> out, const py::handle& value,
                         const char* name) {
      const auto v = value.cast<Eigen::VectorXd>();
      if (v.size() != joints_) {
        throw py::value_error(std::string("prescribed: expected ") + std::to_string(joints_) +
                              " values of " + name + ", got " + std::to_string(v.size()));
      }
      out = v;
    };
    put(angles, values[0], "theta");
    put(rates, values[1], "dtheta");
    put(accelerations, values[2], "ddtheta");
  }

 private:
  py::function motion_;
  int joints_;
};

void applyOptions(Controller& controller, const ActuatorOptions& options, const ArmModel& arm) {
  if (options.feedforward != "none") {
    (void)parseFeedforward(options.feedforward);
    controller.addRigidFeedforward();
  }
  if (options.torque_limit) {
    arm.checkJoints(*options.torque_limit, "torque_limit");
    controller.setTorqueLimit(*options.torque_limit);
  }
  controller.setSampleRate(options.sample_rate);
}

// The C++ law of a controller description, following `command` (held by the caller).
std::unique_ptr<Controller> makeLaw(const ArmModel& arm, const py::object& description,
                                    const Command& command) {
  const Model& model = arm.model();
  std::unique_ptr<Controller> controller;
  ActuatorOptions options;
  if (py::isinstance<PdSpec>(description)) {
    const auto& pd = description.cast<const PdSpec&>();
    arm.checkJoints(pd.kp, "kp");
    arm.checkJoints(pd.kd, "kd");
    controller = std::make_unique<PD>(model, pd.kp, pd.kd, command);
    options = pd.options;
  } else if (py::isinstance<PdDeflectionSpec>(description)) {
    const auto& law = description.cast<const PdDeflectionSpec&>();
    arm.checkJoints(law.kp, "kp");
    arm.checkJoints(law.kd, "kd");
    arm.checkJoints(law.deflection_gain, "deflection_gain");
    arm.checkJoints(law.deflection_rate_gain, "deflection_rate_gain");
    controller = std::make_unique<PDDeflection>(model, law.kp, law.kd, law.deflection_gain,
                                                law.deflection_rate_gain, command);
    options = law.options;
  } else if (py::isinstance<StateFeedbackSpec>(description)) {
    const auto& law = description.cast<const StateFeedbackSpec&>();
    const Eigen::Index n = model.coordinateCount();
    if (law.gain.rows() != model.linkCount() || law.gain.cols() != 2 * n) {
      throw py::value_error("StateFeedback: expected a gain K of " +
                            std::to_string(model.linkCount()) + " x " + std::to_string(2 * n) +
                            " (joints x [q, v]), got " + std::to_string(law.gain.rows()) + " x " +
                            std::to_string(law.gain.cols()));
    }
    const Eigen::VectorXd reference = law.reference ? *law.reference : Eigen::VectorXd::Zero(2 * n);
    if (reference.size() != 2 * n) {
      throw py::value_error("StateFeedback: expected x_ref of " + std::to_string(2 * n) +
                            " entries ([q, v])");
    }
    const Eigen::VectorXd torques =
        law.reference_torques ? *law.reference_torques : Eigen::VectorXd::Zero(model.linkCount());
    arm.checkJoints(torques, "tau_ref");
    // Without an x_ref of its own the law follows the command's hub angles and rates.
    controller = std::make_unique<StateFeedback>(model, law.gain, reference, torques,
                                                 law.reference ? nullptr : &command);
    options = law.options;
  } else if (py::isinstance<DigitalSpec>(description)) {
    const auto& spec = description.cast<const DigitalSpec&>();
    controller = std::make_unique<PythonDigitalController>(model, spec, &command);
    if (spec.torque_limit) {
      arm.checkJoints(*spec.torque_limit, "torque_limit");
      controller->setTorqueLimit(*spec.torque_limit);
    }
    return controller;
  } else if (py::isinstance<py::function>(description) || py::hasattr(description, "__call__")) {
    controller =
        std::make_unique<CallableController>(model, description.cast<py::function>(), &command);
  } else {
    throw py::value_error(
        "controller: expected flexarm.PD, flexarm.PDDeflection, flexarm.StateFeedback, "
        "flexarm.DigitalController, a callable controller(t, q, v) -> tau, or None");
  }
  if (options.feedforward != "none" && py::isinstance<StateFeedbackSpec>(description) &&
      description.cast<const StateFeedbackSpec&>().reference) {
    throw py::value_error("StateFeedback: the rigid feed-forward needs the command (no x_ref)");
  }
  applyOptions(*controller, options, arm);
  return controller;
}

// The command for a Python object: a Command, or a Trajectory (its inverse kinematics for the arm).
CommandPointer commandFor(const ArmModel& arm, const py::object& command) {
  if (py::isinstance<Command>(command)) {
    return command.cast<CommandPointer>();
  }
  if (py::isinstance<trajectory::Trajectory>(command)) {
    std::vector<double> lengths;
    for (const LinkModel& link : arm.model().links()) {
      lengths.push_back(link.parameters.length);
    }
    return std::make_shared<PathCommand>(trajectory::PathInverseKinematics(
        command.cast<const trajectory::Trajectory&>(), trajectory::RigidArm(lengths)));
  }
  throw py::value_error(
      "command: expected a flexarm command (JointCommand, PathCommand, JointMoves, a shaped one) "
      "or a flexarm.Trajectory");
}

/// fa.simulate's native half.
Result simulateArm(ArmModel& arm, std::optional<Eigen::VectorXd> q0,
                   std::optional<Eigen::VectorXd> v0, double duration, double output_step,
                   const py::object& controller_description, const py::object& command_object,
                   const py::object& prescribed, double sample_rate, double rtol, double atol,
                   const std::string& method, long max_steps) {
  const Model& model = arm.model();
  const int n = model.coordinateCount();
  Eigen::VectorXd q = q0 ? *q0 : Eigen::VectorXd::Zero(n);
  Eigen::VectorXd v = v0 ? *v0 : Eigen::VectorXd::Zero(n);
  arm.checkCoordinates(q, "q0");
  arm.checkCoordinates(v, "v0");
  if (!(duration > 0.0) || !(output_step > 0.0)) {
    throw py::value_error("duration and output_step: expected positive times in s");
  }
  SimulationSettings settings;
  settings.duration = duration;
  settings.output_step = output_step;
  settings.rtol = rtol;
  settings.atol = atol;
  settings.max_steps = max_steps;
  settings.method = parseName(kIntegrationMethodNames, method, "method");
  if (!prescribed.is_none() && !controller_description.is_none()) {
    throw py::value_error(
        "controller, prescribed: the joints either follow a law or a prescribed "
        "motion, not both");
  }
  // The command: given, or the initial hub angles held.
  CommandPointer command;
  if (!prescribed.is_none()) {
    command =
        py::isinstance<Command>(prescribed) || py::isinstance<trajectory::Trajectory>(prescribed)
            ? commandFor(arm, prescribed)
            : std::make_shared<CallableMotion>(prescribed.cast<py::function>(), model.linkCount());
  } else if (!command_object.is_none()) {
    command = commandFor(arm, command_object);
  } else {
    Eigen::VectorXd hold(model.linkCount());
    for (int i = 0; i < model.linkCount(); ++i) {
      hold(i) = q(model.jointIndices()[static_cast<std::size_t>(i)]);
    }
    command = std::make_shared<HoldCommand>(hold);
  }
  if (command->jointCount() != model.linkCount()) {
    throw py::value_error("command: expected " + std::to_string(model.linkCount()) +
                          " hub angles (one per joint), the command has " +
                          std::to_string(command->jointCount()));
  }
  std::unique_ptr<Controller> controller;
  if (prescribed.is_none()) {
    controller = controller_description.is_none() ? std::make_unique<ZeroTorque>(model)
                                                  : makeLaw(arm, controller_description, *command);
    if (sample_rate > 0.0) {
      if (py::isinstance<DigitalSpec>(controller_description)) {
        throw py::value_error(
            "sample_rate: a DigitalController samples at its own rate; give it there");
      }
      controller->setSampleRate(sample_rate);
    }
  } else {
    // The prescribed motion starts where the state says: its hub angles are the motion's at 0.
    Eigen::VectorXd angles(model.linkCount()), rates(model.linkCount()),
        accelerations(model.linkCount());
    command->evaluate(0.0, angles, rates, accelerations);
    for (int i = 0; i < model.linkCount(); ++i) {
      q(model.jointIndices()[static_cast<std::size_t>(i)]) = angles(i);
      v(model.jointIndices()[static_cast<std::size_t>(i)]) = rates(i);
    }
  }
  // What the rows record: the command when one was given; its tip path and figures.
  RunDescription description;
  description.source = "simulate";
  description.model = &model;
  description.settings = settings;
  const bool described = !command_object.is_none() || py::isinstance<Command>(prescribed) ||
                         py::isinstance<trajectory::Trajectory>(prescribed);
  const auto* shaped = dynamic_cast<const ShapedCommand*>(command.get());
  if (described) {
    description.command = command.get();
    description.unshaped = shaped != nullptr ? &shaped->unshaped() : command.get();
    description.controller = controller.get();
    description.path = command->tipPath();
    description.settle_time = command->restTime();
    if (shaped != nullptr) {
      description.shaper.type = "custom";
      description.shaper.impulses = shaped->pieces().front().sequence.size();
      description.shaper.length_s = shaped->pieces().front().sequence.length();
      description.shaper.delay_s = shaped->pieces().front().sequence.centroid();
      description.shaper.added_motion_time = shaped->restTime() - shaped->unshaped().restTime();
    }
    for (std::size_t k = 0; k + 1 < description.unshaped->partTimes().size(); ++k) {
      description.segment_types.emplace_back("part");
    }
  }
  RunRecorder recorder(description, RowStorage::kKeep);
  SimulationOutcome outcome;
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release release;
    try {
      outcome = controller ? simulate(model, *controller, q, v, settings, recorder)
                           : simulatePrescribed(model, *command, q, v, settings, recorder);
    } catch (...) {
      // A user's callable raised (or returned the wrong size): the integration stopped there.
      failure = std::current_exception();
      outcome.complete = false;
      outcome.rows = recorder.rowsRecorded();
      outcome.time_reached = recorder.lastTime();
      outcome.message = "stopped by an exception from the controller or the prescribed motion";
    }
  }
  Result result = recorder.finish(outcome);
  result.summary.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failure) {
    // The exception reaches the caller as it was raised, its `result` attribute holding the rows
    // up to then.
    std::optional<py::error_already_set> raised;
    try {
      std::rethrow_exception(failure);
    } catch (py::error_already_set& error) {
      raised.emplace(std::move(error));
    } catch (py::builtin_exception& error) {
      error.set_error();
      raised.emplace();
    }
    raised->value().attr("result") = py::cast(std::move(result));
    throw std::move(*raised);
  }
  return result;
}

py::dict linearize(ArmModel& arm, const Eigen::VectorXd& theta) {
  arm.checkJoints(theta, "theta");
  const LinearizedArm linear = linearizeAtRest(arm.model(), arm.workspace(), theta);
  py::dict out;
  out["A"] = linear.A;
  out["B"] = linear.B;
  out["M"] = linear.mass;
  out["K"] = linear.stiffness;
  out["D"] = linear.damping;
  out["equilibrium"] = linear.equilibrium;
  out["holding_torques"] = linear.holding_torques;
  return out;
}

}  // namespace

void bindControl(py::module_& m) {
  // ---- Controllers -------------------------------------------------------------------------
  py::class_<PdSpec>(m, "PD",
                     "PD on the hub angles (paper eq. 16): tau = Kp (theta_d - theta) + Kd "
                     "(theta_d' - theta'), with the rigid arm's inverse dynamics of the command "
                     "as feed-forward if asked.")
      .def(py::init([](Eigen::VectorXd kp, Eigen::VectorXd kd, const py::object& feedforward,
                       std::optional<Eigen::VectorXd> torque_limit, double sample_rate) {
             (void)parseFeedforward(feedforwardName(feedforward));
             return PdSpec{std::move(kp),
                           std::move(kd),
                           {std::move(torque_limit), sample_rate, feedforwardName(feedforward)}};
           }),
           py::arg("kp"), py::arg("kd"), py::arg("feedforward") = py::none(), py::kw_only(),
           py::arg("torque_limit") = py::none(), py::arg("sample_rate") = 0.0,
           "kp [N m/rad], kd [N m s/rad] per joint; feedforward None or "
           "'rigid_inverse_dynamics'; torque_limit [N m] per joint; sample_rate [Hz] (zero-order "
           "hold; 0 continuous).")
      .def_readonly("kp", &PdSpec::kp)
      .def_readonly("kd", &PdSpec::kd);
  py::class_<PdDeflectionSpec>(
      m, "PDDeflection",
      "PD plus feedback of each link's tip deflection u_i(L_i) and its rate on joint i: tau_i = "
      "Kp_i (theta_d - theta) + Kd_i (theta_d' - theta') - Ku_i u_i - Kv_i u_i' (docs/control.md).")
      .def(py::init([](Eigen::VectorXd kp, Eigen::VectorXd kd, Eigen::VectorXd deflection_gain,
                       Eigen::VectorXd deflection_rate_gain, const py::object& feedforward,
                       std::optional<Eigen::VectorXd> torque_limit, double sample_rate) {
             (void)parseFeedforward(feedforwardName(feedforward));
             return PdDeflectionSpec{
                 std::move(kp),
                 std::move(kd),
                 std::move(deflection_gain),
                 std::move(deflection_rate_gain),
                 {std::move(torque_limit), sample_rate, feedforwardName(feedforward)}};
           }),
           py::arg("kp"), py::arg("kd"), py::arg("deflection_gain"),
           py::arg("deflection_rate_gain"), py::arg("feedforward") = py::none(), py::kw_only(),
           py::arg("torque_limit") = py::none(), py::arg("sample_rate") = 0.0,
           "deflection_gain Ku [N m/m], deflection_rate_gain Kv [N m s/m] per joint.");
  py::class_<StateFeedbackSpec>(
      m, "StateFeedback",
      "Full-state feedback tau = tau_ref - K (x - x_ref), x = [q, v]: K of N x 2n (flexarm.lqr "
      "designs one). Without x_ref, x_ref follows the command's hub angles and rates (its modal "
      "entries zero).")
      .def(py::init([](Eigen::MatrixXd K, std::optional<Eigen::VectorXd> x_ref,
                       std::optional<Eigen::VectorXd> tau_ref, const py::object& feedforward,
                       std::optional<Eigen::VectorXd> torque_limit, double sample_rate) {
             (void)parseFeedforward(feedforwardName(feedforward));
             return StateFeedbackSpec{
                 std::move(K),
                 std::move(x_ref),
                 std::move(tau_ref),
                 {std::move(torque_limit), sample_rate, feedforwardName(feedforward)}};
           }),
           py::arg("K"), py::arg("x_ref") = py::none(), py::arg("tau_ref") = py::none(),
           py::arg("feedforward") = py::none(), py::kw_only(), py::arg("torque_limit") = py::none(),
           py::arg("sample_rate") = 0.0)
      .def_readonly("K", &StateFeedbackSpec::gain);

  py::class_<DigitalSpec>(
      m, "DigitalController",
      "A digital controller that reads measurements, not states: step(t, y) -> tau is called once "
      "per sample (rate, Hz) with y a dict of the named outputs (any column of timeseries.csv "
      "that the arm's state gives: 'theta_1', 'dtheta_1', 'root_strain_1', 'root_moment_1', "
      "'tip_acceleration_x', 'x', ...; flexarm.outputs() lists them), optionally with Gaussian "
      "noise (a standard deviation for all, or a dict by name) and quantisation (a step, or a "
      "dict), and keeps its own state (filters, observers) from one sample to the next; the "
      "torques are held between samples. The sensors see the torques in effect before the "
      "sample.")
      .def(py::init([](double rate, py::function step, std::vector<std::string> measurements,
                       const py::object& noise, const py::object& quantization, std::uint64_t seed,
                       std::optional<Eigen::VectorXd> torque_limit) {
             DigitalSpec spec;
             spec.rate = rate;
             spec.step = std::move(step);
             spec.errors.noise = perMeasurement(noise, measurements, "noise");
             spec.errors.quantization = perMeasurement(quantization, measurements, "quantization");
             spec.errors.seed = seed;
             spec.measurements = std::move(measurements);
             spec.torque_limit = std::move(torque_limit);
             if (!(rate > 0.0)) {
               throw InputError("rate: expected a positive sample rate in Hz, got " +
                                std::to_string(rate));
             }
             return spec;
           }),
           py::arg("rate"), py::arg("step"), py::arg("measurements"), py::arg("noise") = py::none(),
           py::arg("quantization") = py::none(), py::arg("seed") = 0, py::kw_only(),
           py::arg("torque_limit") = py::none(),
           "rate [Hz]; step(t, y) -> tau (N joint torques); measurements: output names; noise, "
           "quantization: None, a number for every measurement or a dict by name (their units); "
           "seed of the noise.")
      .def_readonly("rate", &DigitalSpec::rate)
      .def_readonly("measurements", &DigitalSpec::measurements);

  // ---- Commands ----------------------------------------------------------------------------
  py::class_<Command, std::shared_ptr<Command>>(
      m, "Command",
      "A hub-angle command theta(t) (PathCommand, JointMoves, JointCommand, or one shaped by "
      "flexarm.shape).")
      .def(
          "evaluate",
          [](const Command& command, double t) {
            const int joints = command.jointCount();
            Eigen::VectorXd angles(joints), rates(joints), accelerations(joints);
            command.evaluate(t, angles, rates, accelerations);
            py::dict out;
            out["theta"] = angles;
            out["theta_rate"] = rates;
            out["theta_acceleration"] = accelerations;
            return out;
          },
          py::arg("t"), "theta [rad], theta_rate, theta_acceleration at t [s].")
      .def_property_readonly("rest_time", &Command::restTime, "when the command comes to rest, s")
      .def_property_readonly("part_times", &Command::partTimes,
                             "the boundaries of its rest-to-rest parts, s")
      .def_property_readonly("joint_count", &Command::jointCount);
  py::class_<JointCommand, Command, std::shared_ptr<JointCommand>>(
      m, "JointCommand",
      "Hub angles from arrays: t (K,) ascending and theta (K, N), interpolated by a natural cubic "
      "spline (continuous rates and accelerations); at rest before and after.")
      .def(py::init([](std::vector<double> t, Eigen::MatrixXd theta) {
             return std::make_shared<JointCommand>(std::move(t), std::move(theta), "command");
           }),
           py::arg("t"), py::arg("theta"));
  py::class_<PathCommand, Command, std::shared_ptr<PathCommand>>(
      m, "PathCommand",
      "The hub angles that make the rigid arm's tip follow a Trajectory (its inverse kinematics).")
      .def(py::init([](const trajectory::Trajectory& path, const std::vector<double>& link_lengths,
                       std::optional<Eigen::VectorXd> start_theta) {
             trajectory::ReachCheckOptions options;
             if (start_theta) {
               options.initial_seed = *start_theta;
             }
             return std::make_shared<PathCommand>(trajectory::PathInverseKinematics(
                 path, trajectory::RigidArm(link_lengths), options));
           }),
           py::arg("trajectory"), py::arg("link_lengths"), py::arg("start_theta") = py::none());
  py::class_<JointMoves, Command, std::shared_ptr<JointMoves>>(
      m, "JointMoves",
      "Joint-space moves from start_theta [rad]: segments as dicts {'type': 'joint', 'to': "
      "[...], 'duration': T, 'timing': 'quintic'} or {'type': 'spin_up', 'rate': [...], "
      "'duration': T}.")
      .def(py::init([](const Eigen::VectorXd& start, const py::list& segments) {
             std::vector<trajectory::SegmentSpec> specs;
             std::size_t k = 0;
             for (const auto& item : segments) {
               const std::string key = "segments[" + std::to_string(k++) + "]";
               const auto segment = item.cast<py::dict>();
               trajectory::SegmentSpec spec;
               spec.type = parseName(trajectory::kSegmentTypeNames,
                                     py::str(segment["type"]).cast<std::string>(), key + ".type");
               spec.duration = segment["duration"].cast<double>();
               if (segment.contains("timing")) {
                 spec.timing =
                     parseName(trajectory::kTimingLawNames,
                               py::str(segment["timing"]).cast<std::string>(), key + ".timing");
               }
               if (segment.contains("acceleration_fraction")) {
                 spec.acceleration_fraction = segment["acceleration_fraction"].cast<double>();
               }
               if (segment.contains("to")) {
                 spec.joint_target = segment["to"].cast<Eigen::VectorXd>();
               }
               if (segment.contains("rate")) {
                 spec.joint_rate = segment["rate"].cast<Eigen::VectorXd>();
               }
               specs.push_back(std::move(spec));
             }
             return std::make_shared<JointMoves>(
                 trajectory::JointTrajectory(start, specs, "JointMoves"));
           }),
           py::arg("start_theta"), py::arg("segments"));
  py::class_<HoldCommand, Command, std::shared_ptr<HoldCommand>>(m, "HoldCommand",
                                                                 "Fixed hub angles [rad].")
      .def(py::init<Eigen::VectorXd>(), py::arg("theta"));
  py::class_<ShapedCommand, Command, std::shared_ptr<ShapedCommand>>(
      m, "ShapedCommand", "A command convolved with shapers (flexarm.shape).")
      .def_property_readonly(
          "added_motion_time",
          [](const ShapedCommand& shaped) {
            return shaped.restTime() - shaped.unshaped().restTime();
          },
          "how much later than the unshaped command it comes to rest, s");

  m.def(
      "_shape",
      [](const CommandPointer& command, const std::vector<shaping::Shaper>& shapers,
         const std::string& scheme) -> std::shared_ptr<ShapedCommand> {
        if (shapers.size() == 1 && scheme == "whole") {
          return shapeWhole(command, shapers.front());
        }
        return shapeParts(command, shapers, parseName(kShaperSchemeNames, scheme, "scheme"));
      },
      py::arg("command"), py::arg("shapers"), py::arg("scheme"));

  // ---- Simulation, linearisation, LQR ------------------------------------------------------
  m.def("_simulate", &simulateArm, py::arg("model"), py::kw_only(), py::arg("q0") = py::none(),
        py::arg("v0") = py::none(), py::arg("duration") = 1.0, py::arg("output_step") = 1e-3,
        py::arg("controller") = py::none(), py::arg("command") = py::none(),
        py::arg("prescribed") = py::none(), py::arg("sample_rate") = 0.0, py::arg("rtol") = 1e-8,
        py::arg("atol") = 1e-10, py::arg("method") = "bdf", py::arg("max_steps") = 500000);
  m.def("linearize", &linearize, py::arg("model"), py::arg("theta"),
        "The arm linearised at rest at hub angles theta [rad] held by joint torques, about the "
        "static equilibrium of its deflections (under gravity): x' = A x + B tau for x = [q, v] "
        "- [equilibrium, 0]. A dict with A (2n x 2n), B (2n x N), M, K, D (n x n), equilibrium "
        "(q) and holding_torques (N m).");
  m.def(
      "_lqr_gain",
      [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
         const Eigen::MatrixXd& R) {
        const RiccatiSolution solution = solveContinuousRiccati(A, B, Q, R);
        return py::make_tuple(solution.gain, solution.P, solution.residual);
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"),
      "flexarm's own CARE solver (what control.type: lqr uses): (K, P, relative residual).");
  m.def(
      "lqr_weights",
      [](const ArmModel& arm, const Eigen::VectorXd& theta,
         const std::optional<Eigen::VectorXd>& tip_deflection,
         const std::optional<Eigen::VectorXd>& dtheta,
         const std::optional<Eigen::VectorXd>& tip_deflection_rate, double modal,
         const std::optional<Eigen::VectorXd>& torque) {
        LqrWeights weights;
        weights.theta = theta;
        weights.tip_deflection = tip_deflection.value_or(Eigen::VectorXd());
        weights.dtheta = dtheta.value_or(Eigen::VectorXd());
        weights.tip_deflection_rate = tip_deflection_rate.value_or(Eigen::VectorXd());
        weights.modal = modal;
        weights.torque = torque.value_or(Eigen::VectorXd::Ones(arm.model().linkCount()));
        Eigen::MatrixXd Q, R;
        lqrWeightMatrices(arm.model(), weights, Q, R);
        return py::make_tuple(Q, R);
      },
      py::arg("model"), py::arg("theta"), py::kw_only(), py::arg("tip_deflection") = py::none(),
      py::arg("dtheta") = py::none(), py::arg("tip_deflection_rate") = py::none(),
      py::arg("modal") = 0.0, py::arg("torque") = py::none(),
      "(Q, R) from weights on the hub angles, tip deflections and their rates, every modal "
      "coordinate and the torques, as control.lqr_weights builds them.");
}

}  // namespace flexarm::python
