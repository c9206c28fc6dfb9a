// Every malformed scenario in bad_scenarios/ is refused with the one line its first comment
// ("# expect: ...") announces, prefixed by the file's path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "support/corpus.hpp"

namespace flexarm {
namespace {

std::filesystem::path corpus() {
  return std::filesystem::path(FLEXARM_SOURCE_DIR) / "tests" / "io" / "bad_scenarios";
}

std::string expectedMessage(const std::filesystem::path& file) {
  return testing::announcedLine(file, "# expect: ");
}

TEST(ScenarioErrors, EveryMalformedFileIsRefusedWithItsMessage) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus())) {
    if (entry.path().extension() != ".yaml") {
      continue;
    }
    ++files;
    const std::string expected = expectedMessage(entry.path());
    ASSERT_FALSE(expected.empty()) << entry.path() << " has no '# expect:' line";
    try {
      (void)loadScenario(entry.path().string());
      ADD_FAILURE() << entry.path() << " was accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(entry.path().string() + ": ", 0), 0U)
          << "message does not start with the file name: " << message;
      EXPECT_NE(message.find(expected), std::string::npos)
          << entry.path().filename() << "\n  expected: " << expected << "\n  got:      " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "more than one line: " << message;
    }
  }
  EXPECT_GE(files, 30);
}

TEST(ScenarioErrors, AMissingFileIsNamed) {
  try {
    (void)loadScenario("/nonexistent/arm.yaml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/arm.yaml: cannot open the scenario file");
  }
}

TEST(Scenario, ReadsTheInterfaceExampleAndTheMaterialForm) {
  const std::string text = R"(
arm:
  gravity: 9.81
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2, hub_inertia: 0.001,
       modal_damping: 0.01}
    - {length: 0.5, density: 7850, youngs_modulus: 210e9, section: {width: 0.027, thickness: 0.002},
       modes: 3}
  payload: {mass: 0.025, inertia: 1e-5}
initial:
  theta_deg: [-90, 5]
  dtheta: [0.1, 0]
  deflection: [[0.001, 0], [0, 0, 0]]
control:
  kp: [200, 200]
  kd: [10, 10]
simulation:
  duration: 3.0
  output_step: 0.002
  rtol: 1.0e-9
  atol: 1.0e-11
)";
  const Scenario scenario = parseScenario(text, "example.yaml");
  ASSERT_EQ(scenario.arm.links.size(), 2U);
  EXPECT_DOUBLE_EQ(scenario.arm.gravity, 9.81);
  EXPECT_DOUBLE_EQ(scenario.arm.links[0].hub_inertia, 0.001);
  // Material form: rhoA = 7850 * 0.027 * 0.002, EI = E w t^3 / 12.
  EXPECT_NEAR(scenario.arm.links[1].mass_per_length, 0.4239, 1e-12);
  EXPECT_NEAR(scenario.arm.links[1].flexural_rigidity, 3.78, 1e-9);
  EXPECT_EQ(scenario.arm.links[1].modes, 3);
  EXPECT_NEAR(scenario.initial.theta(0), -M_PI / 2, 1e-15);
  EXPECT_NEAR(scenario.initial.theta(1), 5 * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(scenario.initial.dtheta(0), 0.1);
  ASSERT_TRUE(scenario.control.has_value());
  EXPECT_DOUBLE_EQ(scenario.control->kp(1), 200.0);
  EXPECT_DOUBLE_EQ(scenario.simulation.output_step, 0.002);
  EXPECT_DOUBLE_EQ(scenario.simulation.rtol, 1e-9);
  const Model model = Model::build(scenario.arm);
  Eigen::VectorXd q, v;
  initialState(scenario, model, q, v);
  EXPECT_DOUBLE_EQ(q(1), 0.001);
  EXPECT_DOUBLE_EQ(v(0), 0.1);
  EXPECT_EQ(q.size(), 7);
}

TEST(Scenario, ShippedPresetsLoad) {
  for (const char* name : {"free_fall_validation.yaml", "paper_arm.yaml"}) {
    const auto path = std::filesystem::path(FLEXARM_SOURCE_DIR) / "scenarios" / name;
    EXPECT_NO_THROW((void)loadScenario(path.string())) << name;
  }
}

}  // namespace
}  // namespace flexarm
