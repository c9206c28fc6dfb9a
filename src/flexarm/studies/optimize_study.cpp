#include "flexarm/studies/optimize_study.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "flexarm/common/error.hpp"
#include "flexarm/common/read_file.hpp"

namespace flexarm {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// The commands each case shows, in order, by their optimize.json names (the EI and ZVDD of the
// baseline's space; ZVDD in both spaces for a tip path).
std::vector<std::pair<std::string, std::string>> shownCommands(const ordered_json& report) {
  const bool path = report["commands"].contains("zvdd_path");
  std::vector<std::pair<std::string, std::string>> shown{{"unshaped", "unshaped"},
                                                         {"zvdd_joint", "ZVDD, joint space"}};
  if (path) {
    shown.emplace_back("zvdd_path", "ZVDD, path space");
    shown.emplace_back("ei_path", "EI, path space");
  } else {
    shown.emplace_back("ei_joint", "EI, joint space");
  }
  shown.emplace_back("optimized", "optimised timing");
  return shown;
}

ordered_json millimetres(const ordered_json& metres) {
  return metres.is_number() ? ordered_json(1e3 * metres.get<double>()) : ordered_json(nullptr);
}

// The largest of a list of numbers (nulls skipped), in mm; null when none.
ordered_json largestMillimetres(const ordered_json& values) {
  double largest = -1.0;
  for (const ordered_json& value : values) {
    if (value.is_number()) {
      largest = std::max(largest, value.get<double>());
    }
  }
  return largest >= 0.0 ? ordered_json(1e3 * largest) : ordered_json(nullptr);
}

}  // namespace

ordered_json optimizeStudy(const StudySpec& study, const fs::path& folder,
                           const decltype(ReproduceOptions::optimizer)& optimizer) {
  if (!optimizer) {
    throw InputError(study.file.string() +
                     ": kind: optimize needs the optimiser of flexarm's Python package (run it "
                     "with flexarm reproduce)");
  }
  ordered_json comparison;
  comparison["title"] =
      "Each command on the band's arms: motion time, residual once it rests, peak torque, error "
      "to the path";
  comparison["columns"] = {"case",
                           "command",
                           "motion time [s]",
                           "residual, first mode −10 % [mm]",
                           "residual, nominal [mm]",
                           "residual, first mode +10 % [mm]",
                           "peak torque, joint 1 [N m]",
                           "peak torque, joint 2 [N m]",
                           "largest error to the path [mm]"};
  comparison["rows"] = ordered_json::array();
  ordered_json optimisation;
  optimisation["title"] = "The optimisation of each case";
  optimisation["columns"] = {"case",
                             "residual bound [mm]",
                             "torque bound [N m]",
                             "optimised motion [s]",
                             "baseline",
                             "baseline motion [s]",
                             "shorter than the baseline [%]",
                             "SLSQP iterations",
                             "simulated candidates",
                             "time [s]",
                             "answer"};
  optimisation["rows"] = ordered_json::array();
  // The cases' folders, in the rows' order (the figure draws a panel for each).
  optimisation["cases"] = ordered_json::array();
  for (const StudyRun& run : study.optimize_cases) {
    optimisation["cases"].push_back(run.name);
    const fs::path out = folder / run.name;
    optimizer(run.scenario, run.set, out);
    const ordered_json report = ordered_json::parse(
        readFileCapped(out / "optimize.json", "optimize.json", "optimisation report"));
    for (const auto& [name, label] : shownCommands(report)) {
      const ordered_json& figures = report["commands"][name];
      const ordered_json& residual = figures["residual"];
      const ordered_json& torque = figures["max_torque"];
      comparison["rows"].push_back(
          {run.label, label, figures["motion_time"], millimetres(residual.front()),
           millimetres(residual[residual.size() / 2]), millimetres(residual.back()),
           torque.empty() ? ordered_json(nullptr) : torque[0],
           torque.size() < 2 ? ordered_json(nullptr) : torque[1],
           largestMillimetres(figures["max_error_to_path"])});
    }
    const double motion = report["motion_time"].get<double>();
    const double baseline = report["baseline"]["motion_time"].get<double>();
    const ordered_json& solver = report["solver"];
    optimisation["rows"].push_back({run.label, 1e3 * report["max_residual"].get<double>(),
                                    report["constraints"]["max_torque"]["bound"], motion,
                                    report["baseline"]["command"], baseline,
                                    100.0 * (1.0 - motion / baseline), solver["iterations"],
                                    solver["evaluations"], solver["seconds"], solver["answer"]});
  }
  comparison["note"] =
      "The band's arms: every link's stiffness scaled until the first closed-loop link mode at "
      "the start is 0.9 to 1.1 times the nominal one, each arm given the command designed on "
      "the nominal arm. Residual: the tip's largest distance from the end point over the "
      "residual window once the command rests.";
  return ordered_json::array({comparison, optimisation});
}

}  // namespace flexarm
