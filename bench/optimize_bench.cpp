// The cost of flexarm optimize's work per SLSQP iteration (issue 24), on the paper's semicircle and
// line (0 g) with max_residual 1.19 mm and max_torque 0.5 N m, 14 variables:
//
//   BM_OptimizeCandidate/b   one candidate: its runs on the b arms of the band, on every core;
//   BM_OptimizeJacobian/b    the forward-difference Jacobian: a candidate per variable, each on
//                            the b arms, the candidates on every core.
// SLSQP's own work (a QP of 14 variables and a few hundred constraints) is small beside these;
// the whole optimisation is timed in docs/performance.md.
#include <benchmark/benchmark.h>

#include <string>

#include "flexarm/common/read_file.hpp"
#include "flexarm/optimize/timing_problem.hpp"

namespace flexarm::bench {
namespace {

const char* const kTask = FLEXARM_SOURCE_DIR "/scenarios/semicircle_flexible.yaml";

optimize::TimingProblem problemWith(int band_points) {
  return {readFileCapped(kTask, "scenario file", "scenario"),
          kTask,
          {{"optimize.max_residual", "1.19e-3"},
           {"optimize.max_torque", "0.5"},
           {"optimize.band_points", std::to_string(band_points)}}};
}

void BM_OptimizeCandidate(benchmark::State& bench) {
  const optimize::TimingProblem problem = problemWith(static_cast<int>(bench.range(0)));
  for (auto _ : bench) {
    benchmark::DoNotOptimize(problem.evaluate(problem.initialPoint()));
  }
}
BENCHMARK(BM_OptimizeCandidate)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OptimizeJacobian(benchmark::State& bench) {
  const optimize::TimingProblem problem = problemWith(static_cast<int>(bench.range(0)));
  const optimize::Candidate at = problem.evaluate(problem.initialPoint());
  for (auto _ : bench) {
    benchmark::DoNotOptimize(problem.jacobian(problem.initialPoint(), at));
  }
}
BENCHMARK(BM_OptimizeJacobian)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace flexarm::bench
