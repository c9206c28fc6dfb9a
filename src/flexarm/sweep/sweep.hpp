#pragma once
// Parameter sweeps (docs/sweeps.md): a grid or a Monte Carlo draw over numeric keys of a base
// scenario, run in parallel, one CSV row per run. A run's inputs depend only on the spec and its
// index, so a sweep can be split into shards (contiguous blocks of indices, for a cluster's job
// array) and an interrupted sweep resumes from the rows it had finished.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "flexarm/common/names.hpp"
#include "flexarm/io/overrides.hpp"
#include "flexarm/io/scenario.hpp"

namespace flexarm::sweep {

/// The most runs a sweep may have (checked before anything is allocated).
inline constexpr std::uint64_t kMaxRuns = 10'000'000;

enum class Mode { kGrid, kMonteCarlo };
inline constexpr NameTable<Mode, 2> kModeNames{
    {{Mode::kGrid, "grid"}, {Mode::kMonteCarlo, "monte_carlo"}}};
/// How a parameter's values are given: listed (or a range), or drawn (Monte Carlo only).
enum class Distribution { kValues, kUniform, kNormal };
/// The words of `distribution:` (the listed values have none).
inline constexpr NameTable<Distribution, 2> kDrawnDistributionNames{
    {{Distribution::kUniform, "uniform"}, {Distribution::kNormal, "normal"}}};

struct Parameter {
  std::string key;       // scenario key path, e.g. "control.kp[0]"
  bool integer = false;  // a count (modes, degree): values are rounded to integers
  Distribution distribution = Distribution::kValues;
  std::vector<double> values;  // grid: the values in order; Monte Carlo: picked uniformly
  /// Values that are words or lists (shaper.type: [zv, zvd], control.kp: [[100, 100], ...]): their
  /// YAML text, in order; `values` then holds their positions 0, 1, ... in this list.
  std::vector<std::string> words;
  double low = 0.0, high = 0.0;  // uniform
  double mean = 0.0, std = 0.0;  // normal
};

struct Spec {
  std::filesystem::path file;         // the spec file, for messages
  std::filesystem::path scenario;     // the base scenario (relative paths are from the spec file)
  std::vector<ScenarioOverride> set;  // fixed overrides, applied before the parameters
  Mode mode = Mode::kGrid;
  std::vector<Parameter> parameters;
  std::uint64_t samples = 0;  // Monte Carlo
  std::uint64_t seed = 0;     // Monte Carlo
  std::string text;           // the spec file's text (fingerprints the partial results)

  /// Grid: the product of the value counts; Monte Carlo: samples.
  [[nodiscard]] std::uint64_t runCount() const;
};

/// Reads and validates a spec file (throws flexarm::InputError "FILE: key: expected ...").
Spec loadSpec(const std::filesystem::path& file);
/// The same from text; `file` names it in messages and relative scenario paths start from its
/// folder.
Spec parseSpec(const std::string& text, const std::filesystem::path& file);

/// The parameter values of run `index` (< runCount()), in the order of spec.parameters. Grid:
/// row-major, the last parameter varying fastest. Monte Carlo: drawn from std::mt19937_64 seeded
/// with splitmix64(seed + index), so a run's draw depends only on the seed and its index.
std::vector<double> runValues(const Spec& spec, std::uint64_t index);

/// The scenario overrides of run `index`: spec.set, then the parameters.
std::vector<ScenarioOverride> runOverrides(const Spec& spec, std::uint64_t index);

/// Shard `index` (1-based) of `count`: the runs [begin, end), contiguous, in index order; the
/// shards 1..count partition [0, runs) and differ in size by at most one run.
struct Shard {
  std::uint64_t index = 1;
  std::uint64_t count = 1;
};
struct IndexRange {
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
};
IndexRange shardRange(std::uint64_t runs, Shard shard);
/// Parses "K/N" (throws flexarm::UsageError).
Shard parseShard(const std::string& text);

struct Options {
  std::filesystem::path output;  // DIR: results.csv, .results.partial.csv while running
  unsigned threads = 0;          // 0: all cores
  Shard shard;
  /// Called after each finished run (from the thread that ran it, one call at a time) with the
  /// runs done and the total of this shard, resumed rows included.
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

struct Result {
  IndexRange range;               // the runs of this shard
  std::uint64_t resumed = 0;      // rows found in DIR/.results.partial.csv and not rerun
  std::uint64_t ran = 0;          // runs simulated now
  std::uint64_t incomplete = 0;   // rows with complete = 0 (diverged or refused), resumed included
  double seconds = 0.0;           // wall time of this invocation
  unsigned threads = 0;           // runs at a time
  std::filesystem::path results;  // DIR/results.csv
};

/// Runs the spec's runs of options.shard into options.output, resuming from a partial file left
/// by an interrupted run of the same spec, shard and scenario. The base scenario is checked first
/// (throws flexarm::InputError naming the spec, the scenario and the key).
Result run(const Spec& spec, const Options& options);

/// The header of results.csv for a spec (the base scenario gives the link and segment counts).
std::string resultsHeader(const Spec& spec);

// ---- The pieces of a sweep, for other drivers (the Python package's Dask sweep) --------------

/// A spec with its base scenario read and checked (with `set`, run 0's values and each
/// parameter's extremes), and the header of its results.
struct Prepared {
  Spec spec;
  std::string scenario_text;
  /// The same, parsed once for every run (io/scenario.hpp).
  std::shared_ptr<const ScenarioText> scenario;
  std::size_t links = 0;
  std::size_t segments = 0;
  std::string header;  // results.csv's first line, without '\n'
};
/// Throws flexarm::InputError naming the spec, the scenario and the key.
Prepared prepare(const Spec& spec);

/// Simulates run `index` and returns its results.csv line (with its '\n'). A refused scenario
/// (a draw out of range) or a failed simulation is a row with complete = 0 and its message;
/// nothing is thrown for either. Thread-safe: runs share nothing.
std::string runRow(const Prepared& prepared, std::uint64_t index);

/// The first line of the partial file of a shard: it ties the file to the spec, the scenario
/// and the shard.
std::string partialStamp(const Prepared& prepared, Shard shard);

/// What an interrupted sweep left.
struct Partial {
  std::uint64_t resumed = 0;           // rows found and kept
  std::uint64_t incomplete = 0;        // of those, with complete = 0
  std::vector<std::uint64_t> pending;  // the indices of `range` still to run, ascending
};
/// Opens the partial file of a sweep (creating it with the stamp and header), keeps its whole
/// rows of `range` and cuts a torn last line. Throws flexarm::InputError if it belongs to another
/// sweep or cannot be written.
Partial resumePartial(const std::filesystem::path& partial_path, const std::string& stamp,
                      const std::string& header, std::size_t parameters, IndexRange range);

/// Writes results_path (whole or not at all): the header, then the partial file's rows in index
/// order, each index once (a row appended twice, by a task that ran twice, is kept once); checks
/// that there are `total` of them; removes the partial file.
void mergePartial(const std::filesystem::path& partial_path,
                  const std::filesystem::path& results_path, const std::string& header,
                  std::uint64_t total);

}  // namespace flexarm::sweep
