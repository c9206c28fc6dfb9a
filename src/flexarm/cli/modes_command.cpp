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
#include <numbers>
#include <optional>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/modes_report.hpp"

namespace flexarm::cli {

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
    std::optional<double> rate;
    if (rate_option->count() > 0) {
      rate = *hub_rate;
    }
    try {
      std::cout << modesReport(loaded, model, angles, rate, *convergence) << "\n";
    } catch (const InputError& error) {
      if (!rate) {
        throw;
      }
      // Name the file and the option, as every refusal does.
      throw InputError(*scenario + ": --hub-rate: " + error.what());
    }
  });
}

}  // namespace flexarm::cli
