#include "flexarm/pipeline/run.hpp"

#include <chrono>
#include <iomanip>

#include "flexarm/common/error.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm {

Result runScenario(const Scenario& scenario, RowStorage storage) {
  const auto start = std::chrono::steady_clock::now();
  const RunPlan plan(scenario);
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
  const Table table = timeseriesTable(result);
  io::AtomicFile timeseries(folder / "timeseries.csv");
  io::writeCsv(timeseries.stream(), table.header, table.values.data(),
               static_cast<std::size_t>(table.values.rows()));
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
  for (std::size_t k = 0; k < summary.tracking.size(); ++k) {
    out << "\n  segment " << k + 1 << ": max tracking error [mm] " << std::setprecision(4)
        << summary.tracking[k].max_error_time_aligned * 1e3 << " (time-aligned), "
        << summary.tracking[k].max_error_to_path * 1e3 << " (to the path)";
  }
  if (summary.residual.measured) {
    out << "\n  residual after " << summary.residual.from_time << " s: tip within "
        << std::setprecision(4) << summary.residual.max_tip_distance * 1e3
        << " mm of the end point";
  }
  if (summary.shaper.active() && summary.shaper.delay_s > 0.0) {
    out << "\n  delay added by shaping: " << std::setprecision(4) << summary.shaper.delay_s << " s";
  }
  out << "\n  outputs: " << (folder / "timeseries.csv").string() << ", "
      << (folder / "summary.json").string() << "\n";
}

}  // namespace flexarm
