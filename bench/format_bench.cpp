// The CSV's numbers: io::formatShortest against std::to_chars (the same text) on the magnitudes
// a run writes. Time per number.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <random>
#include <vector>

#include "flexarm/io/number_format.hpp"

namespace {

std::vector<double> csvLikeValues() {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> values;
  for (int k = 0; k < 57'000; ++k) {  // one study-2 file: 3001 rows of 19 numbers
    values.push_back(k % 19 == 0 ? 1e-3 * (k / 19) : unit(random) * std::pow(10.0, k % 9 - 6));
  }
  return values;
}

void BM_ToChars(benchmark::State& state) {
  const std::vector<double> values = csvLikeValues();
  char buffer[64];
  for (auto _ : state) {
    for (const double value : values) {
      benchmark::DoNotOptimize(std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(values.size()));
}
BENCHMARK(BM_ToChars)->Unit(benchmark::kMillisecond);

void BM_FormatShortest(benchmark::State& state) {
  const std::vector<double> values = csvLikeValues();
  char buffer[flexarm::io::kShortestDoubleChars];
  for (auto _ : state) {
    for (const double value : values) {
      benchmark::DoNotOptimize(flexarm::io::formatShortest(value, buffer));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(values.size()));
}
BENCHMARK(BM_FormatShortest)->Unit(benchmark::kMillisecond);

}  // namespace
