#pragma once
// Tables of natural frequencies in a study (a manifest's `modal_tables:`): each row an arm (a
// scenario with changes) analysed one way, its lowest frequencies beside reference values
// (published or exact) where the manifest gives them. The study "beyond the paper's assumptions"
// uses them for the rotating beam and the De Luca–Siciliano arm (docs/studies.md).

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "flexarm/io/yaml_reader.hpp"
#include "flexarm/studies/study.hpp"

namespace flexarm {

/// Reads one entry of `modal_tables` (throws InputError naming the manifest and key).
ModalTable readModalTable(const io::YamlReader& reader, const YAML::Node& node,
                          const std::string& key, const std::filesystem::path& folder);

/// Computes the table: {"title", "columns", "rows", "note"}, as the runs tables are written. A row
/// whose arm cannot be analysed has null cells and its reason in the note.
nlohmann::ordered_json computeModalTable(const ModalTable& table);

}  // namespace flexarm
