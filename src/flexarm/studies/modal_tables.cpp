#include "flexarm/studies/modal_tables.hpp"

#include <algorithm>
#include <cctype>
#include <numbers>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"

namespace flexarm {
namespace {

using nlohmann::ordered_json;

ModalAnalysisKind readAnalysis(const io::YamlReader& reader, const YAML::Node& node,
                               const std::string& key) {
  return reader.choice(node, key, kModalAnalysisKindNames);
}

// The lowest frequencies of a row's arm, rad/s, ascending.
std::vector<double> rowFrequencies(const ModalRow& row) {
  const Scenario scenario = loadScenario(row.scenario.string(), row.set);
  const Model model = Model::build(scenario.arm);
  Workspace workspace(model);
  std::vector<double> omegas;
  switch (row.analysis) {
    case ModalAnalysisKind::kHeld: {
      const Eigen::VectorXd held = clampedFrequencies(model, workspace, scenario.initial.theta);
      omegas.assign(held.data(), held.data() + held.size());
      break;
    }
    case ModalAnalysisKind::kRotating: {
      const ModalAnalysis analysis =
          rotatingModes(model, workspace, scenario.initial.theta, row.hub_rate);
      if (!analysis.real_eigenvalues.empty()) {
        throw InputError("unstable: the rotating links buckle at this rate");
      }
      for (const Mode& mode : analysis.modes) {
        omegas.push_back(2.0 * std::numbers::pi * mode.frequency_hz);
      }
      break;
    }
    case ModalAnalysisKind::kLinkCantilevers:
      for (const LinkModel& link : model.links()) {
        for (int j = 0; j < link.modes; ++j) {
          omegas.push_back(link.natural_frequencies(j));
        }
      }
      std::sort(omegas.begin(), omegas.end());
      break;
  }
  return omegas;
}

}  // namespace

ModalTable readModalTable(const io::YamlReader& reader, const YAML::Node& node,
                          const std::string& key, const std::filesystem::path& folder) {
  reader.allowOnly(node, key, {"title", "note", "frequencies", "unit", "reference", "rows"});
  ModalTable table;
  table.title = reader.text(node["title"], key + ".title");
  table.note = node["note"] ? reader.text(node["note"], key + ".note") : "";
  while (!table.note.empty() && std::isspace(static_cast<unsigned char>(table.note.back())) != 0) {
    table.note.pop_back();  // a folded YAML block ends in a newline
  }
  if (node["frequencies"]) {
    table.frequencies = reader.integer(node["frequencies"], key + ".frequencies", 1, 12);
  }
  if (node["unit"]) {
    const std::string unit = reader.text(node["unit"], key + ".unit");
    if (unit != "Hz" && unit != "rad/s") {
      reader.fail(key + ".unit", "Hz or rad/s", node["unit"]);
    }
    table.radians = unit == "rad/s";
  }
  table.reference_label =
      node["reference"] ? reader.text(node["reference"], key + ".reference") : "reference";
  const YAML::Node rows = node["rows"];
  if (!rows.IsDefined() || !rows.IsSequence() || rows.size() == 0) {
    reader.fail(key + ".rows", "a list of rows", rows);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string row_key = key + ".rows[" + std::to_string(k) + "]";
    const YAML::Node entry = rows[k];
    reader.allowOnly(entry, row_key,
                     {"label", "scenario", "set", "analysis", "hub_rate", "reference"});
    ModalRow row;
    row.label = reader.text(entry["label"], row_key + ".label");
    row.scenario = folder / reader.text(entry["scenario"], row_key + ".scenario");
    row.set = io::readOverrides(reader, entry["set"], row_key + ".set");
    if (entry["analysis"]) {
      row.analysis = readAnalysis(reader, entry["analysis"], row_key + ".analysis");
    }
    if (entry["hub_rate"]) {
      if (row.analysis != ModalAnalysisKind::kRotating) {
        reader.fail(row_key + ".hub_rate", "no hub_rate unless analysis is rotating",
                    entry["hub_rate"]);
      }
      row.hub_rate = reader.number(entry["hub_rate"], row_key + ".hub_rate");
    }
    if (const YAML::Node reference = entry["reference"]) {
      if (!reference.IsSequence() ||
          reference.size() > static_cast<std::size_t>(table.frequencies)) {
        reader.fail(row_key + ".reference",
                    "a list of at most " + std::to_string(table.frequencies) + " frequencies",
                    reference);
      }
      row.reference = reader.numbers(reference, row_key + ".reference", reference.size());
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

ordered_json computeModalTable(const ModalTable& table) {
  const std::string unit = table.radians ? "rad/s" : "Hz";
  const double scale = table.radians ? 1.0 : 1.0 / (2.0 * std::numbers::pi);
  // A reference column after each frequency that any row gives a reference for.
  std::vector<bool> with_reference(static_cast<std::size_t>(table.frequencies), false);
  for (const ModalRow& row : table.rows) {
    for (std::size_t k = 0; k < row.reference.size(); ++k) {
      with_reference[k] = true;
    }
  }
  ordered_json out;
  out["title"] = table.title;
  out["columns"] = {"arm"};
  for (int k = 0; k < table.frequencies; ++k) {
    std::string header = "f";
    header.append(std::to_string(k + 1)).append(" [").append(unit).append("]");
    out["columns"].push_back(header);
    if (with_reference[static_cast<std::size_t>(k)]) {
      out["columns"].push_back(table.reference_label);
    }
  }
  out["rows"] = ordered_json::array();
  std::string problems;
  for (const ModalRow& row : table.rows) {
    std::vector<double> omegas;
    try {
      omegas = rowFrequencies(row);
    } catch (const std::exception& error) {
      problems += " " + row.label + ": " + error.what() + ".";
    }
    ordered_json cells = {row.label};
    for (int k = 0; k < table.frequencies; ++k) {
      const auto index = static_cast<std::size_t>(k);
      cells.push_back(index < omegas.size() ? ordered_json(scale * omegas[index])
                                            : ordered_json(nullptr));
      if (with_reference[index]) {
        cells.push_back(index < row.reference.size() ? ordered_json(row.reference[index])
                                                     : ordered_json(nullptr));
      }
    }
    out["rows"].push_back(cells);
  }
  std::string note = table.note;
  if (!problems.empty()) {
    note.append(note.empty() ? "" : " ").append("Not analysed:").append(problems);
  }
  if (!note.empty()) {
    out["note"] = note;
  }
  return out;
}

}  // namespace flexarm
