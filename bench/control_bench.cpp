// What a feedback law costs (issue 13): one call of each built-in law on the paper's arm following
// the semicircle, and study 8's unshaped run of each law end to end (figures only, as a sweep's
// run), with the integrator's counters. The laws:
//   0  PD on the hub angles (paper eq. 16);
//   1  PD with tip-deflection-rate feedback, Kv = 8 N m s/m (reads the modal coordinates);
//   2  LQR state feedback, Bryson's weights of scenarios/semicircle_lqr.yaml (a 2 x 12 gain).
#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::bench {
namespace {

const char* const kFlexible = FLEXARM_SOURCE_DIR "/scenarios/semicircle_flexible.yaml";
const char* const kLqr = FLEXARM_SOURCE_DIR "/scenarios/semicircle_lqr.yaml";

Scenario lawScenario(long law) {
  std::vector<ScenarioOverride> overrides;
  if (law == 1) {
    overrides = {{"control.type", "pd_deflection"}, {"control.deflection_rate_gain", "[8, 8]"}};
  }
  return loadScenario(law == 2 ? kLqr : kFlexible, overrides);
}

void setLabel(benchmark::State& bench, long law) {
  static const std::array<const char*, 3> names = {"pd", "pd_deflection", "lqr"};
  bench.SetLabel(names.at(static_cast<std::size_t>(law)));
}

void BM_ControllerTorques(benchmark::State& bench) {
  const Scenario scenario = lawScenario(bench.range(0));
  const Model model = Model::build(scenario.arm);
  const PathCommand command(trajectoryReference(scenario));
  const auto controller = makeController(model, *scenario.control, command);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.coordinateCount());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.coordinateCount());
  for (int k = 0; k < model.coordinateCount(); ++k) {
    q(k) = 1e-3 * (k + 1);
    v(k) = -2e-3 * (k + 1);
  }
  Eigen::VectorXd torques(model.linkCount());
  double t = 0.0;
  for (auto _ : bench) {
    // A new time each call, so that the command is evaluated as in a simulation.
    t = t < 2.9 ? t + 1e-4 : 0.0;
    controller->jointTorques(t, q, v, torques);
    benchmark::DoNotOptimize(torques.data());
  }
  setLabel(bench, bench.range(0));
}
BENCHMARK(BM_ControllerTorques)->DenseRange(0, 2, 1);

void BM_ControllersStudyRun(benchmark::State& bench) {
  const Scenario scenario = lawScenario(bench.range(0));
  Result result;
  for (auto _ : bench) {
    result = runScenario(scenario, RowStorage::kFiguresOnly);
    benchmark::DoNotOptimize(result.summary.final_tip.data());
  }
  bench.counters["steps"] = static_cast<double>(result.summary.steps);
  bench.counters["rhs"] = static_cast<double>(result.summary.rhs_evaluations);
  bench.counters["jac"] = static_cast<double>(result.summary.jacobian_evaluations);
  bench.counters["complete"] = result.summary.complete ? 1.0 : 0.0;
  setLabel(bench, bench.range(0));
}
BENCHMARK(BM_ControllersStudyRun)->DenseRange(0, 2, 1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flexarm::bench
