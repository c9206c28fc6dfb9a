// The WebAssembly module's entry points (embind): the library the native tool links, reached
// from JavaScript. web/api.js wraps these into the `flexarm` object of docs/web.md; every entry
// here returns a plain value or {error, kind}, and api.js turns the latter into a thrown Error,
// so that no exception crosses into JavaScript. The scenario reader, the run pipeline and the
// writers are the native ones; what is written out here is what the command line does around
// them (`flexarm modes`' choice of feedback and `flexarm shaper`'s checks of its options, with
// the same messages), since the command line itself (CLI11) is not part of this build.

#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/version.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/io/overrides.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/io/yaml_reader.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/figures.hpp"
#include "flexarm/pipeline/modes_report.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/pipeline/shaper_report.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::web {
namespace {

using emscripten::val;

// ---- Errors as values ------------------------------------------------------------------------

val errorValue(const std::string& kind, const std::string& message) {
  val out = val::object();
  out.set("error", message);
  out.set("kind", kind);
  return out;
}

/// Runs `body`, turning what the command line would print as "flexarm: MESSAGE" into
/// {error: MESSAGE, kind}: InputError and UsageError as they are, anything else as the CLI's
/// "internal error: ..." (a bug).
template <class Body>
val guarded(Body&& body) {
  try {
    return body();
  } catch (const InputError& error) {
    return errorValue("InputError", error.what());
  } catch (const UsageError& error) {
    return errorValue("UsageError", error.what());
  } catch (const std::exception& error) {
    return errorValue("InternalError", std::string("internal error: ") + error.what());
  } catch (...) {
    return errorValue("InternalError", "internal error");
  }
}

// ---- Conversions -----------------------------------------------------------------------------

std::vector<double> numbersOf(const val& array) {
  if (array.isUndefined() || array.isNull()) {
    return {};
  }
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

/// Overrides as api.js passes them: an array of [key path, YAML text] pairs.
std::vector<ScenarioOverride> overridesOf(const val& pairs) {
  std::vector<ScenarioOverride> overrides;
  if (pairs.isUndefined() || pairs.isNull()) {
    return overrides;
  }
  const auto count = pairs["length"].as<unsigned>();
  for (unsigned k = 0; k < count; ++k) {
    const val pair = pairs[k];
    overrides.push_back({pair[0].as<std::string>(), pair[1].as<std::string>()});
  }
  return overrides;
}

/// A copy of `count` doubles as a Float64Array that JavaScript owns.
val float64Array(const double* data, std::size_t count) {
  return val(emscripten::typed_memory_view(count, data)).call<val>("slice");
}

/// A YAML tree as JSON, for the page to see which keys a scenario sets: scalars that read as
/// numbers become numbers, true/false booleans, the rest strings.
nlohmann::ordered_json treeJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& entry : node) {
        out[entry.first.Scalar()] = treeJson(entry.second);
      }
      return out;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& entry : node) {
        out.push_back(treeJson(entry));
      }
      return out;
    }
    case YAML::NodeType::Scalar: {
      const std::string& text = node.Scalar();
      if (text == "true" || text == "false") {
        return text == "true";
      }
      const std::optional<double> number = parseNumber(text);
      if (number && std::isfinite(*number)) {
        return *number;
      }
      return text;
    }
    default:
      return nullptr;
  }
}

// ---- Runs ------------------------------------------------------------------------------------

/// The scenario reader keeps a text parsed once: successive runs of the page, which differ by
/// their overrides only, clone the parsed YAML and reuse the trajectory's checks (a sweep's runs
/// do the same). One text is kept, the last one run.
const ScenarioText& scenarioText(const std::string& text, const std::string& source) {
  static std::string cached_text;
  static std::string cached_source;
  static std::unique_ptr<ScenarioText> cached;
  if (!cached || text != cached_text || source != cached_source) {
    cached.reset();
    cached = std::make_unique<ScenarioText>(text, source);
    cached_text = text;
    cached_source = source;
  }
  return *cached;
}

/// `flexarm run`: the summary.json text, timeseries.csv's header and its values, column after
/// column, as a view of the module's memory (`columnMajor`), valid until the next run: api.js
/// copies it at once with one TypedArray set (a block copy; a strided copy in JavaScript, row
/// after row, took some 3 ms of the page's 18 for study 2's 5001 rows of 29 columns).
val run(const std::string& text, const std::string& source, const val& overrides) {
  return guarded([&] {
    static std::vector<double> columns;  // what columnMajor views; replaced by the next run
    const Scenario scenario = scenarioText(text, source).load(overridesOf(overrides));
    const Result result = runScenario(scenario);
    const auto rows = static_cast<std::size_t>(result.values.rows());
    const auto width = static_cast<std::size_t>(result.values.cols());
    columns.resize(rows * width);
    Eigen::Map<Eigen::MatrixXd>(columns.data(), result.values.rows(), result.values.cols()) =
        result.values;
    val header = val::array();
    for (const std::string& name : result.header) {
      header.call<void>("push", name);
    }
    val out = val::object();
    out.set("summary", summaryJson(result.summary));
    out.set("header", header);
    out.set("rows", static_cast<double>(rows));
    out.set("columnMajor", val(emscripten::typed_memory_view(rows * width, columns.data())));
    return out;
  });
}

/// timeseries.csv's text for a header and row-major values, by the native writer.
val timeseriesCsv(const val& header, const val& row_major) {
  return guarded([&] {
    const auto names = emscripten::vecFromJSArray<std::string>(header);
    const std::vector<double> values = numbersOf(row_major);
    if (names.empty() || values.size() % names.size() != 0) {
      throw InputError("timeseries: expected rows of " + std::to_string(names.size()) +
                       " values, got " + std::to_string(values.size()) + " values");
    }
    std::ostringstream out;
    io::writeCsv(out, names, values.data(), values.size() / names.size());
    return val(out.str());
  });
}

/// The scenario with its overrides applied, as YAML text (yaml-cpp's emitter): what ran.
val scenarioWithOverrides(const std::string& text, const std::string& source,
                          const val& overrides) {
  return guarded([&] {
    YAML::Node root = io::parseYaml(text, source);
    for (const ScenarioOverride& override : overridesOf(overrides)) {
      io::applyOverride(root, override, source);
    }
    // Read it as a run would, so that a scenario that cannot run is refused here as well.
    (void)parseScenario(text, source, overridesOf(overrides));
    YAML::Emitter emitter;
    emitter << root;
    return val(std::string(emitter.c_str()) + "\n");
  });
}

// ---- The model -------------------------------------------------------------------------------

/// What the page shows and edits of a scenario: its YAML tree (overrides applied) and the model
/// it builds (each link's length, mass per length, EI, modes, natural frequencies).
val describe(const std::string& text, const std::string& source, const val& overrides) {
  return guarded([&] {
    const std::vector<ScenarioOverride> changes = overridesOf(overrides);
    YAML::Node root = io::parseYaml(text, source);
    for (const ScenarioOverride& override : changes) {
      io::applyOverride(root, override, source);
    }
    const Scenario scenario = parseScenario(text, source, changes);
    const Model& model = *scenario.checked_model;
    nlohmann::ordered_json out;
    out["tree"] = treeJson(root);
    nlohmann::ordered_json links = nlohmann::ordered_json::array();
    for (int i = 0; i < model.linkCount(); ++i) {
      const LinkModel& link = model.link(i);
      std::vector<double> frequencies;
      for (const double omega : link.natural_frequencies) {
        frequencies.push_back(omega / (2.0 * std::numbers::pi));
      }
      links.push_back({{"length", link.parameters.length},
                       {"mass_per_length", link.parameters.mass_per_length},
                       {"flexural_rigidity", link.parameters.flexural_rigidity},
                       {"modes", link.modes},
                       {"natural_frequencies_hz", frequencies}});
    }
    out["links"] = links;
    out["payload_mass"] = scenario.arm.payload.mass;
    out["coordinate_names"] = model.coordinateNames();
    out["joint_indices"] = model.jointIndices();
    out["control"] =
        scenario.control ? std::string(nameOf(kControlLawNames, scenario.control->law)) : "none";
    out["shaper_types"] = shaping::knownShaperTypes();
    return val(out.dump());
  });
}

/// The model of a scenario, kept for drawing the bent arm at many states: the points along each
/// link from the model's own mode shapes and kinematics.
class ArmShape {
 public:
  /// A scenario that does not read leaves the object empty, with error() saying why (so that
  /// no exception leaves the constructor for JavaScript).
  ArmShape(const std::string& text, const std::string& source, const val& overrides) {
    const val outcome = guarded([&] {
      const Scenario scenario = parseScenario(text, source, overridesOf(overrides));
      model_ = scenario.checked_model ? scenario.checked_model
                                      : std::make_shared<const Model>(Model::build(scenario.arm));
      workspace_ = std::make_unique<Workspace>(*model_);
      return val::null();
    });
    if (!outcome.isNull()) {
      error_ = outcome;
    }
  }

  /// null, or {error, kind} when the scenario did not read.
  [[nodiscard]] val error() const { return error_; }
  [[nodiscard]] int linkCount() const { return model_ ? model_->linkCount() : 0; }
  [[nodiscard]] int coordinateCount() const { return model_ ? model_->coordinateCount() : 0; }

  /// Points along every link (links x points x 2, flat) for the state q: the undeformed arm at
  /// q's hub angles plus `magnification` times the bent arm's deviation from it, so that the
  /// links stay joined and 1 is the true shape (deflections of millimetres can then be seen).
  [[nodiscard]] val points(const val& q_given, int points_per_link, double magnification) {
    const std::vector<double> given = numbersOf(q_given);
    if (!model_ || static_cast<int>(given.size()) != model_->coordinateCount() ||
        points_per_link < 2) {
      return val::null();
    }
    const Eigen::VectorXd q =
        Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
    Eigen::VectorXd rigid = Eigen::VectorXd::Zero(q.size());
    for (const int index : model_->jointIndices()) {
      rigid(index) = q(index);
    }
    const std::size_t per_link = static_cast<std::size_t>(points_per_link) * 2;
    std::vector<double> bent(per_link * static_cast<std::size_t>(model_->linkCount()));
    std::vector<double> straight(bent.size());
    linkPoints(q, points_per_link, bent);
    linkPoints(rigid, points_per_link, straight);
    for (std::size_t k = 0; k < bent.size(); ++k) {
      bent[k] = straight[k] + magnification * (bent[k] - straight[k]);
    }
    return float64Array(bent.data(), bent.size());
  }

 private:
  // Link i's points at x = k L_i / (n - 1): its root, plus x along its root tangent, plus the
  // deflection u_i(x) = sum_j phi_ij(x) d_ij across it (the model's frames, dynamics.hpp).
  void linkPoints(const Eigen::VectorXd& q, int count, std::vector<double>& out) {
    updateKinematics(*model_, *workspace_, q);
    std::size_t next = 0;
    for (int i = 0; i < model_->linkCount(); ++i) {
      const LinkModel& link = model_->link(i);
      const LinkState& state = workspace_->links[static_cast<std::size_t>(i)];
      const double along_x = std::cos(state.absolute_angle);
      const double along_y = std::sin(state.absolute_angle);
      for (int k = 0; k < count; ++k) {
        const double x = link.parameters.length * k / (count - 1);
        double u = 0.0;
        for (int j = 0; j < link.modes; ++j) {
          u += link.shapes[static_cast<std::size_t>(j)].evaluate(x).value *
               q(link.coordinate_offset + 1 + j);
        }
        out[next++] = state.origin.x() + x * along_x - u * along_y;
        out[next++] = state.origin.y() + x * along_y + u * along_x;
      }
    }
  }

  std::shared_ptr<const Model> model_;
  std::unique_ptr<Workspace> workspace_;
  val error_ = val::null();
};

// ---- `flexarm modes` -------------------------------------------------------------------------

/// `flexarm modes SCENARIO [--theta A,B,...] [--hub-rate W]` as JSON text, at each of the
/// configurations in `thetas` (an array of arrays of hub angles in rad; empty: the scenario's
/// initial angles): one object, or with `many` an array of them, each pipeline/modes_report.hpp's
/// (the command's own).
val modes(const std::string& text, const std::string& source, const val& overrides,
          const val& thetas, bool many, const val& hub_rate) {
  return guarded([&] {
    const Scenario loaded = parseScenario(text, source, overridesOf(overrides));
    const Model& model = *loaded.checked_model;
    std::vector<std::vector<double>> configurations;
    const auto count =
        thetas.isUndefined() || thetas.isNull() ? 0U : thetas["length"].as<unsigned>();
    for (unsigned k = 0; k < count; ++k) {
      configurations.push_back(numbersOf(thetas[k]));
    }
    if (configurations.empty()) {
      configurations.emplace_back();
    }
    std::optional<double> rate;
    if (!hub_rate.isUndefined()) {
      rate = hub_rate.as<double>();
    }
    std::string all;
    for (const std::vector<double>& given : configurations) {
      Eigen::VectorXd angles = loaded.initial.theta;
      if (!given.empty()) {
        if (given.size() != static_cast<std::size_t>(model.linkCount())) {
          throw UsageError("--theta/--theta-deg: expected " + std::to_string(model.linkCount()) +
                           " angles (one per link), got " + std::to_string(given.size()));
        }
        for (std::size_t i = 0; i < given.size(); ++i) {
          angles(static_cast<Eigen::Index>(i)) = given[i];
        }
      }
      try {
        all += (all.empty() ? "" : ",") + modesReport(loaded, model, angles, rate, false, -1);
      } catch (const InputError& error) {
        if (!rate) {
          throw;
        }
        throw InputError(source + ": --hub-rate: " + error.what());
      }
    }
    return val(many ? "[" + all + "]" : all);
  });
}

// ---- `flexarm shaper --json` -----------------------------------------------------------------

std::string number(double value, int precision = 10) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

/// `flexarm shaper --type TYPE --frequency F1,... --damping Z1,... [--tolerance T] [--band LO,HI
/// | --insensitivity W] --json`, its options checked in the command's order with its messages
/// (cli/shaper_command.cpp); with `points` > 0 also the sensitivity curve of
/// --sensitivity-range LO,HI --sensitivity-points N, as arrays.
val shaper(const std::string& given_type, const val& frequencies_given, const val& dampings_given,
           const val& options) {
  return guarded([&] {
    const std::vector<double> frequencies = numbersOf(frequencies_given);
    const std::vector<double> dampings = numbersOf(dampings_given);
    const double tolerance = options["tolerance"].as<double>();
    const std::vector<double> band = numbersOf(options["band"]);
    const val insensitivity = options["insensitivity"];
    const std::vector<double> range = numbersOf(options["sensitivityRange"]);
    const auto points = options["sensitivityPoints"].as<double>();

    const std::string type = shaping::canonicalShaperType(given_type);
    if (!shaping::isKnownShaperType(type)) {
      std::string names;
      for (const std::string& name : shaping::knownShaperTypes()) {
        names += (names.empty() ? "" : ", ") + name;
      }
      throw InputError("--type: unknown shaper type '" + given_type + "', expected one of " +
                       names);
    }
    if (frequencies.empty()) {
      throw UsageError("--frequency is required");
    }
    if (dampings.empty()) {
      throw UsageError("--damping is required");
    }
    for (const double frequency : frequencies) {
      if (!(frequency >= shaping::kMinFrequencyHz && frequency <= shaping::kMaxFrequencyHz)) {
        throw InputError("--frequency: expected a frequency > 0 Hz (from 1e-300 to 1e+300), got " +
                         number(frequency));
      }
    }
    for (const double damping : dampings) {
      if (!(damping >= 0.0 && damping < 1.0)) {
        throw InputError("--damping: expected a damping ratio in [0, 1), got " + number(damping));
      }
    }
    if (dampings.size() != 1 && dampings.size() != frequencies.size()) {
      throw UsageError(
          "--damping: expected one damping ratio, or one per frequency of --frequency (" +
          std::to_string(frequencies.size()) + "), got " + std::to_string(dampings.size()));
    }
    if (!(tolerance > 0.0 && tolerance < 1.0)) {
      throw InputError("--tolerance: expected a vibration tolerance in (0, 1), got " +
                       number(tolerance));
    }
    shaping::ShaperSpec spec;
    spec.type = type;
    spec.tolerance = tolerance;
    const bool has_band = !band.empty();
    const bool has_width = !insensitivity.isUndefined() && !insensitivity.isNull();
    if (has_band && has_width) {
      throw UsageError("--insensitivity excludes --band");
    }
    if ((has_band || has_width) && type != "si") {
      throw UsageError("--band and --insensitivity apply to --type si only");
    }
    if (has_band) {
      if (band.size() != 2) {
        throw UsageError("--band: expected 2 values LO,HI, got " + std::to_string(band.size()));
      }
      if (!(band[0] > 0.0 && band[1] > band[0])) {
        throw InputError("--band: expected frequency ratios 0 < LO < HI, got " + number(band[0]) +
                         "," + number(band[1]));
      }
      spec.band_low = band[0];
      spec.band_high = band[1];
    } else if (has_width) {
      const auto width = insensitivity.as<double>();
      if (!(width > 0.0 && width < 2.0)) {
        throw InputError("--insensitivity: expected a band width in (0, 2), got " + number(width));
      }
      spec.band_low = 1.0 - 0.5 * width;
      spec.band_high = 1.0 + 0.5 * width;
    }
    std::vector<shaping::ShaperSpec> specs;
    for (std::size_t k = 0; k < frequencies.size(); ++k) {
      spec.frequency_hz = frequencies[k];
      spec.damping_ratio = dampings[dampings.size() == 1 ? 0 : k];
      specs.push_back(spec);
    }
    const bool curve = points > 0;
    if (curve) {
      if (range.size() != 2) {
        throw UsageError("--sensitivity-range: expected 2 values LO,HI, got " +
                         std::to_string(range.size()));
      }
      if (!(range[0] >= 0.0 && range[1] > range[0] && std::isfinite(range[1]))) {
        throw InputError("--sensitivity-range: expected frequency ratios 0 <= LO < HI, got " +
                         number(range[0]) + "," + number(range[1]));
      }
      if (points < 2 || points > 10000000 || points != std::floor(points)) {
        throw InputError("--sensitivity-points: expected 2 .. 10000000 points, got " +
                         number(points));
      }
    }
    const shaping::Shaper sequence = designModes(specs);
    const shaping::ShaperSpec& first = specs.front();
    const double omega = 2.0 * std::numbers::pi * first.frequency_hz;
    val result = val::object();
    result.set("json", shaperJson(sequence, specs));
    if (curve) {
      const std::vector<shaping::SensitivityPoint> samples =
          shaping::sensitivityCurve(sequence, omega, first.damping_ratio, range[0], range[1],
                                    static_cast<std::size_t>(points));
      std::vector<double> ratios;
      std::vector<double> vibration;
      for (const shaping::SensitivityPoint& sample : samples) {
        ratios.push_back(sample.frequency_ratio);
        vibration.push_back(sample.residual_vibration);
      }
      result.set("frequency_ratio", float64Array(ratios.data(), ratios.size()));
      result.set("residual_vibration", float64Array(vibration.data(), vibration.size()));
    }
    return result;
  });
}

val shaperTypes() {
  val out = val::array();
  for (const std::string& name : shaping::knownShaperTypes()) {
    out.call<void>("push", name);
  }
  return out;
}

std::string version() {
  return kVersion;
}

}  // namespace
}  // namespace flexarm::web

EMSCRIPTEN_BINDINGS(flexarm) {
  using namespace flexarm::web;  // NOLINT(google-build-using-namespace)
  emscripten::function("run", &run);
  emscripten::function("timeseriesCsv", &timeseriesCsv);
  emscripten::function("scenarioWithOverrides", &scenarioWithOverrides);
  emscripten::function("describe", &describe);
  emscripten::function("modes", &modes);
  emscripten::function("shaper", &shaper);
  emscripten::function("shaperTypes", &shaperTypes);
  emscripten::function("version", &version);
  emscripten::class_<ArmShape>("ArmShape")
      .constructor<const std::string&, const std::string&, const emscripten::val&>()
      .function("error", &ArmShape::error)
      .function("linkCount", &ArmShape::linkCount)
      .function("coordinateCount", &ArmShape::coordinateCount)
      .function("points", &ArmShape::points);
}
