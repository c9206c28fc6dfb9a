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
//   const flexarm::Result mine = flexarm::runScenario(scenario,   // with a law of one's own
//       [](const flexarm::Model& m, const flexarm::Command& c) { return std::make_unique<MyLaw>(m,
//       c); });
//
// docs/architecture.md describes the concerns; docs/tutorial.md builds a program on them.

#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/version.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/trajectory.hpp"
