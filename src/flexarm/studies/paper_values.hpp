#pragma once
// The paper's own numbers (scenarios/paper_values.yaml), read for the report: its Table 1 of
// frequencies, its quoted time delay, and per study run the figures it gives. Data, never
// targets: only the report reads them (docs/studies.md).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flexarm {

/// A figure of the paper: as printed (its digits, or its words), and as a number when it is one
/// (in the table's units).
struct PaperFigure {
  std::string text;
  std::optional<double> number;
};

struct PaperFrequencies {
  double payload_g = 0.0;
  std::vector<double> hz;                         // per point
  std::vector<double> change_percent;             // per point after the first, from it
  std::vector<std::string> hz_text, change_text;  // both as printed
};

struct PaperValues {
  std::optional<double> shaper_damping_ratio;
  std::vector<std::string> points;
  std::vector<PaperFrequencies> frequencies;
  std::optional<double> time_delay_s;
  /// "study/run" -> column name -> figure.
  std::map<std::string, std::map<std::string, PaperFigure>> runs;

  /// The paper's figure for a run's column, if it gives one.
  [[nodiscard]] const PaperFigure* figure(const std::string& study, const std::string& run,
                                          const std::string& column) const;
  /// Table 1's row for a payload (g), if there is one.
  [[nodiscard]] const PaperFrequencies* frequenciesFor(double payload_g) const;
};

/// Reads the file; a missing file gives no values (the report then has no paper columns).
/// Throws flexarm::InputError naming the file and key for a malformed one.
PaperValues loadPaperValues(const std::filesystem::path& file);

}  // namespace flexarm
