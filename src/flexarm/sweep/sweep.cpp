#include "flexarm/sweep/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/parallel_for.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/io/yaml_reader.hpp"
#include "flexarm/pipeline/figures.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::sweep {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxParameters = 64;

std::string formatValue(double value, bool integer) {
  return integer ? std::to_string(std::llround(value)) : formatShortest(value);
}

/// A parameter's value as the scenario reads it: a number, or the word or list it stands for.
std::string parameterText(const Parameter& parameter, double value) {
  if (!parameter.words.empty()) {
    return parameter.words[static_cast<std::size_t>(std::llround(value))];
  }
  return formatValue(value, parameter.integer);
}

/// Counts (modes per link, a B-spline's degree) take integers.
bool isIntegerKey(const std::string& key) {
  std::string last = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  last = last.substr(0, last.find('['));
  return last == "modes" || last == "degree";
}

std::uint64_t unsignedInteger(const io::YamlReader& reader, const YAML::Node& node,
                              const std::string& key, std::uint64_t lowest, std::uint64_t highest) {
  const std::string expected =
      "an integer from " + std::to_string(lowest) + " to " + std::to_string(highest);
  if (!node.IsDefined() || !node.IsScalar()) {
    reader.fail(key, expected, node);
  }
  const std::string& text = node.Scalar();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < lowest ||
      value > highest) {
    reader.fail(key, expected, node);
  }
  return value;
}

Parameter readParameter(const io::YamlReader& reader, const YAML::Node& node,
                        const std::string& where, Mode mode, std::uint64_t max_count) {
  reader.allowOnly(
      node, where,
      {"key", "values", "range", "count", "distribution", "low", "high", "mean", "std"});
  Parameter parameter;
  parameter.key = reader.text(node["key"], where + ".key");
  parameter.integer = isIntegerKey(parameter.key);
  const int forms =
      (node["values"] ? 1 : 0) + (node["range"] ? 1 : 0) + (node["distribution"] ? 1 : 0);
  if (forms != 1) {
    reader.fail(where, "expected exactly one of values, range (with count) or distribution");
  }
  auto refuse = [&](std::initializer_list<const char*> keys, const std::string& why) {
    for (const char* name : keys) {
      if (node[name]) {
        reader.fail(where + "." + name, why);
      }
    }
  };
  if (const YAML::Node values = node["values"]) {
    refuse({"count", "low", "high", "mean", "std"}, "not used with values");
    if (!values.IsSequence() || values.size() == 0 || values.size() > max_count) {
      reader.fail(where + ".values",
                  "a list of 1 to " + std::to_string(max_count) + " values (at most " +
                      std::to_string(kMaxRuns) + " runs in all)",
                  values);
    }
    // Numbers, or else words and lists taken as the scenario's own text (any key it takes).
    bool numeric = true;
    for (const YAML::Node& value : values) {
      double number = 0.0;
      numeric = numeric && value.IsScalar() && YAML::convert<double>::decode(value, number);
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      const std::string key = where + ".values[" + std::to_string(k) + "]";
      if (!numeric) {
        if (!values[k].IsScalar() && !values[k].IsSequence() && !values[k].IsMap()) {
          reader.fail(key, "a number, a word or a list", values[k]);
        }
        parameter.words.push_back(io::flowText(values[k]));
        parameter.values.push_back(static_cast<double>(k));
        continue;
      }
      const double value = reader.number(values[k], key);
      if (parameter.integer && value != std::round(value)) {
        reader.fail(key, "an integer (" + parameter.key + " is a count)", values[k]);
      }
      parameter.values.push_back(value);
    }
    parameter.integer = parameter.integer && numeric;
  } else if (const YAML::Node range = node["range"]) {
    if (mode != Mode::kGrid) {
      reader.fail(where + ".range",
                  "only for mode grid (with monte_carlo use distribution: uniform, low, high)");
    }
    refuse({"low", "high", "mean", "std"}, "not used with range");
    const std::vector<double> bounds = reader.numbers(range, where + ".range", 2);
    if (bounds[0] > bounds[1]) {
      reader.fail(where + ".range", "[low, high] with low <= high", range);
    }
    if (!node["count"]) {
      reader.fail(where + ".count", "the number of values in the range", node["count"]);
    }
    const auto count = unsignedInteger(reader, node["count"], where + ".count", 1, kMaxRuns);
    if (count > max_count) {
      reader.fail(where + ".count",
                  "at most " + std::to_string(max_count) + " values here (at most " +
                      std::to_string(kMaxRuns) + " runs in all)",
                  node["count"]);
    }
    for (std::uint64_t k = 0; k < count; ++k) {
      double value = count == 1 ? bounds[0]
                                : bounds[0] + (bounds[1] - bounds[0]) * static_cast<double>(k) /
                                                  static_cast<double>(count - 1);
      if (k + 1 == count) {
        value = bounds[1];
      }
      parameter.values.push_back(parameter.integer ? std::round(value) : value);
    }
  } else {
    const YAML::Node distribution = node["distribution"];
    if (mode != Mode::kMonteCarlo) {
      reader.fail(where + ".distribution", "only for mode monte_carlo (use values or range)");
    }
    refuse({"count"}, "only with range");
    parameter.distribution =
        reader.choice(distribution, where + ".distribution", kDrawnDistributionNames);
    if (parameter.distribution == Distribution::kUniform) {
      refuse({"mean", "std"}, "not used with distribution uniform (low, high)");
      parameter.low = reader.number(node["low"], where + ".low");
      parameter.high = reader.number(node["high"], where + ".high");
      if (parameter.low > parameter.high) {
        reader.fail(where + ".high", "a number not below low", node["high"]);
      }
    } else {
      refuse({"low", "high"}, "not used with distribution normal (mean, std)");
      parameter.mean = reader.number(node["mean"], where + ".mean");
      parameter.std = reader.nonNegative(node["std"], where + ".std");
    }
  }
  return parameter;
}

// ---- Deterministic draws
// -------------------------------------------------------------------------

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1), from the top 53 bits (the same on every standard library, unlike
/// std::uniform_real_distribution).
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double draw(const Parameter& parameter, std::mt19937_64& rng) {
  switch (parameter.distribution) {
    case Distribution::kValues: {
      const auto n = parameter.values.size();
      const auto k = std::min<std::size_t>(
          n - 1, static_cast<std::size_t>(unit(rng) * static_cast<double>(n)));
      return parameter.values[k];
    }
    case Distribution::kUniform:
      return parameter.low + (parameter.high - parameter.low) * unit(rng);
    case Distribution::kNormal: {
      // Box-Muller; u1 in (0, 1] so that the logarithm is finite.
      const double u1 = 1.0 - unit(rng);
      const double u2 = unit(rng);
      return parameter.mean +
             parameter.std * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
  }
  return 0.0;
}

// ---- Results rows
// --------------------------------------------------------------------------------

using Layout = FigureLayout;

std::string header(const Spec& spec, const Layout& layout) {
  std::string line = "index";
  for (const Parameter& parameter : spec.parameters) {
    line += ',';
    line += parameter.key;
  }
  for (const std::string& name : sweepFigureHeader(layout)) {
    line += ',';
    line += name;
  }
  return line;
}

// A run's line: its index, the swept values, then its figures (pipeline/figures.hpp). A run
// refused before it simulated is a summary with no rows and its message.
std::string row(const Spec& spec, const Layout& layout, std::uint64_t index,
                const std::vector<double>& values, const Summary& summary) {
  std::string line = std::to_string(index);
  for (std::size_t k = 0; k < values.size(); ++k) {
    line += ',';
    const std::string text = parameterText(spec.parameters[k], values[k]);
    if (spec.parameters[k].words.empty()) {
      line += text;
    } else {
      io::appendCsvText(line, text);
    }
  }
  appendSweepFigures(summary, layout, line);
  line += '\n';
  return line;
}

std::uint64_t fingerprint(const std::string& text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (unsigned char c : text) {
    hash = (hash ^ c) * 0x100000001b3ULL;
  }
  return hash;
}

std::string hex(std::uint64_t value) {
  std::ostringstream out;
  out << std::hex << value;
  return out.str();
}

/// The index (first field) of a results row, if it is one.
bool rowIndex(const std::string& line, std::uint64_t& index) {
  const std::size_t comma = line.find(',');
  if (comma == std::string::npos || comma == 0) {
    return false;
  }
  const auto [end, error] = std::from_chars(line.data(), line.data() + comma, index);
  return error == std::errc() && end == line.data() + comma;
}

/// The value of the `complete` column (the field after the parameters).
bool rowComplete(const std::string& line, std::size_t parameters) {
  std::size_t position = 0;
  for (std::size_t k = 0; k <= parameters; ++k) {
    position = line.find(',', position);
    if (position == std::string::npos) {
      return false;
    }
    ++position;
  }
  return line.compare(position, 2, "1,") == 0;
}

Layout checkScenario(const Spec& spec, const std::string& text) {
  const std::string source = spec.scenario.string();
  auto check = [&](const std::vector<ScenarioOverride>& overrides, const std::string& what) {
    try {
      return parseScenario(text, source, overrides);
    } catch (const InputError& error) {
      throw InputError(spec.file.string() + ": " + what + ": " + error.what());
    }
  };
  std::vector<ScenarioOverride> base = spec.set;
  std::vector<double> first = runValues(spec, 0);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    base.push_back({spec.parameters[k].key, parameterText(spec.parameters[k], first[k])});
  }
  const Scenario scenario = check(base, "run 0");
  // Each parameter's extremes (the others at run 0's values): a bad value is refused before
  // anything is simulated. Values drawn from a normal distribution are checked at the mean; a
  // draw the scenario refuses becomes a row with complete = 0 and the reason in `message`.
  const std::size_t offset = spec.set.size();
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const Parameter& parameter = spec.parameters[k];
    std::vector<double> extremes;
    if (!parameter.words.empty()) {
      extremes = parameter.values;  // words and lists: each is tried
    } else if (parameter.distribution == Distribution::kValues) {
      const auto [low, high] =
          std::minmax_element(parameter.values.begin(), parameter.values.end());
      extremes = {*low, *high};
    } else if (parameter.distribution == Distribution::kUniform) {
      extremes = {parameter.low, parameter.high};
    } else {
      extremes = {parameter.mean};
    }
    for (double value : extremes) {
      std::vector<ScenarioOverride> overrides = base;
      overrides[offset + k].value = parameterText(parameter, value);
      (void)check(overrides, "parameters[" + std::to_string(k) + "] (" + parameter.key + " = " +
                                 overrides[offset + k].value + ")");
    }
  }
  Layout layout;
  layout.links = scenario.arm.links.size();
  layout.segments = scenario.trajectory ? scenario.trajectory->segments.size() : 0;
  return layout;
}

}  // namespace

std::uint64_t Spec::runCount() const {
  if (mode == Mode::kMonteCarlo) {
    return samples;
  }
  std::uint64_t runs = 1;
  for (const Parameter& parameter : parameters) {
    runs *= parameter.values.size();  // parseSpec keeps the product within kMaxRuns
  }
  return runs;
}

Spec loadSpec(const fs::path& file) {
  return parseSpec(readFileCapped(file, "sweep spec", "sweep spec"), file);
}

Spec parseSpec(const std::string& text, const fs::path& file) {
  const io::YamlReader reader(file.string());
  const YAML::Node root = io::parseYaml(text, file.string());
  try {
    if (!root.IsMap()) {
      reader.fail("(top level)", "a map with scenario, mode and parameters", root);
    }
    reader.allowOnly(root, "",
                     {"scenario", "description", "set", "mode", "parameters", "samples", "seed"});
    Spec spec;
    spec.file = file;
    spec.text = text;
    const fs::path scenario = reader.text(root["scenario"], "scenario");
    spec.scenario = scenario.is_absolute() ? scenario : file.parent_path() / scenario;
    if (root["description"]) {
      (void)reader.text(root["description"], "description");
    }
    spec.set = io::readOverrides(reader, root["set"], "set");
    if (root["mode"]) {
      spec.mode = reader.choice(root["mode"], "mode", kModeNames);
    }
    const YAML::Node parameters = root["parameters"];
    if (!parameters.IsDefined() || !parameters.IsSequence() || parameters.size() == 0 ||
        parameters.size() > kMaxParameters) {
      reader.fail("parameters", "a list of 1 to " + std::to_string(kMaxParameters) + " parameters",
                  parameters);
    }
    std::uint64_t runs = 1;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const std::string where = "parameters[" + std::to_string(k) + "]";
      Parameter parameter = readParameter(reader, parameters[k], where, spec.mode, kMaxRuns / runs);
      for (const Parameter& other : spec.parameters) {
        if (other.key == parameter.key) {
          reader.fail(where + ".key",
                      "expected a key not swept twice, got " + parameter.key + " again");
        }
      }
      for (const ScenarioOverride& fixed : spec.set) {
        if (fixed.key == parameter.key) {
          reader.fail(where + ".key", "expected a key not also in set, got " + parameter.key);
        }
      }
      if (spec.mode == Mode::kGrid) {
        if (runs > kMaxRuns / parameter.values.size()) {
          reader.fail("parameters", "at most " + std::to_string(kMaxRuns) +
                                        " runs in the grid (the product of the value counts)");
        }
        runs *= parameter.values.size();
      }
      spec.parameters.push_back(std::move(parameter));
    }
    if (spec.mode == Mode::kMonteCarlo) {
      spec.samples = unsignedInteger(reader, root["samples"], "samples", 1, kMaxRuns);
      if (root["seed"]) {
        spec.seed = unsignedInteger(reader, root["seed"], "seed", 0,
                                    std::numeric_limits<std::uint64_t>::max());
      }
    } else {
      for (const char* name : {"samples", "seed"}) {
        if (root[name]) {
          reader.fail(name, "only for mode monte_carlo");
        }
      }
    }
    return spec;
  } catch (const YAML::Exception& error) {
    throw InputError(file.string() + ": line " + std::to_string(error.mark.line + 1) + ": " +
                     error.msg);
  }
}

std::vector<double> runValues(const Spec& spec, std::uint64_t index) {
  std::vector<double> values(spec.parameters.size());
  if (spec.mode == Mode::kGrid) {
    for (std::size_t k = spec.parameters.size(); k-- > 0;) {
      const std::vector<double>& choices = spec.parameters[k].values;
      values[k] = choices[index % choices.size()];
      index /= choices.size();
    }
    return values;
  }
  std::mt19937_64 rng(splitmix64(spec.seed + index));
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const double value = draw(spec.parameters[k], rng);
    values[k] = spec.parameters[k].integer ? std::round(value) : value;
  }
  return values;
}

std::vector<ScenarioOverride> runOverrides(const Spec& spec, std::uint64_t index) {
  std::vector<ScenarioOverride> overrides = spec.set;
  const std::vector<double> values = runValues(spec, index);
  for (std::size_t k = 0; k < values.size(); ++k) {
    overrides.push_back({spec.parameters[k].key, parameterText(spec.parameters[k], values[k])});
  }
  return overrides;
}

IndexRange shardRange(std::uint64_t runs, Shard shard) {
  if (shard.count == 0 || shard.index == 0 || shard.index > shard.count) {
    throw UsageError("--shard: expected K/N with 1 <= K <= N");
  }
  // runs <= 1e7 and count <= 1e9 (parseShard), so the products fit in 64 bits.
  return {runs * (shard.index - 1) / shard.count, runs * shard.index / shard.count};
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  auto parse = [&](std::string_view part, std::uint64_t& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return !part.empty() && error == std::errc() && end == part.data() + part.size();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !parse(all.substr(0, slash), shard.index) ||
      !parse(all.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 ||
      shard.index > shard.count || shard.count > 1'000'000'000) {
    throw UsageError("--shard: expected K/N with 1 <= K <= N <= 1000000000, got '" + text + "'");
  }
  return shard;
}

Prepared prepare(const Spec& spec) {
  Prepared prepared;
  prepared.spec = spec;
  try {
    prepared.scenario_text = readFileCapped(spec.scenario, "scenario file", "scenario");
  } catch (const InputError& error) {
    throw InputError(spec.file.string() + ": scenario: " + error.what());
  }
  const Layout layout = checkScenario(spec, prepared.scenario_text);
  prepared.scenario =
      std::make_shared<const ScenarioText>(prepared.scenario_text, spec.scenario.string());
  prepared.links = layout.links;
  prepared.segments = layout.segments;
  prepared.header = header(spec, layout);
  return prepared;
}

std::string resultsHeader(const Spec& spec) {
  return prepare(spec).header;
}

std::string runRow(const Prepared& prepared, std::uint64_t index) {
  const Spec& spec = prepared.spec;
  const Layout layout{prepared.links, prepared.segments};
  const auto begun = std::chrono::steady_clock::now();
  const std::vector<double> values = runValues(spec, index);
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  };
  // Each run reads its own copy of the parsed scenario (with its overrides) and has its own model
  // and workspace.
  try {
    const Scenario scenario = prepared.scenario->load(runOverrides(spec, index));
    flexarm::Result result = runScenario(scenario, RowStorage::kFiguresOnly);
    result.summary.compute_seconds = elapsed();
    return row(spec, layout, index, values, result.summary);
  } catch (const std::exception& failure) {
    Summary refused;
    refused.message = failure.what();
    refused.compute_seconds = elapsed();
    return row(spec, layout, index, values, refused);
  }
}

std::string partialStamp(const Prepared& prepared, Shard shard) {
  // Ties a partial file to the spec, the scenario and the shard: a partial left by another sweep
  // in the same folder is refused rather than mixed in.
  return "# flexarm sweep partial results " +
         hex(fingerprint(prepared.header,
                         fingerprint(prepared.scenario_text, fingerprint(prepared.spec.text)))) +
         " shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

Partial resumePartial(const fs::path& partial_path, const std::string& stamp,
                      const std::string& columns, std::size_t parameters, IndexRange range) {
  // The rows a previous, interrupted run of this sweep finished. A last line without its '\n'
  // was torn by the interruption and is cut off (as is anything after a line that is not a row of
  // this range); the file is left holding the stamp, the header and the good rows.
  Partial partial;
  std::vector<bool> done(range.end - range.begin, false);
  std::error_code error;
  if (fs::exists(partial_path)) {
    std::ifstream in(partial_path, std::ios::binary);
    std::string line;
    std::uintmax_t good = 0;  // bytes of whole, valid lines
    if (std::getline(in, line) && !in.eof()) {
      if (line != stamp) {
        throw InputError(partial_path.string() +
                         ": left by a different sweep, scenario or shard; remove it to start "
                         "afresh, or use another output folder");
      }
      if (std::getline(in, line) && !in.eof() && line == columns) {
        good = stamp.size() + columns.size() + 2;
        while (std::getline(in, line) && !in.eof()) {
          std::uint64_t index = 0;
          if (!rowIndex(line, index) || index < range.begin || index >= range.end) {
            break;
          }
          if (!done[index - range.begin]) {
            done[index - range.begin] = true;
            ++partial.resumed;
            partial.incomplete += rowComplete(line, parameters) ? 0 : 1;
          }
          good += line.size() + 1;
        }
      }
    }
    in.close();
    fs::resize_file(partial_path, good, error);
    if (error) {
      throw InputError(partial_path.string() +
                       ": cannot truncate the torn last row: " + error.message());
    }
  }
  if (!fs::exists(partial_path) || fs::file_size(partial_path, error) == 0) {
    std::ofstream out(partial_path, std::ios::binary | std::ios::trunc);
    out << stamp << "\n" << columns << "\n" << std::flush;
    if (!out) {
      throw InputError(partial_path.string() + ": cannot write the partial results");
    }
  }
  for (std::uint64_t k = 0; k < done.size(); ++k) {
    if (!done[k]) {
      partial.pending.push_back(range.begin + k);
    }
  }
  return partial;
}

void mergePartial(const fs::path& partial_path, const fs::path& results_path,
                  const std::string& columns, std::uint64_t total) {
  // results.csv: the rows in index order, each once, written whole or not at all.
  std::vector<std::pair<std::uint64_t, std::streamoff>> rows;
  rows.reserve(total);
  std::ifstream in(partial_path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  for (std::streamoff offset = in.tellg(); std::getline(in, line); offset = in.tellg()) {
    std::uint64_t index = 0;
    if (rowIndex(line, index)) {
      rows.emplace_back(index, offset);
    }
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end(),
                         [](const auto& a, const auto& b) { return a.first == b.first; }),
             rows.end());
  if (rows.size() != total) {
    throw std::runtime_error("sweep: " + std::to_string(rows.size()) + " rows in " +
                             partial_path.string() + ", expected " + std::to_string(total));
  }
  in.clear();
  io::AtomicFile out(results_path);
  out.stream() << columns << "\n";
  for (const auto& [index, offset] : rows) {
    in.seekg(offset);
    std::getline(in, line);
    out.stream() << line << "\n";
  }
  out.commit();
  in.close();
  std::error_code error;
  fs::remove(partial_path, error);
}

Result run(const Spec& spec, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  const Prepared prepared = prepare(spec);
  Result result;
  result.range = shardRange(spec.runCount(), options.shard);
  const std::uint64_t total = result.range.end - result.range.begin;
  const fs::path partial_path = options.output / ".results.partial.csv";
  result.results = options.output / "results.csv";
  std::error_code error;
  fs::create_directories(options.output, error);
  if (error) {
    throw InputError(options.output.string() +
                     ": cannot create the output folder: " + error.message());
  }
  Partial partial = resumePartial(partial_path, partialStamp(prepared, options.shard),
                                  prepared.header, spec.parameters.size(), result.range);
  result.resumed = partial.resumed;
  result.incomplete = partial.incomplete;

  // The pending runs, several at a time; only the partial file and the progress callback are
  // shared, under the mutex.
  std::ofstream out(partial_path, std::ios::binary | std::ios::app);
  if (!out) {
    throw InputError(partial_path.string() + ": cannot write the partial results");
  }
  std::mutex mutex;
  std::uint64_t finished = result.resumed;
  if (options.progress) {
    options.progress(finished, total);
  }
  result.threads =
      partial.pending.empty() ? 0 : threadCount(options.threads, partial.pending.size());
  parallelFor(partial.pending.size(), options.threads, [&](std::size_t k) {
    const std::string line = runRow(prepared, partial.pending[k]);
    const bool complete = rowComplete(line, spec.parameters.size());
    const std::lock_guard lock(mutex);
    out << line << std::flush;
    ++finished;
    ++result.ran;
    result.incomplete += complete ? 0 : 1;
    if (options.progress) {
      options.progress(finished, total);
    }
  });
  out.close();
  if (out.fail()) {
    throw InputError(partial_path.string() + ": cannot write the partial results");
  }
  mergePartial(partial_path, result.results, prepared.header, total);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace flexarm::sweep
