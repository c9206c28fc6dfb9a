// The closed loop end to end: the paper's arm (two modes per link, no hub inertia: stiff) under PD
// control Kp = 200, Kd = 10 over 3 s, commanded a step of 0.1 rad on joint 1 (it excites every
// mode), at tolerances rtol = 1e-5 .. 1e-10 (atol = rtol / 100). Each run's time, and its error
// against a run at rtol = 1e-11, atol = 1e-13: the largest hub-angle difference over the output
// rows (rad) and the largest tip-deflection difference relative to the largest tip deflection.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "arms.hpp"
#include "flexarm/control/command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm::bench {
namespace {

// Keeps the rows preallocated (what a consumer writing a file would at least do).
class Rows final : public SampleSink {
 public:
  explicit Rows(long rows, int n) : q(static_cast<std::size_t>(rows), Eigen::VectorXd::Zero(n)) {}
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

struct StepRun {
  Model model = Model::build(paperArm());
  HoldCommand target{Eigen::Vector2d(0.1, 0.0)};
  ControllerSettings gains;
  SimulationSettings settings;
  StepRun() {
    gains.kp = Eigen::Vector2d(200, 200);
    gains.kd = Eigen::Vector2d(10, 10);
    settings.duration = 3.0;
    settings.output_step = 1e-3;
  }
  SimulationOutcome run(Rows& rows) {
    const auto controller = makeController(model, gains, target);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.coordinateCount());
    return simulate(model, *controller, zero, zero, settings, rows);
  }
};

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

const Rows& referenceRows() {
  static const Rows rows = [] {
    StepRun setup;
    setup.settings.rtol = 1e-11;
    setup.settings.atol = 1e-13;
    Rows r(outputRowCount(setup.settings), setup.model.coordinateCount());
    setup.run(r);
    return r;
  }();
  return rows;
}

// Argument: -log10(rtol); 0 for the simulator's default tolerances.
void BM_PaperArmPdStep3s(benchmark::State& bench) {
  StepRun setup;
  if (bench.range(0) > 0) {
    setup.settings.rtol = std::pow(10.0, -static_cast<double>(bench.range(0)));
    setup.settings.atol = setup.settings.rtol * 1e-2;
  }
  const Rows& reference = referenceRows();
  Rows rows(outputRowCount(setup.settings), setup.model.coordinateCount());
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
BENCHMARK(BM_PaperArmPdStep3s)->DenseRange(0, 10, 1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flexarm::bench
