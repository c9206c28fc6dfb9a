// An example of flexarm's C++ API: the dynamics of a scenario's arm at one state, then the whole
// run of the scenario, in memory. Usage: arm_example SCENARIO.yaml
#include <flexarm/flexarm.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: arm_example SCENARIO.yaml\n";
    return 2;
  }
  try {
    const flexarm::Scenario scenario = flexarm::loadScenario(argv[1]);
    const flexarm::Model model = flexarm::Model::build(scenario.arm);
    flexarm::Workspace workspace(model);
    const int n = model.coordinateCount();

    // The arm at rest in its start configuration: its generalised inertia, and the accelerations
    // that a torque of 1 N m on joint 1 gives it.
    Eigen::VectorXd q, v;
    flexarm::initialState(scenario, model, q, v);
    flexarm::massMatrix(model, workspace, q);
    Eigen::VectorXd torque = Eigen::VectorXd::Zero(n);
    torque(model.jointIndices()[0]) = 1.0;
    flexarm::forwardDynamics(model, workspace, q, v, torque);
    std::cout << "flexarm " << flexarm::kVersion << ": " << model.linkCount() << " links, " << n
              << " coordinates\n"
              << "M(0, 0) = " << workspace.mass_matrix(0, 0) << " kg m^2\n"
              << "q''(0) under 1 N m on joint 1 = " << workspace.accelerations(0) << " rad/s^2\n";

    // The whole run.
    const flexarm::Result result = flexarm::runScenario(scenario);
    std::cout << "run: " << (result.summary.complete ? "complete" : "incomplete") << ", "
              << result.rows() << " rows, peak |tip deflection| of link 1 "
              << 1e3 * result.summary.max_abs_tip_deflection(0) << " mm\n";
    return result.summary.complete ? 0 : 1;
  } catch (const flexarm::InputError& error) {
    std::cerr << error.what() << "\n";
    return 1;
  }
}
