#pragma once
// The optimised-command study (`kind: optimize`): each case's scenario solved by flexarm optimize
// (the shortest timing of its path under its optimize block), set beside the scenario's command
// unshaped and shaped by ZVDD (in joint and path space) and EI: motion time, residual across the
// band of first-mode frequencies, peak torque and error to the path.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "flexarm/studies/study.hpp"

namespace flexarm {

/// The study's tables (study.json "tables"); each case's optimize.json, optimized.yaml and run in
/// FOLDER/<case>/. Throws flexarm::InputError when `optimizer` is empty or a case fails.
nlohmann::ordered_json optimizeStudy(const StudySpec& study, const std::filesystem::path& folder,
                                     const decltype(ReproduceOptions::optimizer)& optimizer);

}  // namespace flexarm
