// `flexarm modes SCENARIO --theta-deg A,B,...` (or --theta in rad): the modes of the arm
// linearised at rest in that configuration under the scenario's feedback law (PD's gains as joint
// stiffness and damping; the deflection gains of pd_deflection; the LQR gain), or with its joints
// held when it has no controller (or prescribed joints), and gravity's stiffness when gravity is
// on; each mode with its character (a link mode or a joint mode, by the share of its energy in the
// links' bending). With --hub-rate W the links' modes about a steady rotation (the first hub
// turning at W, the other joints held); with --convergence the frequencies against the number of
// modes per link. Prints JSON.
#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/names.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"

namespace flexarm::cli {
namespace {

using nlohmann::ordered_json;

constexpr int kConvergenceMaxModes = 8;

ordered_json modeJson(const Mode& mode) {
  return {{"frequency_hz", mode.frequency_hz},
          {"damping_ratio", mode.damping_ratio},
          {"elastic_energy_fraction", mode.elastic_energy_fraction},
          {"character", isLinkMode(mode) ? "link" : "joint"}};
}

ordered_json modesJson(const ModalAnalysis& analysis, const Eigen::VectorXd& angles,
                       const char* joints) {
  ordered_json out;
  out["joints"] = joints;
  out["modes"] = ordered_json::array();
  for (const Mode& mode : analysis.modes) {
    out["modes"].push_back(modeJson(mode));
  }
  out["real_eigenvalues"] = analysis.real_eigenvalues;
  out["theta"] = std::vector<double>(angles.data(), angles.data() + angles.size());
  return out;
}

// The analysis a scenario's controller implies: its law's linear feedback (PD's gains as joint
// stiffness and damping, the deflection gains of pd_deflection, the LQR gain designed where the
// controller designs it, the run's initial hub angles), or, without a feedback law (no control,
// or prescribed joints), every joint held where it is.
struct Analysed {
  ModalAnalysis analysis;
  const char* joints = "held";
};

Analysed analyse(const Scenario& scenario, const Model& model, const Eigen::VectorXd& angles) {
  Workspace workspace(model);
  const bool feedback_law = scenario.control && scenario.control->law != ControlLaw::kPrescribed;
  if (!feedback_law) {
    return {rotatingModes(model, workspace, angles, 0.0), "held"};
  }
  const JointFeedback feedback = linearFeedback(model, *scenario.control, scenario.initial.theta);
  return {feedbackModes(model, workspace, angles, feedback), "closed_loop"};
}

// The held and the closed-loop frequencies with 1 to 8 modes on every flexible link, for each
// family of assumed modes: how many a result needs (docs/model.md, "How many modes").
ordered_json convergenceJson(const Scenario& scenario, const Eigen::VectorXd& angles) {
  ordered_json rows = ordered_json::array();
  for (const ModeShapes family : {ModeShapes::kClampedFree, ModeShapes::kClampedMass}) {
    for (int modes = 1; modes <= kConvergenceMaxModes; ++modes) {
      ArmParameters arm = scenario.arm;
      for (LinkParameters& link : arm.links) {
        if (link.modes > 0) {
          link.modes = modes;
          link.mode_shapes = family;
        }
      }
      arm.load_configuration.assign(angles.data(), angles.data() + angles.size());
      const Model model = Model::build(arm);
      Workspace workspace(model);
      ordered_json row;
      row["mode_shapes"] = std::string(nameOf(kModeShapesNames, family));
      row["modes_per_link"] = modes;
      const Eigen::VectorXd held =
          clampedFrequencies(model, workspace, angles) / (2.0 * std::numbers::pi);
      row["held_hz"] = std::vector<double>(held.data(), held.data() + held.size());
      if (scenario.control && scenario.control->law != ControlLaw::kPrescribed) {
        const Analysed closed = analyse(scenario, model, angles);
        ordered_json loop = ordered_json::array();
        for (const Mode& mode : closed.analysis.modes) {
          loop.push_back(modeJson(mode));
        }
        row["closed_loop"] = loop;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace

void registerModesCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "modes",
      "Modes of the arm linearised at rest in a configuration (JSON): closed-loop under "
      "the scenario's controller, held without one");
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
  auto convergence = std::make_shared<bool>(false);
  auto* convergence_flag = command->add_flag(
      "--convergence", *convergence,
      "Also tabulate the held and closed-loop frequencies with 1 to 8 modes per link, for "
      "clamped-free and clamped-mass modes");
  convergence_flag->excludes(rate_option);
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
    if (rate_option->count() > 0) {
      Workspace workspace(model);
      ModalAnalysis rotating;
      try {
        rotating = rotatingModes(model, workspace, angles, *hub_rate);
      } catch (const InputError& error) {
        // Name the file and the option, as every refusal does.
        throw InputError(*scenario + ": --hub-rate: " + error.what());
      }
      ordered_json out = modesJson(rotating, angles, "held");
      out["hub_rate"] = *hub_rate;
      out["geometric_stiffening"] = model.geometricStiffening();
      std::cout << out.dump(2) << "\n";
      return;
    }
    const Analysed analysed = analyse(loaded, model, angles);
    ordered_json out = modesJson(analysed.analysis, angles, analysed.joints);
    if (*convergence) {
      out["convergence"] = convergenceJson(loaded, angles);
    }
    std::cout << out.dump(2) << "\n";
  });
}

}  // namespace flexarm::cli
