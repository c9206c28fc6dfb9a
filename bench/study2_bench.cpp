// Study 2 end to end (issue 6): scenarios/semicircle_flexible.yaml (the paper's arm, flexible, PD
// Kp = 200, Kd = 10, stiff) over its 3 s of motion, output every 1 ms (3001 rows), loaded with
// overrides {simulation.duration: 3.0, simulation.rtol, simulation.atol}.
//
//   BM_Study2Simulate/k  the simulate() call alone, the rows kept in memory;
//   BM_Study2Evaluate/k  runScenario() for the figures only, as a sweep's run: model, command
//                        (inverse kinematics of the path), controller, simulation, tracking
//                        metrics and summary;
//   BM_Study2InMemory/k  runScenario() keeping the rows (the Result fa.run returns), no files;
// with rtol = 10^(-k/2), atol = rtol / 100 (k = 0: the simulator's default tolerances). Counters:
// the error against a run at rtol 1e-11, atol 1e-13: the largest hub-angle difference over the
// rows (rad) and the largest tip-deflection difference relative to the largest tip deflection;
// steps, right-hand sides, Jacobians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/command/commands.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm::bench {
namespace {

const char* const kStudy2 = FLEXARM_SOURCE_DIR "/scenarios/semicircle_flexible.yaml";

class Rows final : public SampleSink {
 public:
  Rows(long rows, int n) : q(static_cast<std::size_t>(rows), Eigen::VectorXd::Zero(n)) {}
  void record(double, const Eigen::VectorXd& state, const Eigen::VectorXd&,
              const Eigen::VectorXd&) override {
    if (count < q.size()) {
      q[count] = state;
    }
    ++count;
  }
  std::vector<Eigen::VectorXd> q;
  std::size_t count = 0;
};

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

Scenario study2(double rtol, double atol) {
  std::vector<ScenarioOverride> overrides = {{"simulation.duration", "3.0"}};
  if (rtol > 0.0) {
    overrides.push_back({"simulation.rtol", number(rtol)});
    overrides.push_back({"simulation.atol", number(atol)});
  }
  return loadScenario(kStudy2, overrides);
}

// The pipeline's stages for the unshaped study 2, rows kept.
struct Study2Run {
  Scenario scenario;
  Model model;
  PathCommand command;
  Eigen::VectorXd q0, v0;
  explicit Study2Run(Scenario s)
      : scenario(std::move(s)),
        model(Model::build(scenario.arm)),
        command(trajectoryReference(scenario)) {
    initialState(scenario, model, q0, v0);
  }
  SimulationOutcome run(Rows& rows) {
    const auto controller = makeController(model, *scenario.control, command);
    return simulate(model, *controller, q0, v0, scenario.simulation, rows);
  }
};

const Rows& referenceRows() {
  static const Rows rows = [] {
    Study2Run setup(study2(1e-11, 1e-13));
    Rows r(outputRowCount(setup.scenario.simulation), setup.model.coordinateCount());
    setup.run(r);
    return r;
  }();
  return rows;
}

struct Errors {
  double hub = 0.0, tip = 0.0;
};
Errors compare(const Model& model, const Rows& rows, const Rows& reference) {
  Errors e;
  double largest_tip = 0.0;
  Eigen::VectorXd tip(model.linkCount()), tip_reference(model.linkCount());
  for (std::size_t k = 0; k < reference.q.size(); ++k) {
    for (int joint : model.jointIndices()) {
      e.hub = std::max(e.hub, std::abs(rows.q[k](joint) - reference.q[k](joint)));
    }
    tipDeflections(model, rows.q[k], tip);
    tipDeflections(model, reference.q[k], tip_reference);
    e.tip = std::max(e.tip, (tip - tip_reference).cwiseAbs().maxCoeff());
    largest_tip = std::max(largest_tip, tip_reference.cwiseAbs().maxCoeff());
  }
  e.tip /= largest_tip;
  return e;
}

double rtolOf(long k) {
  return k > 0 ? std::pow(10.0, -0.5 * static_cast<double>(k)) : 0.0;
}

void BM_Study2Simulate(benchmark::State& bench) {
  const double rtol = rtolOf(bench.range(0));
  Study2Run setup(study2(rtol, rtol * 1e-2));
  const Rows& reference = referenceRows();
  Rows rows(outputRowCount(setup.scenario.simulation), setup.model.coordinateCount());
  SimulationOutcome outcome;
  for (auto _ : bench) {
    rows.count = 0;
    outcome = setup.run(rows);
    benchmark::DoNotOptimize(rows.q.data());
  }
  const Errors errors = compare(setup.model, rows, reference);
  bench.counters["hub_err_rad"] = errors.hub;
  bench.counters["tip_err_rel"] = errors.tip;
  bench.counters["steps"] = static_cast<double>(outcome.steps);
  bench.counters["rhs"] = static_cast<double>(outcome.rhs_evaluations);
  bench.counters["jac"] = static_cast<double>(outcome.jacobian_evaluations);
  bench.counters["complete"] = outcome.complete ? 1.0 : 0.0;
}

void runInMemory(benchmark::State& bench, RowStorage storage) {
  const double rtol = rtolOf(bench.range(0));
  const Scenario scenario = study2(rtol, rtol * 1e-2);
  Result result;
  for (auto _ : bench) {
    result = runScenario(scenario, storage);
    benchmark::DoNotOptimize(result.summary.final_tip.data());
  }
  bench.counters["steps"] = static_cast<double>(result.summary.steps);
  bench.counters["complete"] = result.summary.complete ? 1.0 : 0.0;
}

void BM_Study2Evaluate(benchmark::State& bench) {
  runInMemory(bench, RowStorage::kFiguresOnly);
}
void BM_Study2InMemory(benchmark::State& bench) {
  runInMemory(bench, RowStorage::kKeep);
}

BENCHMARK(BM_Study2Simulate)->Arg(0)->DenseRange(4, 20, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Study2Evaluate)->Arg(0)->DenseRange(4, 20, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Study2InMemory)->Arg(0)->DenseRange(4, 20, 1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flexarm::bench
