#pragma once
// flexarm's public C++ API in one include: #include <flexarm/flexarm.hpp>.
//
//   const flexarm::Scenario scenario = flexarm::loadScenario("arm.yaml");
//   const flexarm::Model model = flexarm::Model::build(scenario.arm);
//   flexarm::Workspace workspace(model);
//   flexarm::massMatrix(model, workspace, q);               // workspace.mass_matrix
//   flexarm::forwardDynamics(model, workspace, q, v, tau);  // workspace.accelerations
//   const flexarm::Result result = flexarm::runScenario(scenario);  // rows and figures
//
//   const flexarm::Result mine = flexarm::runScenario(      // with a law of one's own
//       scenario, [](const flexarm::Model& m, const flexarm::Command& c) {
//         return std::make_unique<MyLaw>(m, c);
//       });
//
// These headers, and those they include, are what `cmake --install` installs; the rest of the
// tree (the scenario reader's YAML, the integrator's SUNDIALS, the studies, sweeps and the
// command line) is private. docs/architecture.md describes the concerns; docs/tutorial.md builds
// a program on them.

#include "flexarm/calibration/fit.hpp"
#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/version.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/control/digital_controller.hpp"
#include "flexarm/control/lqr.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/outputs/outputs.hpp"
#include "flexarm/pipeline/figures.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"
#include "flexarm/shaping/shape_samples.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/trajectory.hpp"
