#pragma once
// How a run is integrated (a scenario's `simulation:` block), as plain data.

#include "flexarm/common/names.hpp"

namespace flexarm {

/// CVODE's linear multistep families: BDF (stiff; the default) or Adams–Moulton.
enum class IntegrationMethod { kBdf, kAdams };
inline constexpr NameTable<IntegrationMethod, 2> kIntegrationMethodNames{
    {{IntegrationMethod::kBdf, "bdf"}, {IntegrationMethod::kAdams, "adams"}}};

struct SimulationSettings {
  double duration = 1.0;      // s
  double output_step = 1e-3;  // s between output rows
  double rtol = 1e-8;
  double atol = 1e-10;
  IntegrationMethod method = IntegrationMethod::kBdf;
  /// The most integrator steps over the whole run; a run that needs more stops there, with a
  /// message (a guard against a loop too stiff to integrate, not a tuning parameter).
  long max_steps = 500'000;
};

}  // namespace flexarm
