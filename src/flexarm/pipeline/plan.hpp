#pragma once
// The first stage of a run: from a scenario to the pieces the simulation needs, each built once.
//   scenario -> model, initial state -> command (a tip path's inverse kinematics or joint moves,
//   shaped) -> controller (or prescribed joints) -> (simulate into pipeline/derive.hpp's
//   RunRecorder)
// What the run knows of its start (the law's linear feedback and the closed-loop modes there) is
// analysed once, and shared by the warnings, an `auto` shaper's schedule and the LQR design.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {

/// The settling time a run gets after its command comes to rest when the scenario gives no
/// simulation.duration, s (long enough to see a residual vibration of 1 Hz or more twice).
inline constexpr double kSettlingTime = 2.0;

/// The analysis of a run's start under the scenario's feedback law: the law as linear feedback
/// (an LQR gain designed here, once) and the arm's closed-loop modes at the start under it.
struct StartAnalysis {
  const Model* arm = nullptr;  // null without a feedback law (no control, prescribed joints)
  Eigen::VectorXd hub_angles;  // the start's, where the law is linearised
  LinearLaw law;
  ModalAnalysis modes;
  [[nodiscard]] bool analysed() const { return arm != nullptr; }
  [[nodiscard]] const Model& model() const { return *arm; }
};

/// What a run built beside an experiment's (a perturbed run of a sensitivity or a fit) takes from
/// the experiment instead of building it: the inputs as they were run. A real arm whose parameters
/// differ from the model's still received the command the model's shaper designed, from the
/// controller the model's gains (and LQR design, and feed-forward) made.
enum class HeldInputs {
  kCommandAndController,  // the arm's parameters perturbed: command and law as run
  kCommand,               // the law's gains perturbed: its own law, on the command as run
};

/// Everything one run of a scenario simulates. Built in place and never moved: the controller
/// refers to the model and the command.
class RunPlan {
 public:
  /// Builds the model, the command, the controller (the scenario's law, or `controller`'s when
  /// given: then the start, at equilibrium, is that law's, while the scenario's control block still
  /// describes the law an `auto` shaper and the warnings analyse) and the initial state. Throws
  /// flexarm::InputError naming the scenario and the key for anything the scenario loader could
  /// not check on its own (a shaper's `auto` frequency without an oscillatory mode, an equilibrium
  /// that cannot be found, say).
  explicit RunPlan(const Scenario& scenario, const ControllerFactory& controller = {});
  /// The scenario's arm (its model, start and settings) with `held` taken from `experiment`
  /// (which must outlive this plan, and whose arm has the same coordinates). No warnings: they
  /// are the experiment's.
  RunPlan(const Scenario& scenario, const RunPlan& experiment, HeldInputs held);
  RunPlan(const RunPlan&) = delete;
  RunPlan& operator=(const RunPlan&) = delete;

  /// Simulates the plan into `sink` (with the controller, or the joints prescribed).
  SimulationOutcome simulate(SampleSink& sink) const;
  /// What the RunRecorder needs to know of this run.
  [[nodiscard]] RunDescription description() const;

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const Eigen::VectorXd& q0() const { return q0_; }
  [[nodiscard]] const Eigen::VectorXd& v0() const { return v0_; }
  [[nodiscard]] const SimulationSettings& settings() const { return settings_; }
  /// The unshaped command: the trajectory's (a tip path or joint moves), or the held angles.
  [[nodiscard]] const Command& unshaped() const { return *unshaped_; }
  /// The command the joints follow: the unshaped one, or it shaped.
  [[nodiscard]] const Command& command() const { return *command_; }
  /// The torque law (null when the joints are prescribed).
  [[nodiscard]] Controller* controller() const { return controller_; }
  [[nodiscard]] bool prescribed() const { return prescribed_; }
  [[nodiscard]] const ShaperFigures& shaper() const { return shaper_; }
  [[nodiscard]] const StartAnalysis& start() const { return start_; }
  /// The scenario's warnings and the plan's own (a shaper frequency far from every closed-loop
  /// mode, a loop faster than the output step shows): the run adds its findings after them.
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  // What every plan does first: the model, settings, start, segments and the kind of law.
  void prepare(const Scenario& scenario);
  // The start's analysis under the scenario's law (when it has one the joints do not override).
  void analyseStart(const Scenario& scenario);
  // The scenario's own law (or `factory`'s) on the command; then the equilibrium start and the
  // duration when the scenario gives none.
  void buildController(const Scenario& scenario, const ControllerFactory& factory);
  void finishStart(const Scenario& scenario);

  std::string source_;
  Model model_;
  Eigen::VectorXd q0_, v0_;
  SimulationSettings settings_;
  double settling_tolerance_ = 1e-3;  // m, metrics.settling_tolerance
  StartAnalysis start_;
  std::shared_ptr<const Command> unshaped_;
  std::shared_ptr<const Command> command_;
  std::unique_ptr<Controller> own_controller_;  // null when the law is held from an experiment
  Controller* controller_ = nullptr;            // the law: own_controller_'s, or the experiment's
  bool prescribed_ = false;
  bool has_trajectory_ = false;
  ShaperFigures shaper_;
  std::vector<std::string> segment_types_;  // per trajectory segment ("arc", "line", ...)
  std::vector<std::string> warnings_;
  std::vector<std::string> implausible_inputs_;  // the scenario's (Scenario::implausible_inputs)
  Eigen::VectorXd torque_limit_;                 // control.torque_limit; empty for none
};

/// The first closed-loop link mode of a plan's start (Hz); NaN without one (no feedback law).
double firstLinkModeHz(const RunPlan& plan);

}  // namespace flexarm
