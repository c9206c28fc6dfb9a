#include "flexarm/studies/paper_values.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "flexarm/common/error.hpp"
#include "flexarm/io/yaml_reader.hpp"

namespace flexarm {

const PaperFigure* PaperValues::figure(const std::string& study, const std::string& run,
                                       const std::string& column) const {
  const auto found = runs.find(study + "/" + run);
  if (found == runs.end()) {
    return nullptr;
  }
  const auto value = found->second.find(column);
  return value == found->second.end() ? nullptr : &value->second;
}

const PaperFrequencies* PaperValues::frequenciesFor(double payload_g) const {
  for (const PaperFrequencies& row : frequencies) {
    if (std::abs(row.payload_g - payload_g) < 1e-9) {
      return &row;
    }
  }
  return nullptr;
}

PaperValues loadPaperValues(const std::filesystem::path& file) {
  PaperValues values;
  if (!std::filesystem::exists(file)) {
    return values;
  }
  const io::YamlReader reader(file.string());
  const YAML::Node root = io::loadYamlFile(file);
  reader.allowOnly(root, "", {"frequencies", "time_delay_s", "runs"});
  if (const YAML::Node frequencies = root["frequencies"]) {
    reader.allowOnly(frequencies, "frequencies", {"shaper_damping_ratio", "points", "rows"});
    if (frequencies["shaper_damping_ratio"]) {
      values.shaper_damping_ratio = reader.nonNegative(frequencies["shaper_damping_ratio"],
                                                       "frequencies.shaper_damping_ratio");
    }
    const YAML::Node points = frequencies["points"];
    if (!points.IsSequence()) {
      reader.fail("frequencies.points", "a list of point names", points);
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      values.points.push_back(
          reader.text(points[k], "frequencies.points[" + std::to_string(k) + "]"));
    }
    const YAML::Node rows = frequencies["rows"];
    if (!rows.IsSequence()) {
      reader.fail("frequencies.rows", "a list of {payload_g, hz, change_percent}", rows);
    }
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::string key = "frequencies.rows[" + std::to_string(k) + "]";
      reader.allowOnly(rows[k], key, {"payload_g", "hz", "change_percent"});
      PaperFrequencies row;
      row.payload_g = reader.nonNegative(rows[k]["payload_g"], key + ".payload_g");
      row.hz = reader.numbers(rows[k]["hz"], key + ".hz", values.points.size());
      for (const auto& value : rows[k]["hz"]) {
        row.hz_text.push_back(value.Scalar());
      }
      if (rows[k]["change_percent"]) {
        row.change_percent = reader.numbers(rows[k]["change_percent"], key + ".change_percent",
                                            values.points.empty() ? 0 : values.points.size() - 1);
        for (const auto& value : rows[k]["change_percent"]) {
          row.change_text.push_back(value.Scalar());
        }
      }
      values.frequencies.push_back(std::move(row));
    }
  }
  if (root["time_delay_s"]) {
    values.time_delay_s = reader.positive(root["time_delay_s"], "time_delay_s");
  }
  if (const YAML::Node runs = root["runs"]) {
    reader.requireMap(runs, "runs");
    for (const auto& entry : runs) {
      const std::string name = entry.first.as<std::string>();
      const std::string key = "runs." + name;
      reader.requireMap(entry.second, key);
      auto& figures = values.runs[name];
      for (const auto& figure : entry.second) {
        const std::string column = figure.first.as<std::string>();
        const YAML::Node value = figure.second;
        if (!value.IsScalar()) {
          reader.fail(key + "." + column, "a number or a text", value);
        }
        PaperFigure paper_figure{value.Scalar(), std::nullopt};
        double number = 0.0;
        if (YAML::convert<double>::decode(value, number) && std::isfinite(number)) {
          paper_figure.number = number;
        }
        figures[column] = paper_figure;
      }
    }
  }
  return values;
}

}  // namespace flexarm
