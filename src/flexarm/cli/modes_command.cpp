// `flexarm modes SCENARIO --theta-deg A,B,...` (or --theta in rad): the modes of the arm
// linearised at rest in that configuration under the scenario's feedback law (PD's gains as joint
// stiffness and damping; the deflection gains of pd_deflection; the LQR gain), and gravity's
// stiffness when gravity is on; with --hub-rate W the links' modes about a steady rotation (the
// first hub turning at W, the other joints held). Prints JSON.
#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"

namespace flexarm::cli {
namespace {

nlohmann::ordered_json modesJson(const ModalAnalysis& analysis, const Eigen::VectorXd& angles) {
  nlohmann::ordered_json out;
  out["modes"] = nlohmann::json::array();
  for (const Mode& mode : analysis.modes) {
    out["modes"].push_back(
        {{"frequency_hz", mode.frequency_hz}, {"damping_ratio", mode.damping_ratio}});
  }
  out["real_eigenvalues"] = analysis.real_eigenvalues;
  out["theta"] = std::vector<double>(angles.data(), angles.data() + angles.size());
  return out;
}

}  // namespace

void registerModesCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "modes", "Closed-loop modes of the arm linearised at rest in a configuration (JSON)");
  auto scenario = std::make_shared<std::string>();
  auto theta = std::make_shared<std::vector<double>>();
  auto theta_deg = std::make_shared<std::vector<double>>();
  command->add_option("scenario", *scenario, "Scenario file (YAML)")->required();
  auto* radians =
      command->add_option("--theta", *theta, "Hub angles in rad, comma-separated")->delimiter(',');
  auto* degrees =
      command->add_option("--theta-deg", *theta_deg, "Hub angles in degrees, comma-separated")
          ->delimiter(',');
  radians->excludes(degrees);
  auto hub_rate = std::make_shared<double>(0.0);
  auto* rate_option =
      command->add_option("--hub-rate", *hub_rate,
                          "Modes about a steady rotation: the first hub turning at this rate "
                          "(rad/s), the other joints held; the controller takes no part");
  command->callback([=]() {
    const Scenario loaded = loadScenario(*scenario);
    const Model model = Model::build(loaded.arm);
    Eigen::VectorXd angles = loaded.initial.theta;
    const std::vector<double>& given = theta->empty() ? *theta_deg : *theta;
    const double scale = theta->empty() ? std::numbers::pi / 180.0 : 1.0;
    if (!given.empty()) {
      if (given.size() != static_cast<std::size_t>(model.linkCount())) {
        throw UsageError("--theta/--theta-deg: expected " + std::to_string(model.linkCount()) +
                         " angles (one per link), got " + std::to_string(given.size()));
      }
      for (std::size_t i = 0; i < given.size(); ++i) {
        angles(static_cast<Eigen::Index>(i)) = scale * given[i];
      }
    }
    Workspace workspace(model);
    ModalAnalysis analysis;
    if (rate_option->count() > 0) {
      ModalAnalysis rotating;
      try {
        rotating = rotatingModes(model, workspace, angles, *hub_rate);
      } catch (const InputError& error) {
        // Name the file and the option, as every refusal does.
        throw InputError(*scenario + ": --hub-rate: " + error.what());
      }
      nlohmann::ordered_json out = modesJson(rotating, angles);
      out["hub_rate"] = *hub_rate;
      out["geometric_stiffening"] = model.geometricStiffening();
      std::cout << out.dump(2) << "\n";
      return;
    }
    const bool feedback_law = loaded.control && loaded.control->law != ControlLaw::kPd &&
                              loaded.control->law != ControlLaw::kPrescribed;
    if (feedback_law) {
      // The law's own linear feedback: deflection gains included, and an LQR gain designed where
      // the controller designs it (the run's initial hub angles), wherever the arm is analysed.
      const JointFeedback feedback = linearFeedback(model, *loaded.control, loaded.initial.theta);
      analysis = feedbackModes(model, workspace, angles, feedback);
    } else {
      // PD: its gains as joint stiffness and damping. No control, or prescribed joints: the hub
      // angles held where they are, the links' modes alone.
      JointImpedance impedance;
      if (loaded.control && loaded.control->law == ControlLaw::kPd) {
        impedance.stiffness = loaded.control->kp;
        impedance.damping = loaded.control->kd;
      }
      analysis = closedLoopModes(model, workspace, angles, impedance);
    }
    std::cout << modesJson(analysis, angles).dump(2) << "\n";
  });
}

}  // namespace flexarm::cli
