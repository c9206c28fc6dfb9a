// `flexarm outputs [--json | --markdown]`: every declared output (outputs/outputs.hpp and
// pipeline/figures.hpp) with its unit, meaning and where it appears. docs/interface.md's tables
// of outputs are this command's --markdown, kept equal by a test.

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/pipeline/figures.hpp"

namespace flexarm::cli {
namespace {

std::vector<std::string> placesOf(unsigned places) {
  std::vector<std::string> names;
  if ((places & kInTimeseries) != 0U) {
    names.emplace_back("timeseries");
  }
  if ((places & kInSummary) != 0U) {
    names.emplace_back("summary");
  }
  if ((places & kInSweep) != 0U) {
    names.emplace_back("sweep");
  }
  return names;
}

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string text;
  for (const std::string& word : words) {
    text += (text.empty() ? "" : separator) + word;
  }
  return text;
}

// Markdown table cells: a pipe inside a cell would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

void printMarkdown(const std::vector<OutputDescription>& outputs, std::ostream& out) {
  const auto table = [&](const char* title, unsigned place) {
    out << "**" << title << "**\n\n| name | unit | in | meaning |\n|---|---|---|---|\n";
    for (const OutputDescription& output : outputs) {
      if ((output.places & place) != 0U &&
          (place != kInSweep || (output.places & (kInTimeseries | kInSummary)) == 0U)) {
        out << "| `" << output.name << "` | " << (output.unit.empty() ? "" : cell(output.unit))
            << " | " << joined(placesOf(output.places), ", ") << " | " << cell(output.description)
            << " |\n";
      }
    }
    out << "\n";
  };
  table("timeseries.csv: one column per output, one row per output time", kInTimeseries);
  table("summary.json: its top-level keys (also in results.csv where it says sweep)", kInSummary);
  table("results.csv only: one row per run of a sweep (and the figures a study table names)",
        kInSweep);
}

}  // namespace

void registerOutputsCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "outputs",
      "List every output: timeseries.csv's columns, summary.json's keys, results.csv's "
      "columns");
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "A JSON list of {name, unit, description, in}");
  command->add_flag("--markdown", *markdown, "Markdown tables (docs/interface.md's)");
  command->callback([json, markdown]() {
    if (*json && *markdown) {
      throw UsageError("outputs: give --json or --markdown, not both");
    }
    const std::vector<OutputDescription> outputs = outputDescriptions();
    if (*json) {
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const OutputDescription& output : outputs) {
        list.push_back({{"name", output.name},
                        {"unit", output.unit},
                        {"description", output.description},
                        {"in", placesOf(output.places)}});
      }
      std::cout << list.dump(2) << "\n";
      return;
    }
    if (*markdown) {
      printMarkdown(outputs, std::cout);
      return;
    }
    std::size_t width = 0;
    for (const OutputDescription& output : outputs) {
      width = std::max(width, output.name.size());
    }
    for (const OutputDescription& output : outputs) {
      std::cout << std::left << std::setw(static_cast<int>(width) + 2) << output.name
                << std::setw(8) << (output.unit.empty() ? "-" : std::string(output.unit))
                << std::setw(28) << joined(placesOf(output.places), ",") << output.description
                << "\n";
    }
  });
}

}  // namespace flexarm::cli
