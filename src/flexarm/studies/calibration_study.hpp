#pragma once
// The calibration study (`kind: calibration`): measured natural frequencies (the paper's Table 1)
// fitted by several sets of the arm's parameters, showing what the data reconcile and what they do
// not; and a synthetic lab experiment (a known arm under the nominal model's command, its sensors
// read with noise) fitted back with its uncertainties, and what the calibration does for a shaper.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "flexarm/studies/study.hpp"

namespace flexarm {

/// The study's tables (study.json "tables"); the experiment's files (measured.csv, fit.json,
/// fitted.yaml, the fitted run) in FOLDER/experiment/.
nlohmann::ordered_json calibrationStudy(const StudySpec& study,
                                        const std::filesystem::path& folder);

}  // namespace flexarm
