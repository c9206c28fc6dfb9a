#include "flexarm/studies/study.hpp"
#include "flexarm/studies/calibration_study.hpp"
#include "flexarm/studies/optimize_study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/common/parallel_for.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/io/yaml_reader.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/figures.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/studies/modal_tables.hpp"
#include "flexarm/trajectory/kinematics.hpp"

namespace flexarm {
namespace {

using nlohmann::ordered_json;
namespace fs = std::filesystem;

StudyRun readRun(const io::YamlReader& reader, const YAML::Node& node, const std::string& key,
                 const fs::path& folder) {
  reader.allowOnly(node, key, {"name", "label", "scenario", "set", "expect"});
  StudyRun run;
  run.name = reader.text(node["name"], key + ".name");
  run.label = node["label"] ? reader.text(node["label"], key + ".label") : run.name;
  run.scenario = folder / reader.text(node["scenario"], key + ".scenario");
  if (node["expect"]) {
    const std::string expect = reader.text(node["expect"], key + ".expect");
    if (expect != "divergence" && expect != "completion") {
      reader.fail(key + ".expect", "divergence or completion", node["expect"]);
    }
    run.expect_divergence = expect == "divergence";
  }
  run.set = io::readOverrides(reader, node["set"], key + ".set");
  return run;
}

std::vector<std::string> readKeys(const io::YamlReader& reader, const YAML::Node& node,
                                  const std::string& key) {
  if (!node.IsDefined() || !node.IsSequence() || node.size() == 0) {
    reader.fail(key, "a list of scenario keys", node);
  }
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < node.size(); ++k) {
    keys.push_back(reader.text(node[k], key + "[" + std::to_string(k) + "]"));
  }
  return keys;
}

CalibrationSpec readCalibration(const io::YamlReader& reader, const YAML::Node& root,
                                const fs::path& folder) {
  CalibrationSpec spec;
  spec.scenario = folder / reader.text(root["scenario"], "scenario");
  spec.frequencies = folder / reader.text(root["frequencies"], "frequencies");
  const YAML::Node fits = root["frequency_fits"];
  if (!fits.IsDefined() || !fits.IsSequence()) {
    reader.fail("frequency_fits", "a list of fits", fits);
  }
  for (std::size_t k = 0; k < fits.size(); ++k) {
    const std::string key = "frequency_fits[" + std::to_string(k) + "]";
    reader.allowOnly(fits[k], key, {"label", "parameters", "payloads"});
    FrequencyFitSpec fit;
    fit.label = reader.text(fits[k]["label"], key + ".label");
    fit.parameters = readKeys(reader, fits[k]["parameters"], key + ".parameters");
    if (const YAML::Node payloads = fits[k]["payloads"]) {
      for (std::size_t p = 0; p < payloads.size(); ++p) {
        fit.payloads.push_back(
            reader.nonNegative(payloads[p], key + ".payloads[" + std::to_string(p) + "]"));
      }
    }
    spec.fits.push_back(fit);
  }
  if (const YAML::Node node = root["experiment"]) {
    reader.allowOnly(node, "experiment",
                     {"scenario", "truth", "columns", "every", "noise", "seed", "parameters"});
    ExperimentSpec experiment;
    experiment.scenario = folder / reader.text(node["scenario"], "experiment.scenario");
    experiment.truth = io::readOverrides(reader, node["truth"], "experiment.truth");
    experiment.columns = readKeys(reader, node["columns"], "experiment.columns");
    if (node["every"]) {
      experiment.every = reader.integer(node["every"], "experiment.every", 1, 100000);
    }
    if (node["noise"]) {
      experiment.noise = reader.nonNegative(node["noise"], "experiment.noise");
    }
    if (node["seed"]) {
      experiment.seed =
          static_cast<std::uint64_t>(reader.integer(node["seed"], "experiment.seed", 0, 1 << 30));
    }
    experiment.parameters = readKeys(reader, node["parameters"], "experiment.parameters");
    spec.experiments.push_back(experiment);
  }
  return spec;
}

}  // namespace

StudySpec loadStudy(const fs::path& file) {
  const io::YamlReader reader(file.string());
  const YAML::Node root = io::loadYamlFile(file);
  reader.allowOnly(
      root, "",
      {"name", "title", "text", "kind", "runs", "columns", "scenario", "payloads", "points", "step",
       "modal_tables", "frequencies", "frequency_fits", "experiment", "cases"});
  StudySpec study;
  study.file = file;
  study.name = reader.text(root["name"], "name");
  study.title = reader.text(root["title"], "title");
  study.text = root["text"] ? reader.text(root["text"], "text") : "";
  study.kind = root["kind"] ? reader.text(root["kind"], "kind") : "runs";
  const fs::path folder = file.parent_path();
  if (study.kind == "runs") {
    const YAML::Node runs = root["runs"];
    if (!runs.IsDefined() || !runs.IsSequence() || runs.size() == 0) {
      reader.fail("runs", "a list of runs", runs);
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      study.runs.push_back(readRun(reader, runs[k], "runs[" + std::to_string(k) + "]", folder));
    }
    if (const YAML::Node columns = root["columns"]) {
      for (std::size_t k = 0; k < columns.size(); ++k) {
        study.columns.push_back(reader.text(columns[k], "columns[" + std::to_string(k) + "]"));
      }
    }
  } else if (study.kind == "frequencies") {
    study.scenario = folder / reader.text(root["scenario"], "scenario");
    const YAML::Node payloads = root["payloads"];
    if (!payloads.IsDefined() || !payloads.IsSequence() || payloads.size() == 0) {
      reader.fail("payloads", "a list of payload masses in kg", payloads);
    }
    for (std::size_t k = 0; k < payloads.size(); ++k) {
      study.payloads.push_back(
          reader.nonNegative(payloads[k], "payloads[" + std::to_string(k) + "]"));
    }
    const YAML::Node points = root["points"];
    if (!points.IsDefined() || !points.IsSequence()) {
      reader.fail("points", "a list of named tip points", points);
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string key = "points[" + std::to_string(k) + "]";
      reader.allowOnly(points[k], key, {"name", "where", "tip"});
      FrequencyPoint point;
      point.name = reader.text(points[k]["name"], key + ".name");
      point.where = points[k]["where"] ? reader.text(points[k]["where"], key + ".where") : "";
      const std::vector<double> tip = reader.numbers(points[k]["tip"], key + ".tip", 2);
      point.tip = {tip[0], tip[1]};
      study.points.push_back(point);
    }
    if (root["step"]) {
      study.step = reader.positive(root["step"], "step");
    }
  } else if (study.kind == "calibration") {
    study.calibration = readCalibration(reader, root, folder);
  } else if (study.kind == "optimize") {
    const YAML::Node cases = root["cases"];
    if (!cases.IsDefined() || !cases.IsSequence() || cases.size() == 0) {
      reader.fail("cases", "a list of scenarios to optimise", cases);
    }
    for (std::size_t k = 0; k < cases.size(); ++k) {
      study.optimize_cases.push_back(
          readRun(reader, cases[k], "cases[" + std::to_string(k) + "]", folder));
    }
  } else {
    reader.fail("kind", "runs, frequencies, calibration or optimize", root["kind"]);
  }
  if (const YAML::Node tables = root["modal_tables"]) {
    if (!tables.IsSequence()) {
      reader.fail("modal_tables", "a list of tables", tables);
    }
    for (std::size_t k = 0; k < tables.size(); ++k) {
      study.modal_tables.push_back(
          readModalTable(reader, tables[k], "modal_tables[" + std::to_string(k) + "]", folder));
    }
  }
  return study;
}

std::vector<StudySpec> loadStudies(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  if (error) {
    throw InputError(folder.string() + ": cannot read the studies folder: " + error.message());
  }
  // In the order of the files' leading numbers (2_… before 10_…), then by name.
  const auto leading = [](const fs::path& file) {
    const std::string name = file.filename().string();
    std::size_t digits = 0;
    while (digits < name.size() && digits < 9 && name[digits] >= '0' && name[digits] <= '9') {
      ++digits;
    }
    return digits == 0 ? -1L : std::stol(name.substr(0, digits));
  };
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) {
    const long first = leading(a);
    const long second = leading(b);
    return first != second ? first < second : a.filename() < b.filename();
  });
  std::vector<StudySpec> studies;
  studies.reserve(files.size());
  for (const fs::path& file : files) {
    studies.push_back(loadStudy(file));
  }
  return studies;
}

namespace {

// ---- The figures a runs table can show: the flat figures of pipeline/figures.hpp, by name ------

struct Column {
  std::string name;
  std::string header;
  double scale = 1.0;  // SI to the table's display unit
  bool flag = false;   // 1/0 shown as complete/diverged
};

// A figure's column in the report's tables: lengths in mm, angles in degrees, the outcome in words.
std::optional<Column> columnFor(const std::string& name) {
  const std::optional<FigureColumn> figure = figureColumn(name);
  if (!figure) {
    return std::nullopt;
  }
  Column column{name, figure->label, 1.0, name == "complete"};
  std::string unit = figure->unit;
  if (unit == "m") {
    unit = "mm";
    column.scale = 1e3;
  } else if (unit == "rad") {
    unit = "deg";
    column.scale = 180.0 / std::numbers::pi;
  }
  if (!unit.empty() && unit != "1") {
    column.header += " [" + unit + "]";
  }
  return column;
}

ordered_json cellFor(const Column& column, const Summary& summary) {
  const double value = figureValue(summary, column.name);
  if (column.flag) {
    return value == 1.0 ? "complete" : "diverged";
  }
  return std::isfinite(value) ? ordered_json(value * column.scale) : ordered_json(nullptr);
}

// ---- Running -----------------------------------------------------------------------------------

struct Job {
  const StudySpec* study;
  const StudyRun* run;
  fs::path folder;
  Scenario scenario;  // loaded and checked before anything runs
  ordered_json summary;
  std::string error;
  ordered_json facts;  // payload, shaper, rigid
  Summary figures;     // the run's, for the tables
};

void runJob(Job& job) {
  const Scenario& scenario = job.scenario;
  const Result result = runScenario(scenario);
  writeOutputs(result, job.folder);
  job.summary = ordered_json::parse(summaryJson(result.summary));
  job.figures = result.summary;
  bool rigid = true;
  for (const LinkParameters& link : scenario.arm.links) {
    rigid = rigid && link.modes == 0;
  }
  job.facts = {{"payload_kg", scenario.arm.payload.mass},
               {"shaper", scenario.shaper.type},
               {"rigid", rigid}};
  if (result.summary.complete == job.run->expect_divergence) {
    job.error =
        result.summary.complete ? "expected to diverge, but completed" : result.summary.message;
  }
}

ordered_json frequencyStudy(const StudySpec& study, const fs::path& folder) {
  fs::create_directories(folder);
  ordered_json frequency_table;
  frequency_table["title"] =
      "First closed-loop frequency [Hz] at P1–P4, and its change from P1 [%]";
  frequency_table["columns"] = {"payload [g]"};
  ordered_json damping_table;
  damping_table["title"] = "Damping ratio of the first closed-loop mode at P1–P4";
  damping_table["columns"] = {"payload [g]"};
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    const FrequencyPoint& point = study.points[k];
    frequency_table["columns"].push_back(point.name + " [Hz]");
    if (k > 0) {
      frequency_table["columns"].push_back(point.name + " vs " + study.points[0].name + " [%]");
    }
    damping_table["columns"].push_back(point.name);
  }
  io::AtomicFile along(folder / "frequency_along_path.csv");
  std::ostream& csv = along.stream();
  bool header = false;
  for (double payload : study.payloads) {
    std::ostringstream value;
    value << std::setprecision(17) << payload;
    const Scenario scenario =
        loadScenario(study.scenario.string(), {{"arm.payload.mass", value.str()}});
    if (!scenario.control || !scenario.trajectory) {
      throw InputError(study.file.string() +
                       ": scenario: expected a scenario with control gains and a "
                       "trajectory");
    }
    const Model model = Model::build(scenario.arm);
    Workspace workspace(model);
    const JointImpedance impedance{scenario.control->kp, scenario.control->kd};
    std::vector<double> lengths;
    for (const LinkParameters& link : scenario.arm.links) {
      lengths.push_back(link.length);
    }
    const trajectory::RigidArm kinematics(lengths);
    ordered_json frequency_row = {payload * 1e3};
    ordered_json damping_row = {payload * 1e3};
    double first = 0.0;
    for (std::size_t k = 0; k < study.points.size(); ++k) {
      Eigen::VectorXd theta(model.linkCount());
      if (!kinematics.initialConfiguration(study.points[k].tip, scenario.trajectory->elbow,
                                           theta)) {
        throw InputError(study.file.string() + ": points[" + std::to_string(k) +
                         "].tip: expected a point the arm can reach");
      }
      const ModalAnalysis analysis = closedLoopModes(model, workspace, theta, impedance);
      if (analysis.modes.empty()) {
        throw InputError(study.file.string() + ": no oscillatory mode at " + study.points[k].name);
      }
      const double f = analysis.modes.front().frequency_hz;
      frequency_row.push_back(f);
      if (k == 0) {
        first = f;
      } else {
        frequency_row.push_back(100.0 * (f - first) / first);
      }
      damping_row.push_back(analysis.modes.front().damping_ratio);
    }
    frequency_table["rows"].push_back(frequency_row);
    damping_table["rows"].push_back(damping_row);

    // Along the whole path.
    const trajectory::PathInverseKinematics reference = trajectoryReference(scenario);
    const int joints = model.linkCount();
    if (!header) {
      csv << "payload_kg,t,x_ref,y_ref";
      for (int i = 1; i <= joints; ++i) {
        csv << ",theta_ref_" << i;
      }
      csv << ",frequency_hz,damping_ratio\n";
      header = true;
    }
    const double end = reference.trajectory().duration();
    const auto samples = static_cast<long>(std::ceil(end / study.step - 1e-9));
    Eigen::VectorXd angles(joints), rates(joints), accelerations(joints);
    csv << std::setprecision(10);
    for (long s = 0; s <= samples; ++s) {
      const double t = std::min(end, static_cast<double>(s) * study.step);
      reference.evaluate(t, angles, rates, accelerations);
      const Eigen::Vector2d tip = reference.trajectory().at(t).position;
      const ModalAnalysis analysis = closedLoopModes(model, workspace, angles, impedance);
      csv << payload << "," << t << "," << tip.x() << "," << tip.y();
      for (int i = 0; i < joints; ++i) {
        csv << "," << angles(i);
      }
      if (analysis.modes.empty()) {
        csv << ",,\n";
      } else {
        csv << "," << analysis.modes.front().frequency_hz << ","
            << analysis.modes.front().damping_ratio << "\n";
      }
    }
  }
  along.commit();
  return ordered_json::array({frequency_table, damping_table});
}

}  // namespace

namespace {

// Phase 1: every run's scenario is read (and so checked) before anything is simulated.
std::vector<Job> loadJobs(const std::vector<StudySpec>& studies, const fs::path& output) {
  std::vector<Job> jobs;
  for (const StudySpec& study : studies) {
    for (const StudyRun& run : study.runs) {
      jobs.push_back({&study,
                      &run,
                      output / study.name / run.name,
                      loadScenario(run.scenario.string(), run.set),
                      {},
                      {},
                      {},
                      {}});
    }
  }
  return jobs;
}

// Phase 2: the runs, several at a time (each has its own model and workspace; only the log is
// shared), one line of log each.
void runJobs(std::vector<Job>& jobs, unsigned threads, std::ostream& log) {
  std::mutex log_mutex;
  parallelFor(jobs.size(), threads, [&](std::size_t k) {
    Job& job = jobs[k];
    const auto begun = std::chrono::steady_clock::now();
    try {
      runJob(job);
    } catch (const std::exception& error) {
      job.error = error.what();
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begun).count();
    const std::lock_guard lock(log_mutex);
    log << "  " << job.study->name << "/" << job.run->name << ": "
        << (job.error.empty() ? "ok" : "FAILED: " + job.error) << " (" << std::setprecision(3) << ms
        << " ms)\n";
  });
}

// Phase 3, for a study of runs: its runs and its table of figures (each column a results.csv
// figure by name, in the report's display units), from the jobs' summaries.
ordered_json runsStudy(const StudySpec& study, const std::vector<Job>& jobs, const fs::path& data,
                       ReproduceResult& result) {
  ordered_json out = ordered_json::object();
  out["runs"] = ordered_json::array();
  ordered_json table;
  table["title"] = study.title;
  table["columns"] = {"run"};
  table["figures"] = {nullptr};
  std::vector<Column> columns;
  for (const std::string& name : study.columns) {
    std::optional<Column> column = columnFor(name);
    if (!column) {
      throw InputError(study.file.string() + ": columns: unknown figure '" + name + "'");
    }
    columns.push_back(*column);
    table["columns"].push_back(column->header);
    table["figures"].push_back(name);
  }
  table["rows"] = ordered_json::array();
  for (const Job& job : jobs) {
    if (job.study != &study) {
      continue;
    }
    ++result.runs;
    if (!job.error.empty()) {
      ++result.failed;
    }
    ordered_json run = {{"name", job.run->name},
                        {"label", job.run->label},
                        {"folder", job.run->name},
                        {"scenario", fs::relative(job.run->scenario, data).string()}};
    for (const auto& [key, value] : job.facts.items()) {
      run[key] = value;
    }
    run["summary"] = job.summary;
    if (!job.error.empty()) {
      run["error"] = job.error;
    }
    out["runs"].push_back(run);
    ordered_json row = {job.run->label};
    for (const Column& column : columns) {
      row.push_back(job.summary.is_null() ? ordered_json(nullptr) : cellFor(column, job.figures));
    }
    table["rows"].push_back(row);
  }
  out["tables"] = ordered_json::array({table});
  return out;
}

}  // namespace

std::vector<std::string> studyNames(const fs::path& folder) {
  std::vector<std::string> names;
  for (const StudySpec& study : loadStudies(folder)) {
    names.push_back(study.name);
  }
  return names;
}

ReproduceResult reproduce(const ReproduceOptions& options, std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<StudySpec> studies = loadStudies(options.data / "scenarios" / "studies");
  if (!options.only.empty()) {
    std::erase_if(studies, [&](const StudySpec& s) {
      return std::find(options.only.begin(), options.only.end(), s.name) == options.only.end();
    });
  }
  std::vector<Job> jobs = loadJobs(studies, options.output);
  fs::create_directories(options.output);
  runJobs(jobs, options.threads, log);

  ReproduceResult result;
  for (std::size_t order = 0; order < studies.size(); ++order) {
    const StudySpec& study = studies[order];
    ordered_json out;
    out["name"] = study.name;
    out["order"] = order;  // the manifests' order (their leading numbers), which the report keeps
    out["title"] = study.title;
    out["text"] = study.text;
    out["kind"] = study.kind;
    out["runs"] = ordered_json::array();
    out["tables"] = ordered_json::array();
    if (study.kind == "frequencies" || study.kind == "calibration" || study.kind == "optimize") {
      try {
        const fs::path folder = options.output / study.name;
        if (study.kind == "frequencies") {
          out["tables"] = frequencyStudy(study, folder);
        } else if (study.kind == "calibration") {
          out["tables"] = calibrationStudy(study, folder);
        } else {
          out["tables"] = optimizeStudy(study, folder, options.optimizer);
        }
        log << "  " << study.name << ": ok\n";
      } catch (const std::exception& error) {
        ++result.failed;
        log << "  " << study.name << ": FAILED: " << error.what() << "\n";
      }
    } else {
      const ordered_json runs = runsStudy(study, jobs, options.data, result);
      out["runs"] = runs["runs"];
      out["tables"] = runs["tables"];
    }
    for (const ModalTable& table : study.modal_tables) {
      out["tables"].push_back(computeModalTable(table));
    }
    fs::create_directories(options.output / study.name);
    io::writeFileAtomically(options.output / study.name / "study.json", out.dump(2) + "\n");
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace flexarm
