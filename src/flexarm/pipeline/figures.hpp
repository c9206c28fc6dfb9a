#pragma once
// The figures of a whole run, declared once beside the Summary they read: summary.json's keys,
// results.csv's columns and the studies' table columns all iterate this declaration, so a new
// figure is one entry (and its computation in the recorder, pipeline/derive.cpp). The outputs of
// each row are declared in outputs/outputs.hpp; `flexarm outputs` lists both.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexarm/outputs/outputs.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// One declared figure: its name, unit, meaning and places, a short label for tables (with the
/// same placeholders), and what it is indexed over.
struct FigureDescription {
  OutputDescription text;
  std::string_view label;
  OutputIndex index = OutputIndex::kNone;
};

/// Every figure, in the order of summary.json's keys and results.csv's columns.
[[nodiscard]] std::vector<FigureDescription> figureDescriptions();

/// Every declared output, the rows' (outputs/outputs.hpp) and the run's figures: what
/// `flexarm outputs` prints.
[[nodiscard]] std::vector<OutputDescription> outputDescriptions();

/// How many links and trajectory segments a run has (the index ranges of its flat figures).
struct FigureLayout {
  std::size_t links = 0;
  std::size_t segments = 0;
};

/// results.csv's figure columns (those after `index` and the swept keys), in order.
[[nodiscard]] std::vector<std::string> sweepFigureHeader(const FigureLayout& layout);

/// The cells of those columns for a run, each preceded by a comma: the shortest digits, empty for
/// a figure not measured, text quoted. A run that was refused before it simulated has rows == 0
/// and its message.
void appendSweepFigures(const Summary& summary, const FigureLayout& layout, std::string& line);

/// A flat figure (a results.csv column, a study table's column) by its name with the index
/// filled in ("max_abs_tip_deflection_1", "residual_max_tip_distance").
struct FigureColumn {
  std::string name;
  std::string label;  // the placeholders filled in
  std::string unit;
};
/// The column of that name, or nothing when no numeric figure has it.
[[nodiscard]] std::optional<FigureColumn> figureColumn(std::string_view name);
/// Its value for a run: NaN when not measured (or the index is beyond the run's).
[[nodiscard]] double figureValue(const Summary& summary, std::string_view name);

}  // namespace flexarm
