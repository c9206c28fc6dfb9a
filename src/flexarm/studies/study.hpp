#pragma once
// The paper's studies (and ours beyond it) as manifests in scenarios/studies/: each names the
// scenario files it runs, what it changes in them, and the figures it tabulates. `flexarm
// reproduce` runs them all and writes DIR/<study>/ for each, its runs' outputs and study.json: the
// study's numbers and tables as data, which python/flexarm/report renders into report.md and
// report.html (docs/studies.md).

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "flexarm/common/names.hpp"
#include "flexarm/io/overrides.hpp"

namespace flexarm {

struct StudyRun {
  std::string name;   // folder name, unique in the study
  std::string label;  // for tables and legends
  std::filesystem::path scenario;
  std::vector<ScenarioOverride> set;  // changes to the scenario, by key path
  bool expect_divergence = false;     // the study shows that this run diverges
};

/// A configuration of the frequency study: the tip at a named point of the path.
struct FrequencyPoint {
  std::string name;
  std::string where;
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();
};

/// Tables of natural frequencies in a study (`modal_tables:`; computed in modal_tables.cpp): each
/// row an arm (a scenario with changes) analysed one way, its lowest frequencies beside reference
/// values (published or exact) where the manifest gives them.
enum class ModalAnalysisKind {
  kHeld,             // every joint held at the scenario's initial hub angles (clampedFrequencies)
  kRotating,         // the first hub turning steadily at hub_rate, the others held (rotatingModes)
  kLinkCantilevers,  // each link's own cantilever frequencies (its assumed modes' eigenvalues)
};
inline constexpr NameTable<ModalAnalysisKind, 3> kModalAnalysisKindNames{
    {{ModalAnalysisKind::kHeld, "held"},
     {ModalAnalysisKind::kRotating, "rotating"},
     {ModalAnalysisKind::kLinkCantilevers, "link_cantilevers"}}};

struct ModalRow {
  std::string label;
  std::filesystem::path scenario;
  std::vector<ScenarioOverride> set;
  ModalAnalysisKind analysis = ModalAnalysisKind::kHeld;
  double hub_rate = 0.0;          // rad/s, for kRotating
  std::vector<double> reference;  // in the table's unit, lowest first; may be shorter or empty
};

struct ModalTable {
  std::string title;
  std::string note;
  int frequencies = 4;          // how many of the lowest are tabulated
  bool radians = false;         // rad/s instead of Hz
  std::string reference_label;  // the header of the reference columns ("exact", "published")
  std::vector<ModalRow> rows;
};

/// A calibration study (`kind: calibration`, calibration_study.cpp): measured natural frequencies
/// (the paper's Table 1) fitted several ways, and a synthetic lab experiment fitted back.
struct FrequencyFitSpec {
  std::string label;
  std::vector<std::string> parameters;  // the keys fitted
  std::vector<double> payloads;         // the rows fitted, by payload (kg); empty: every row
};
struct ExperimentSpec {
  std::filesystem::path scenario;       // the experiment as the user describes it
  std::vector<ScenarioOverride> truth;  // the arm on the bench: what differs from the scenario
  std::vector<std::string> columns;     // the sensors: timeseries.csv columns
  int every = 1;                        // a reading every so many output rows
  double noise = 0.01;                  // Gaussian, this share of each column's RMS
  std::uint64_t seed = 1;
  std::vector<std::string> parameters;  // the keys fitted
};
struct CalibrationSpec {
  std::filesystem::path scenario;     // the arm and law the frequencies were measured under
  std::filesystem::path frequencies;  // the measured frequencies (calibration/fit.hpp's format)
  std::vector<FrequencyFitSpec> fits;
  std::vector<ExperimentSpec> experiments;  // none or one
};

struct StudySpec {
  std::filesystem::path file;
  std::string name;
  std::string title;
  std::string text;
  std::string kind = "runs";  // runs | frequencies
  std::vector<StudyRun> runs;
  std::vector<std::string> columns;  // metric names for the runs table (studies.cpp lists them)
  // Frequency studies: the first closed-loop mode at named points and along the whole path.
  std::filesystem::path scenario;
  std::vector<double> payloads;  // kg
  std::vector<FrequencyPoint> points;
  double step = 0.01;  // s, along the path
  // Calibration studies.
  CalibrationSpec calibration;
  // Optimised-command studies (`kind: optimize`): each case a scenario whose optimize block (set
  // by `set`) flexarm optimize solves, beside the shapers (optimize_study.hpp).
  std::vector<StudyRun> optimize_cases;
  // Any study may add tables of frequencies after its own.
  std::vector<ModalTable> modal_tables;
};

/// Reads one manifest (throws flexarm::InputError naming the file and key).
StudySpec loadStudy(const std::filesystem::path& file);
/// Every manifest of a folder, in the order of their files' leading numbers (2_… before 10_…).
std::vector<StudySpec> loadStudies(const std::filesystem::path& folder);

struct ReproduceOptions {
  std::filesystem::path output;
  /// The data folder (share/flexarm of an installation): the manifests are in
  /// DATA/scenarios/studies, and runs name their scenario files relative to DATA in study.json.
  std::filesystem::path data;
  unsigned threads = 0;           // 0: all cores
  std::vector<std::string> only;  // study names; empty: all
  /// How an optimize study's case is solved: `flexarm optimize SCENARIO -o FOLDER` with the
  /// overrides, which writes FOLDER/optimize.json (the optimiser is the Python package's; the
  /// command line gives it). Throws on failure. Empty: optimize studies fail, saying why.
  std::function<void(const std::filesystem::path& scenario,
                     const std::vector<ScenarioOverride>& overrides,
                     const std::filesystem::path& folder)>
      optimizer;
};

struct ReproduceResult {
  int runs = 0;
  int failed = 0;
  double seconds = 0.0;
};

/// The names of the studies in a folder of manifests, in the order loadStudies reads them.
std::vector<std::string> studyNames(const std::filesystem::path& folder);

/// Runs the studies into options.output (DIR/<study>/<run>/, DIR/<study>/study.json,
/// their tables as data), several runs at a time, logging one line per run to `log`.
ReproduceResult reproduce(const ReproduceOptions& options, std::ostream& log);

}  // namespace flexarm
