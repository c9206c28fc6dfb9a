// Cost of one evaluation of the equations of motion: the recursive algorithms of the library for
// the paper's arm and for chains of 2..16 links, and the paper's literal block-matrix products.
#include <benchmark/benchmark.h>

#include "arms.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "literal_denoc.hpp"

namespace flexarm::bench {
namespace {

// The paper's arm, two modes per link: forward dynamics (mass matrix, velocity products, forces
// and solve, all in one O(N) recursion).
void timeForwardDynamics(benchmark::State& bench, const ArmParameters& arm) {
  const Model model = Model::build(arm);
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    forwardDynamics(model, ws, s.q, s.v, s.applied);
    benchmark::DoNotOptimize(ws.accelerations.data());
    benchmark::ClobberMemory();
  }
}

void BM_PaperArm_ForwardDynamics(benchmark::State& bench) {
  timeForwardDynamics(bench, paperArm());
}
BENCHMARK(BM_PaperArm_ForwardDynamics);

// The same arm with geometric stiffening (the foreshortened kinematics) on, with a motor's mass at
// the elbow and clamped-mass modes: the cost of the exact foreshortening terms.
void BM_PaperArm_ForwardDynamicsStiffened(benchmark::State& bench) {
  ArmParameters arm = paperArm();
  arm.geometric_stiffening = true;
  arm.links[0].tip_mass = 0.3;
  arm.links[0].tip_inertia = 1e-4;
  for (LinkParameters& link : arm.links) {
    link.mode_shapes = ModeShapes::kClampedMass;
  }
  arm.load_configuration = {0.0, 0.0};
  timeForwardDynamics(bench, arm);
}
BENCHMARK(BM_PaperArm_ForwardDynamicsStiffened);

void BM_PaperArm_MassMatrix(benchmark::State& bench) {
  const Model model = Model::build(paperArm());
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    massMatrix(model, ws, s.q);
    benchmark::DoNotOptimize(ws.mass_matrix.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PaperArm_MassMatrix);

void BM_PaperArm_VelocityProducts(benchmark::State& bench) {
  const Model model = Model::build(paperArm());
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    velocityProducts(model, ws, s.q, s.v);
    benchmark::DoNotOptimize(ws.generalized_forces.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PaperArm_VelocityProducts);

void BM_PaperArm_InverseDynamics(benchmark::State& bench) {
  const Model model = Model::build(paperArm());
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    inverseDynamics(model, ws, s.q, s.v, s.applied);
    benchmark::DoNotOptimize(ws.generalized_forces.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PaperArm_InverseDynamics);

// The literal eq. 6 for the paper's arm, I q'' = Q - h - g - K q - D q' solved densely.
void BM_PaperArm_LiteralForwardDynamics(benchmark::State& bench) {
  const Model model = Model::build(paperArm());
  literal::LiteralDenoc paper(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(paper.forwardDynamics(s.q, s.v, s.applied).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PaperArm_LiteralForwardDynamics);

void BM_PaperArm_LiteralMassMatrix(benchmark::State& bench) {
  const Model model = Model::build(paperArm());
  literal::LiteralDenoc paper(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(paper.massMatrix(s.q).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PaperArm_LiteralMassMatrix);

// Chains of N links with two modes each: time per evaluation, and per link.
void setPerLink(benchmark::State& bench, int links) {
  bench.counters["per_link"] =
      benchmark::Counter(static_cast<double>(links), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_Chain_ForwardDynamics(benchmark::State& bench) {
  const int links = static_cast<int>(bench.range(0));
  const Model model = Model::build(chainArm(links));
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    forwardDynamics(model, ws, s.q, s.v, s.applied);
    benchmark::DoNotOptimize(ws.accelerations.data());
    benchmark::ClobberMemory();
  }
  setPerLink(bench, links);
}
BENCHMARK(BM_Chain_ForwardDynamics)->DenseRange(2, 16, 2);

void BM_Chain_InverseDynamics(benchmark::State& bench) {
  const int links = static_cast<int>(bench.range(0));
  const Model model = Model::build(chainArm(links));
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    inverseDynamics(model, ws, s.q, s.v, s.applied);
    benchmark::DoNotOptimize(ws.generalized_forces.data());
    benchmark::ClobberMemory();
  }
  setPerLink(bench, links);
}
BENCHMARK(BM_Chain_InverseDynamics)->DenseRange(2, 16, 2);

void BM_Chain_MassMatrix(benchmark::State& bench) {
  const int links = static_cast<int>(bench.range(0));
  const Model model = Model::build(chainArm(links));
  Workspace ws(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    massMatrix(model, ws, s.q);
    benchmark::DoNotOptimize(ws.mass_matrix.data());
    benchmark::ClobberMemory();
  }
  setPerLink(bench, links);
}
BENCHMARK(BM_Chain_MassMatrix)->DenseRange(2, 16, 2);

void BM_Chain_LiteralForwardDynamics(benchmark::State& bench) {
  const int links = static_cast<int>(bench.range(0));
  const Model model = Model::build(chainArm(links));
  literal::LiteralDenoc paper(model);
  State s = sampleState(model);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(paper.forwardDynamics(s.q, s.v, s.applied).data());
    benchmark::ClobberMemory();
  }
  setPerLink(bench, links);
}
BENCHMARK(BM_Chain_LiteralForwardDynamics)->DenseRange(2, 16, 2);

}  // namespace
}  // namespace flexarm::bench
