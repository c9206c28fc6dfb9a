#pragma once
// `flexarm modes`' report (docs/interface.md): the modes a scenario's arm has at rest in a
// configuration, as the command line and the browser page both give them.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// The largest number of modes per link `convergence` tabulates.
inline constexpr int kConvergenceMaxModes = 8;

/// The JSON object (as text, indented by `indent`, or compact for -1) of the modes of `model`
/// (the scenario's arm) at hub angles `angles`: under the scenario's feedback law (its linear
/// feedback: PD's gains as joint stiffness and damping, pd_deflection's deflection gains, the LQR
/// gain designed at the initial hub angles), `"joints": "closed_loop"`; without one (no control,
/// prescribed joints) with every joint held, `"held"`. Each mode with its frequency, damping
/// ratio, share of energy in the links' bending and character (link or joint). With `hub_rate`
/// the links' modes about a steady rotation (the first hub turning at it, the others held; throws
/// InputError without a key, as rotatingModes does); with `convergence` the held and
/// closed-loop frequencies for 1 to kConvergenceMaxModes modes per link in both families.
std::string modesReport(const Scenario& scenario, const Model& model, const Eigen::VectorXd& angles,
                        std::optional<double> hub_rate, bool convergence, int indent = 2);

}  // namespace flexarm
