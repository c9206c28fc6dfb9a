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
// docs/architecture.md describes the concerns; docs/tutorial.md builds a program on them.

#include "flexarm/common/error.hpp"
#include "flexarm/common/version.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/shaping/shapers.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/trajectory.hpp"
