#pragma once
// The shortest rest-to-rest motion along a scenario's path (or its joint moves) under limits on
// the torques, the links' deflections, the tip's distance from the path and the residual vibration,
// the last robust across a band of first-mode frequencies (docs/shaping.md, "Optimised timing").
//
// The variables: each segment's duration T_k and the control values of its spline timing law
// (trajectory/timing.hpp), so that every candidate command stays on the path by construction. A
// candidate is simulated on the nominal arm and on arms whose flexural rigidity is scaled until
// their first closed-loop link mode at the start sits at the band's frequencies; each holds the
// nominal arm's command and law (a real arm stiffer or softer than the model gets the same
// command). The limits become smooth inequality constraints g ≥ 0 on the maxima of the signals
// over short windows. A constrained optimiser (SciPy's SLSQP, python/flexarm/_optimize.py)
// drives it through evaluate() and jacobian().

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexarm/io/overrides.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {
class ScenarioText;
struct Scenario;
}  // namespace flexarm

namespace flexarm::optimize {

/// A run of constraints of one limit: one per window of the motion or of the residual window.
struct ConstraintGroup {
  std::string limit;  ///< the optimize key: max_residual, max_torque, max_tip_deflection, ...
  int index = 0;      ///< the band arm, joint, link or segment it concerns (from 0)
  double bound = 0.0;
  Eigen::Index begin = 0;
  Eigen::Index count = 0;
};

/// One candidate's figures.
struct Candidate {
  double motion_time = 0.0;  ///< s, the sum of the segments' durations
  /// 1 − value / bound per window (the bound kept kBoundMargin inside the scenario's): ≥ 0 where
  /// the limit is met. A run that fails gives −1 everywhere.
  Eigen::VectorXd constraints;
  bool complete = true;
};

/// How close to each bound the optimiser aims: a share inside it, so that its stopping test's
/// tolerance cannot leave a limit exceeded.
inline constexpr double kBoundMargin = 1e-3;

/// Candidates are integrated at least this tightly: their differences (a finite-difference
/// Jacobian, steps of 1e-5 of a duration) must stand above the integrator's error.
inline constexpr double kOptimizeRtol = 1e-8;
inline constexpr double kOptimizeAtol = 1e-10;

class TimingProblem {
 public:
  /// Reads the scenario (with `overrides`, among them the optimize block's keys) and sets up the
  /// problem: the band's arms, the residual window, the warm start. Throws flexarm::InputError for
  /// a scenario without an optimize block or a trajectory this cannot time (a spin-up).
  TimingProblem(const std::string& text, const std::string& source,
                std::vector<ScenarioOverride> overrides);
  ~TimingProblem();
  TimingProblem(const TimingProblem&) = delete;
  TimingProblem& operator=(const TimingProblem&) = delete;

  [[nodiscard]] Eigen::Index variableCount() const;
  [[nodiscard]] std::size_t segmentCount() const;
  [[nodiscard]] int speedValues() const;
  /// The ZVDD-shaped command's timing (the baseline's, in path space for a tip path) fitted by
  /// spline laws: durations T_k + the shaper's length, speed values by least squares.
  [[nodiscard]] const Eigen::VectorXd& initialPoint() const;
  [[nodiscard]] const Eigen::VectorXd& lowerBounds() const;
  [[nodiscard]] const Eigen::VectorXd& upperBounds() const;
  [[nodiscard]] const std::vector<ConstraintGroup>& constraintGroups() const;
  [[nodiscard]] Eigen::Index constraintCount() const;
  /// The first-mode frequency ratios of the band's arms (nominal 1) and their stiffness factors.
  [[nodiscard]] const std::vector<double>& bandRatios() const;
  [[nodiscard]] const std::vector<double>& stiffnessFactors() const;
  /// s: how long the residual is watched once the command rests.
  [[nodiscard]] double residualWindow() const;

  /// Simulates the candidate on every arm of the band (on `threads` threads, 0 one per core).
  [[nodiscard]] Candidate evaluate(const Eigen::VectorXd& x, unsigned threads = 0) const;
  /// d constraints / d x by forward differences from `at` (evaluate(x)), the candidates run in
  /// parallel.
  [[nodiscard]] Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, const Candidate& at,
                                         unsigned threads = 0) const;
  /// The runnable scenario of a candidate (optimized.yaml): the scenario with spline timing laws,
  /// no shaper, the integrator's tolerances and a duration that shows the residual window.
  [[nodiscard]] std::string scenarioYaml(const Eigen::VectorXd& x) const;
  /// The candidate's nominal run, all rows.
  [[nodiscard]] Result run(const Eigen::VectorXd& x) const;
  /// optimize.json: the optimum's figures against each limit, the band, the baselines (the
  /// scenario's command unshaped and ZV-, ZVD-, ZVDD-, EI-shaped) and their residual across a
  /// wider band. `solver` is merged in as the "solver" entry (JSON text).
  [[nodiscard]] std::string reportJson(const Eigen::VectorXd& x, const std::string& solver) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flexarm::optimize
