#pragma once
// The report's section "Where flexarm and the paper differ, and why": each difference between
// the paper's numbers and flexarm's set out with the evidence flexarm computes (its studies'
// runs, its modal analysis, its shaper designs). Internal to the studies concern (not installed:
// it speaks nlohmann::json).

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flexarm/studies/paper_values.hpp"

namespace flexarm {

/// What the studies produced that the comparison reads.
struct ComparisonInputs {
  /// "study/run" -> the run's summary.json (null for a run that failed).
  std::map<std::string, nlohmann::ordered_json> summaries;
  /// The frequency study's points and, per payload (g), the first closed-loop mode at each (Hz).
  std::vector<std::string> points;
  std::map<double, std::vector<double>> frequencies_hz;
};

/// The section as a study of kind "comparison": name, title, text and tables (each with a note).
/// Figures whose runs are missing (flexarm reproduce --only) are left empty and say so.
nlohmann::ordered_json paperComparison(const ComparisonInputs& inputs, const PaperValues& paper);

}  // namespace flexarm
