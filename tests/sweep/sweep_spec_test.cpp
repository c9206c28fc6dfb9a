// The sweeps library: specs and their errors, grid expansion, Monte Carlo determinism, shards.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "flexarm/common/error.hpp"
#include "flexarm/sweep/sweep.hpp"

namespace flexarm::sweep {
namespace {

const std::filesystem::path kFile = "/specs/s.yaml";

Spec parse(const std::string& text) {
  return parseSpec(text, kFile);
}

std::string errorOf(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SweepSpec, GridIsRowMajorWithTheLastParameterFastest) {
  const Spec spec = parse(R"(
scenario: ../scenarios/base.yaml
set: {simulation.duration: 0.5, shaper.type: zvdd}
parameters:
  - {key: arm.payload.mass, values: [0.0, 0.025]}
  - {key: "control.kp[0]", range: [100, 300], count: 3}
)");
  EXPECT_EQ(spec.mode, Mode::kGrid);
  EXPECT_EQ(spec.scenario, std::filesystem::path("/specs/../scenarios/base.yaml"));
  ASSERT_EQ(spec.set.size(), 2U);
  EXPECT_EQ(spec.set[1].key, "shaper.type");
  EXPECT_EQ(spec.set[1].value, "zvdd");
  ASSERT_EQ(spec.runCount(), 6U);
  const std::vector<std::vector<double>> expected = {{0.0, 100},   {0.0, 200},   {0.0, 300},
                                                     {0.025, 100}, {0.025, 200}, {0.025, 300}};
  for (std::uint64_t k = 0; k < 6; ++k) {
    EXPECT_EQ(runValues(spec, k), expected[k]) << "run " << k;
  }
  const std::vector<ScenarioOverride> overrides = runOverrides(spec, 4);
  ASSERT_EQ(overrides.size(), 4U);
  EXPECT_EQ(overrides[2].key, "arm.payload.mass");
  EXPECT_EQ(overrides[2].value, "0.025");
  EXPECT_EQ(overrides[3].key, "control.kp[0]");
  EXPECT_EQ(overrides[3].value, "200");
}

TEST(SweepSpec, RangeIsALinspaceWithExactEnds) {
  const Spec spec = parse(
      "scenario: a.yaml\nparameters: [{key: shaper.frequency_scale, range: [0.7, "
      "1.3], count: 7}]\n");
  ASSERT_EQ(spec.parameters[0].values.size(), 7U);
  EXPECT_EQ(spec.parameters[0].values.front(), 0.7);
  EXPECT_EQ(spec.parameters[0].values.back(), 1.3);
  EXPECT_NEAR(spec.parameters[0].values[3], 1.0, 1e-15);
}

TEST(SweepSpec, CountsAreIntegers) {
  const Spec spec = parse(
      "scenario: a.yaml\nparameters: [{key: 'arm.links[1].modes', range: [1, 3], count: 5}]\n");
  EXPECT_TRUE(spec.parameters[0].integer);
  EXPECT_EQ(spec.parameters[0].values, (std::vector<double>{1, 2, 2, 3, 3}));
  EXPECT_EQ(runOverrides(spec, 1).back().value, "2");
  EXPECT_NE(
      errorOf("scenario: a.yaml\nparameters: [{key: 'arm.links[0].modes', values: [1, 2.5]}]\n")
          .find("/specs/s.yaml: parameters[0].values[1]: expected an integer"),
      std::string::npos);
  const Spec drawn = parse(
      "scenario: a.yaml\nmode: monte_carlo\nsamples: 50\nparameters: [{key: 'arm.links[0].modes', "
      "distribution: uniform, low: 0, high: 4}]\n");
  for (std::uint64_t k = 0; k < 50; ++k) {
    const double modes = runValues(drawn, k)[0];
    EXPECT_EQ(modes, std::round(modes));
    EXPECT_GE(modes, 0);
    EXPECT_LE(modes, 4);
  }
}

const char* kMonteCarlo = R"(
scenario: a.yaml
mode: monte_carlo
samples: 2000
seed: 42
parameters:
  - {key: arm.payload.mass, distribution: uniform, low: 0.01, high: 0.05}
  - {key: shaper.frequency_scale, distribution: normal, mean: 1.0, std: 0.1}
  - {key: "control.kd[0]", values: [5, 10, 20]}
)";

TEST(SweepSpec, MonteCarloDependsOnlyOnSeedAndIndex) {
  const Spec spec = parse(kMonteCarlo);
  ASSERT_EQ(spec.runCount(), 2000U);
  // The same values whatever order the runs are drawn in, and from a fresh parse.
  const std::vector<double> late = runValues(spec, 1999);
  const std::vector<double> early = runValues(spec, 3);
  const Spec again = parse(kMonteCarlo);
  EXPECT_EQ(runValues(again, 3), early);
  EXPECT_EQ(runValues(again, 1999), late);
  EXPECT_NE(runValues(spec, 4), early);
  // Another seed, other values.
  Spec other = spec;
  other.seed = 43;
  EXPECT_NE(runValues(other, 3), early);
  // The distributions.
  double sum = 0.0, sum_squares = 0.0;
  std::set<double> kd;
  for (std::uint64_t k = 0; k < spec.runCount(); ++k) {
    const std::vector<double> values = runValues(spec, k);
    EXPECT_GE(values[0], 0.01);
    EXPECT_LT(values[0], 0.05);
    sum += values[1];
    sum_squares += values[1] * values[1];
    kd.insert(values[2]);
  }
  const double mean = sum / 2000.0;
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum_squares / 2000.0 - mean * mean), 0.1, 0.01);
  EXPECT_EQ(kd, (std::set<double>{5, 10, 20}));
}

TEST(SweepShards, PartitionTheRunsIntoContiguousBlocks) {
  for (std::uint64_t runs : {0, 1, 2, 7, 10, 1000, 9999991}) {
    for (std::uint64_t count : {1, 2, 3, 7, 13, 1000}) {
      std::uint64_t next = 0;
      for (std::uint64_t k = 1; k <= count; ++k) {
        const IndexRange range = shardRange(runs, {k, count});
        EXPECT_EQ(range.begin, next) << runs << " runs, shard " << k << "/" << count;
        EXPECT_LE(range.end - range.begin, runs / count + 1);
        EXPECT_GE(range.end - range.begin, runs / count);
        next = range.end;
      }
      EXPECT_EQ(next, runs);
    }
  }
  EXPECT_EQ(parseShard("3/16").index, 3U);
  EXPECT_EQ(parseShard("3/16").count, 16U);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "/2", "1/2x", "-1/2"}) {
    EXPECT_THROW((void)parseShard(bad), UsageError) << bad;
  }
}

TEST(SweepSpec, ErrorsNameTheFileAndKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"scenario: a.yaml\nparameters: [{key: a.b, values: [1]}]\nfoo: 1\n", "/specs/s.yaml: foo: "},
      {"parameters: [{key: a.b, values: [1]}]\n", "/specs/s.yaml: scenario: expected"},
      {"scenario: a.yaml\nmode: random\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: mode: expected grid or monte_carlo, got 'random'"},
      {"scenario: a.yaml\nparameters: []\n", "/specs/s.yaml: parameters: expected a list"},
      {"scenario: a.yaml\nparameters: [{key: a.b}]\n",
       "/specs/s.yaml: parameters[0]: expected "
       "exactly one of values"},
      {"scenario: a.yaml\nparameters: [{key: a.b, values: [1], range: [0, 1]}]\n",
       "/specs/s.yaml: parameters[0]: expected exactly one"},
      {"scenario: a.yaml\nparameters: [{key: a.b, values: [~]}]\n",
       "/specs/s.yaml: parameters[0].values[0]: expected a number, a word or a list"},
      {"scenario: a.yaml\nparameters: [{key: a.b, range: [1, 0], count: 3}]\n",
       "/specs/s.yaml: parameters[0].range: expected [low, high]"},
      {"scenario: a.yaml\nparameters: [{key: a.b, range: [0, 1]}]\n",
       "/specs/s.yaml: parameters[0].count: expected"},
      {"scenario: a.yaml\nparameters: [{key: a.b, range: [0, 1], count: 2.5}]\n",
       "/specs/s.yaml: parameters[0].count: expected an integer"},
      {"scenario: a.yaml\nparameters: [{key: a.b, distribution: uniform, low: 0, high: 1}]\n",
       "/specs/s.yaml: parameters[0].distribution: only for mode monte_carlo"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 3\nparameters: [{key: a.b, range: [0, 1], "
       "count: 2}]\n",
       "/specs/s.yaml: parameters[0].range: only for mode grid"},
      {"scenario: a.yaml\nmode: monte_carlo\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: samples: expected an integer from 1 to 10000000"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 0\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: samples: expected an integer from 1"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 3\nseed: -1\nparameters: [{key: a.b, "
       "values: [1]}]\n",
       "/specs/s.yaml: seed: expected an integer from 0"},
      {"scenario: a.yaml\nsamples: 3\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: samples: only for mode monte_carlo"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 3\nparameters: [{key: a.b, distribution: "
       "normal, mean: 1, std: -1}]\n",
       "/specs/s.yaml: parameters[0].std: expected a non-negative number"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 3\nparameters: [{key: a.b, distribution: "
       "normal, mean: 1, std: 1, low: 0}]\n",
       "/specs/s.yaml: parameters[0].low: not used with distribution normal"},
      {"scenario: a.yaml\nmode: monte_carlo\nsamples: 3\nparameters: [{key: a.b, distribution: "
       "beta}]\n",
       "/specs/s.yaml: parameters[0].distribution: expected uniform or normal, got 'beta'"},
      {"scenario: a.yaml\nparameters: [{key: a.b, values: [1]}, {key: a.b, values: [2]}]\n",
       "/specs/s.yaml: parameters[1].key: expected a key not swept twice"},
      {"scenario: a.yaml\nset: {a.b: 3}\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: parameters[0].key: expected a key not also in set"},
      {"scenario: a.yaml\nset: [1]\nparameters: [{key: a.b, values: [1]}]\n",
       "/specs/s.yaml: set: expected a map"},
      {"scenario: [a.yaml\n", "/specs/s.yaml: line "},
  };
  for (const auto& [text, message] : cases) {
    const std::string error = errorOf(text);
    EXPECT_EQ(error.rfind(message, 0), 0U) << text << "\n  gave: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(SweepSpec, TooManyRunsAreRefusedBeforeAllocating) {
  const std::string error = errorOf(
      "scenario: a.yaml\nparameters:\n  - {key: a.b, range: [0, 1], count: 10000}\n"
      "  - {key: a.c, range: [0, 1], count: 10000}\n");
  EXPECT_EQ(error.rfind("/specs/s.yaml: parameters[1].count: expected at most 1000 values", 0), 0U)
      << error;
  EXPECT_EQ(errorOf("scenario: a.yaml\nmode: monte_carlo\nsamples: 10000001\nparameters: [{key: "
                    "a.b, values: [1]}]\n")
                .rfind("/specs/s.yaml: samples: expected an integer from 1 to 10000000", 0),
            0U);
}

}  // namespace
}  // namespace flexarm::sweep
