// The cost of sensitivities and of a fit (issue 23), on study 2's arm (the paper's arm, flexible,
// PD, the semicircle and line, 5 s at 1 ms rows):
//
//   BM_RunWithSensitivities/k/r  runWithSensitivities() with the first k keys of kKeys (k = 0: the
//                                plain run through the same path, no sensitivities) at
//                                rtol = 10^-r, atol = rtol / 100;
//   BM_FitTwoParameters          flexarm fit's work for the first link's Young's modulus and the
//                                payload from 4 sensor columns read every 10 ms (data made once,
//                                from the arm with E 10 % low and a 50 g payload, 1 % noise).
// Counters: steps, and sensitivity right-hand sides per step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "flexarm/calibration/fit.hpp"
#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::bench {
namespace {

const char* const kStudy2 = FLEXARM_SOURCE_DIR "/scenarios/semicircle_flexible.yaml";

const std::vector<std::string> kKeys = {"arm.links[0].youngs_modulus", "arm.payload.mass",
                                        "arm.links[1].youngs_modulus", "control.kp[0]",
                                        "arm.links[0].modal_damping"};

const ScenarioText& study2Text() {
  static const ScenarioText text(readFileCapped(kStudy2, "scenario file", "scenario"), kStudy2);
  return text;
}

void BM_RunWithSensitivities(benchmark::State& bench) {
  const auto keys = static_cast<std::size_t>(bench.range(0));
  const double rtol = std::pow(10.0, -static_cast<double>(bench.range(1)));
  const std::vector<ScenarioOverride> overrides = {{"simulation.rtol", formatShortest(rtol)},
                                                   {"simulation.atol", formatShortest(rtol / 100)}};
  const std::vector<std::string> asked(kKeys.begin(), kKeys.begin() + static_cast<long>(keys));
  long steps = 0;
  for (auto _ : bench) {
    const Result result = runWithSensitivities(study2Text(), overrides, asked);
    steps = result.summary.steps;
    benchmark::DoNotOptimize(result.values.data());
  }
  bench.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_RunWithSensitivities)
    ->ArgsProduct({{0, 1, 2, 5}, {5, 7}})
    ->Unit(benchmark::kMillisecond);

void BM_FitTwoParameters(benchmark::State& bench) {
  const std::vector<ScenarioOverride> truth = {{"arm.links[0].youngs_modulus", "1.89e11"},
                                               {"arm.payload.mass", "0.05"}};
  const Result run = runScenario(study2Text().load(truth));
  const std::vector<std::string> columns = {"tip_deflection_1", "tip_deflection_2", "torque_1",
                                            "torque_2"};
  MeasuredSeries data;
  data.source = "measured.csv";
  data.columns = columns;
  const Eigen::Index rows = (run.rows() - 1) / 10 + 1;
  data.t.resize(rows);
  data.values.resize(rows, static_cast<Eigen::Index>(columns.size()));
  std::mt19937_64 generator(1);
  std::normal_distribution<double> normal;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const Eigen::VectorXd clean = run.columnValues(columns[c]);
    const double rms = std::sqrt(clean.squaredNorm() / static_cast<double>(clean.size()));
    for (Eigen::Index r = 0; r < rows; ++r) {
      data.t(r) = run.values(10 * r, 0);
      data.values(r, static_cast<Eigen::Index>(c)) = clean(10 * r) + 0.01 * rms * normal(generator);
    }
  }
  FitOptions options;
  options.parameters = {"arm.links[0].youngs_modulus", "arm.payload.mass"};
  int iterations = 0;
  for (auto _ : bench) {
    const FitReport report = fitScenario(study2Text(), {}, &data, nullptr, options);
    iterations = report.iterations;
    benchmark::DoNotOptimize(report.cost);
  }
  bench.counters["iterations"] = iterations;
}
BENCHMARK(BM_FitTwoParameters)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace flexarm::bench
