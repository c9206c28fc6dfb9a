#include "flexarm/pipeline/run.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm {

Result runScenario(const Scenario& scenario, RowStorage storage) {
  return runScenario(scenario, ControllerFactory(), storage);
}

Result runScenario(const Scenario& scenario, const ControllerFactory& controller,
                   RowStorage storage) {
  const auto start = std::chrono::steady_clock::now();
  const RunPlan plan(scenario, controller);
  RunRecorder recorder(plan.description(), storage);
  const SimulationOutcome outcome = plan.simulate(recorder);
  Result result = recorder.finish(outcome);
  result.summary.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Result runScenarioFile(const std::string& scenario_path,
                       const std::vector<ScenarioOverride>& overrides) {
  return runScenario(loadScenario(scenario_path, overrides));
}

void writeOutputs(const Result& result, const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    throw InputError(folder.string() + ": cannot create the output folder: " + error.message());
  }
  io::AtomicFile timeseries(folder / "timeseries.csv");
  io::writeCsv(timeseries.stream(), result.header, result.values.data(),
               static_cast<std::size_t>(result.values.rows()));
  timeseries.commit();
  io::writeFileAtomically(folder / "summary.json", summaryJson(result.summary));
}

void printRunReport(const Result& result, const std::filesystem::path& folder, std::ostream& out) {
  const Summary& summary = result.summary;
  out << result.source << ": " << (summary.complete ? "complete" : "INCOMPLETE") << ", "
      << summary.rows << " rows to t = " << summary.time_reached << " s in " << std::setprecision(3)
      << summary.compute_seconds * 1e3 << " ms (" << summary.steps << " steps)\n";
  out << "  max |tip deflection| [mm]:";
  for (Eigen::Index i = 0; i < summary.max_abs_tip_deflection.size(); ++i) {
    out << " link " << i + 1 << " " << std::setprecision(4)
        << summary.max_abs_tip_deflection(i) * 1e3;
  }
  // A millimetre figure, or "-" for one not measured (NaN).
  const auto mm = [](double metres) {
    std::ostringstream text;
    if (std::isnan(metres)) {
      text << "-";
    } else {
      text << std::setprecision(4) << metres * 1e3;
    }
    return text.str();
  };
  for (std::size_t k = 0; k < summary.tracking.size(); ++k) {
    const SegmentTracking& figures = summary.tracking[k];
    out << "\n  segment " << k + 1 << " (" << summary.segment_types[k]
        << "): max error to the path " << mm(figures.max_error_to_path) << " mm, to the command "
        << mm(figures.max_error_to_command) << " mm; time-aligned (includes the shaper's delay) "
        << mm(figures.max_error_time_aligned) << " mm";
    if (figures.command_max_deviation_from_path > 1e-6) {
      out << "; the shaped command itself strays " << mm(figures.command_max_deviation_from_path)
          << " mm from the path";
    }
  }
  if (summary.residual.measured) {
    out << "\n  residual after " << summary.residual.from_time << " s: tip within "
        << mm(summary.residual.max_tip_distance) << " mm of the end point";
  }
  if (summary.shaper.active()) {
    out << "\n  shaping: the motion ends " << std::setprecision(4)
        << summary.shaper.added_motion_time << " s later (the shaper's centroid delay "
        << summary.shaper.delay_s << " s)";
  }
  out << "\n  outputs: " << (folder / "timeseries.csv").string() << ", "
      << (folder / "summary.json").string() << "\n";
}

}  // namespace flexarm
