#include "flexarm/optimize/timing_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

#include <Eigen/QR>
#include <nlohmann/json.hpp>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/parallel_for.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/json_number.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/trajectory/path.hpp"
#include "flexarm/trajectory/timing.hpp"

namespace flexarm::optimize {

using nlohmann::ordered_json;

namespace {

// Windows per signal: the motion is cut into kMotionWindows equal parts, the residual window into
// kResidualWindows. Each constraint is a signal's largest magnitude over one window: far fewer
// constraints than rows, each nearly smooth in the variables (its maximum moves inside it).
constexpr int kMotionWindows = 60;
constexpr int kResidualWindows = 60;
// Forward-difference steps: of a duration, relative; of a speed value (of order 1), absolute.
constexpr double kDurationStep = 1e-5;
constexpr double kSpeedValueStep = 1e-5;
// How the band's arms are found: the stiffness factor k of every link's EI that puts the first
// closed-loop link mode at ratio r of the nominal one, by the fixed point k ← k (r f0 / f(k))²
// (f ∝ √EI for the links alone), to kBandTolerance.
constexpr double kBandTolerance = 1e-9;
constexpr int kBandIterations = 30;
// The wider band the report shows each command's residual across (ratios of the first mode).
constexpr double kReportBandHalfWidth = 0.3;
constexpr int kReportBandPoints = 13;

std::string numberText(double value) {
  return formatShortest(value);
}

std::string listText(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) {
    text += (k == 0 ? "" : ", ") + numberText(values[k]);
  }
  return text + "]";
}

std::string segmentKey(std::size_t k, const char* field) {
  return "trajectory.segments[" + std::to_string(k) + "]." + field;
}

// The largest |f| over the rows of [begin, end) of a uniformly sampled signal (times t_0 + i h),
// with f interpolated at `begin` itself so that the value moves continuously with the window.
double windowMaximum(const Eigen::VectorXd& f, double t0, double h, double begin, double end) {
  const auto rows = static_cast<double>(f.size());
  const double first = std::clamp((begin - t0) / h, 0.0, rows - 1.0);
  const auto below = static_cast<Eigen::Index>(std::floor(first));
  const Eigen::Index above = std::min<Eigen::Index>(below + 1, f.size() - 1);
  const double weight = first - static_cast<double>(below);
  double largest = std::abs((1.0 - weight) * f(below) + weight * f(above));
  for (Eigen::Index i = above; i < f.size() && t0 + static_cast<double>(i) * h < end; ++i) {
    largest = std::max(largest, std::abs(f(i)));
  }
  return largest;
}

// A command's runs on the band's arms: when it rests, and each arm's run to then plus the window.
struct CommandRuns {
  double motion = 0.0;
  std::vector<Result> band;
};

// What the report gives of a command: when it rests, the residual on each band arm, the
// nominal arm's peaks.
struct CommandFigures {
  double motion_time = 0.0;
  std::vector<double> residual;  // per band arm, m
  std::vector<double> peak_torque;
  std::vector<double> peak_deflection;
  std::vector<double> error_to_path;  // per segment; NaN for joint moves
  bool complete = true;
};

// A command's figures from its runs: the residual on every band arm, the nominal arm's peaks.
CommandFigures figuresFrom(const CommandRuns& runs, std::size_t nominal_index) {
  const std::vector<Result>& band = runs.band;
  CommandFigures figures;
  figures.motion_time = runs.motion;
  for (const Result& result : band) {
    figures.complete = figures.complete && result.summary.complete;
    figures.residual.push_back(result.summary.residual.measured
                                   ? result.summary.residual.max_tip_distance
                                   : std::numeric_limits<double>::quiet_NaN());
  }
  const Summary& summary = band[nominal_index].summary;
  for (Eigen::Index j = 0; j < summary.max_abs_torque.size(); ++j) {
    figures.peak_torque.push_back(summary.max_abs_torque(j));
  }
  for (Eigen::Index l = 0; l < summary.max_abs_tip_deflection.size(); ++l) {
    figures.peak_deflection.push_back(summary.max_abs_tip_deflection(l));
  }
  for (const SegmentTracking& tracking : summary.tracking) {
    figures.error_to_path.push_back(tracking.max_error_to_path);
  }
  return figures;
}

}  // namespace

struct TimingProblem::State {
  std::unique_ptr<ScenarioText> text;
  std::vector<ScenarioOverride> overrides;
  std::string source;
  OptimizeSettings limits;
  std::size_t segments = 0;
  std::size_t joints = 0;
  bool joint_space = false;
  int values = 0;  // speed values per segment
  double output_step = 0.0;
  double rtol = kOptimizeRtol;
  double atol = kOptimizeAtol;
  double window = 0.0;                      // residual window, s
  std::vector<std::string> stiffness_keys;  // per link: flexural_rigidity or youngs_modulus
  std::vector<double> stiffness_values;     // nominal
  double nominal_first_mode_hz = 0.0;
  std::vector<double> band_ratios;
  std::vector<double> band_factors;
  Eigen::VectorXd initial, lower, upper;
  std::vector<ConstraintGroup> groups;
  Eigen::Index constraint_count = 0;
  std::vector<double> scenario_durations;

  [[nodiscard]] std::vector<ScenarioOverride> stiffnessOverrides(double factor) const {
    std::vector<ScenarioOverride> result;
    for (std::size_t l = 0; l < stiffness_keys.size(); ++l) {
      result.push_back({stiffness_keys[l], numberText(stiffness_values[l] * factor)});
    }
    return result;
  }

  [[nodiscard]] double firstModeHz(const std::vector<ScenarioOverride>& extra) const {
    std::vector<ScenarioOverride> all = overrides;
    all.insert(all.end(), extra.begin(), extra.end());
    const RunPlan plan(text->load(all));
    return firstLinkModeHz(plan);
  }

  // The stiffness factor whose arm's first link mode is `ratio` times the nominal one.
  [[nodiscard]] double factorFor(double ratio) const {
    double factor = ratio * ratio;
    for (int iteration = 0; iteration < kBandIterations; ++iteration) {
      const double frequency = firstModeHz(stiffnessOverrides(factor));
      const double next = factor * std::pow(ratio * nominal_first_mode_hz / frequency, 2);
      if (std::abs(next - factor) <= kBandTolerance * factor) {
        return next;
      }
      factor = next;
    }
    throw InputError(source + ": optimize.frequency_band: the arm whose first mode is " +
                     formatSignificant(ratio, 4) +
                     " times the nominal one was not found by scaling its stiffness");
  }

  // The candidate's overrides: spline timing laws, no shaper, tight tolerances, a duration that
  // shows the residual window.
  [[nodiscard]] std::vector<ScenarioOverride> candidateOverrides(const Eigen::VectorXd& x) const {
    std::vector<ScenarioOverride> result = overrides;
    double motion = 0.0;
    for (std::size_t k = 0; k < segments; ++k) {
      const double duration = x(static_cast<Eigen::Index>(k));
      motion += duration;
      std::vector<double> speeds(static_cast<std::size_t>(values));
      for (int j = 0; j < values; ++j) {
        speeds[static_cast<std::size_t>(j)] =
            std::max(0.0, x(static_cast<Eigen::Index>(segments + k * values + j)));
      }
      result.push_back({segmentKey(k, "duration"), numberText(duration)});
      result.push_back({segmentKey(k, "timing"), "spline"});
      result.push_back({segmentKey(k, "speed_profile"), listText(speeds)});
    }
    result.push_back({"shaper.type", "none"});
    result.push_back({"simulation.duration", numberText(motion + window)});
    result.push_back({"simulation.rtol", numberText(rtol)});
    result.push_back({"simulation.atol", numberText(atol)});
    return result;
  }

  // Runs `base` (overrides of the scenario text) on the nominal arm and on each band arm, the
  // band arms holding the nominal arm's command and law.
  [[nodiscard]] std::vector<Result> runBand(const std::vector<ScenarioOverride>& base,
                                            const std::vector<double>& factors, unsigned threads,
                                            RowStorage storage) const {
    const Scenario nominal = text->load(base);
    std::vector<Result> results(factors.size());
    parallelFor(factors.size(), threads, [&](std::size_t b) {
      // Each arm its own nominal plan: a held law is the nominal plan's controller, whose
      // workspace one simulation at a time may use.
      const RunPlan nominal_plan(nominal);
      std::vector<ScenarioOverride> arm = base;
      const std::vector<ScenarioOverride> stiffness = stiffnessOverrides(factors[b]);
      arm.insert(arm.end(), stiffness.begin(), stiffness.end());
      const RunPlan plan(text->load(arm), nominal_plan, HeldInputs::kCommandAndController);
      RunRecorder recorder(plan.description(), storage);
      results[b] = recorder.finish(plan.simulate(recorder));
    });
    return results;
  }

  // A candidate that could not be run, or whose run failed: every constraint violated.
  [[nodiscard]] Candidate failedCandidate(double motion) const {
    Candidate failed;
    failed.motion_time = motion;
    failed.constraints = Eigen::VectorXd::Constant(constraint_count, -1.0);
    failed.complete = false;
    return failed;
  }

  [[nodiscard]] Candidate constraintsOf(const std::vector<Result>& band, double motion) const {
    for (const Result& result : band) {
      if (!result.summary.complete) {
        return failedCandidate(motion);
      }
    }
    Candidate candidate;
    candidate.motion_time = motion;
    candidate.constraints.resize(constraint_count);
    const std::size_t nominal = band_ratios.size() / 2;
    const Result& run = band[nominal];
    const Eigen::VectorXd time = run.columnValues("t");
    const double t0 = time(0);
    const double h = output_step;
    const double step = window / kResidualWindows;
    // Every window: the motion's, then the residual window's.
    const auto windows = [&](const Eigen::VectorXd& signal, Eigen::Index begin) {
      for (int w = 0; w < kMotionWindows; ++w) {
        candidate.constraints(begin + w) = windowMaximum(signal, t0, h, motion * w / kMotionWindows,
                                                         motion * (w + 1) / kMotionWindows);
      }
      for (int w = 0; w < kResidualWindows; ++w) {
        candidate.constraints(begin + kMotionWindows + w) =
            windowMaximum(signal, t0, h, motion + w * step, motion + (w + 1) * step);
      }
    };
    for (const ConstraintGroup& group : groups) {
      if (group.limit == "max_torque") {
        windows(run.columnValues("torque_" + std::to_string(group.index + 1)), group.begin);
      } else if (group.limit == "max_tip_deflection") {
        windows(run.columnValues("tip_deflection_" + std::to_string(group.index + 1)), group.begin);
      } else if (group.limit == "max_error_to_path") {
        const SegmentTracking& tracking =
            run.summary.tracking.at(static_cast<std::size_t>(group.index));
        candidate.constraints(group.begin) = tracking.max_error_to_path;
      } else {  // max_residual, per band arm
        const Result& arm = band[static_cast<std::size_t>(group.index)];
        const Eigen::Index last = arm.rows() - 1;
        const double end_x = arm.values(last, arm.column("x_ref"));
        const double end_y = arm.values(last, arm.column("y_ref"));
        const Eigen::VectorXd distance = ((arm.columnValues("x").array() - end_x).square() +
                                          (arm.columnValues("y").array() - end_y).square())
                                             .sqrt()
                                             .matrix();
        for (int w = 0; w < kResidualWindows; ++w) {
          candidate.constraints(group.begin + w) =
              windowMaximum(distance, t0, h, motion + w * step, motion + (w + 1) * step);
        }
      }
      const double bound = group.bound * (1.0 - kBoundMargin);
      auto segment = candidate.constraints.segment(group.begin, group.count);
      segment = (1.0 - segment.array() / bound).matrix();
    }
    return candidate;
  }

  [[nodiscard]] double motionOf(const Eigen::VectorXd& x) const {
    return x.head(static_cast<Eigen::Index>(segments)).sum();
  }

  // A command run on the band's arms, each from rest to the command's rest plus the window.
  [[nodiscard]] CommandRuns runCommand(const std::vector<ScenarioOverride>& command,
                                       const std::vector<double>& factors) const {
    // When the command rests, to run each arm to then plus the window.
    std::vector<ScenarioOverride> base = command;
    base.push_back({"simulation.rtol", numberText(rtol)});
    base.push_back({"simulation.atol", numberText(atol)});
    double motion = 0.0;
    {
      const RunPlan plan(text->load(base));
      motion = plan.description().settle_time;
    }
    base.push_back({"simulation.duration", numberText(motion + window)});
    return {motion, runBand(base, factors, 0, RowStorage::kKeep)};
  }

  [[nodiscard]] CommandFigures figuresOf(const std::vector<ScenarioOverride>& command,
                                         const std::vector<double>& factors,
                                         std::size_t nominal_index) const {
    return figuresFrom(runCommand(command, factors), nominal_index);
  }
};

namespace {

// The ZVDD-shaped timing of a segment fitted by a spline law: the shaped speed Σ A_i ṡ(t − t_i)
// over T + L, normalised, projected on the spline's basis by least squares (negative values, which
// the law does not take, set to 0), scaled to a mean of 1.
std::vector<double> fittedSpeedValues(const trajectory::SegmentTiming& timing,
                                      const shaping::Shaper& shaper, int values) {
  constexpr int kSamples = 400;
  const double duration = timing.duration() + shaper.length();
  const int count = values + 4;
  const trajectory::BSplineCurve basis(
      3, std::vector<Eigen::Vector2d>(static_cast<std::size_t>(count), Eigen::Vector2d::Zero()));
  Eigen::MatrixXd design(kSamples, values);
  Eigen::VectorXd target(kSamples);
  for (int s = 0; s < kSamples; ++s) {
    const double tau = (s + 0.5) / kSamples;
    double speed = 0.0;
    for (std::size_t i = 0; i < shaper.size(); ++i) {
      speed += shaper.amplitudes[i] * timing.at(tau * duration - shaper.times[i]).speed;
    }
    target(s) = speed * duration / timing.length();
    for (int j = 0; j < values; ++j) {
      design(s, j) = basis.basisFunction(j + 2, tau);
    }
  }
  Eigen::VectorXd fitted = design.colPivHouseholderQr().solve(target).cwiseMax(0.0);
  if (!(fitted.maxCoeff() > 0.0)) {
    fitted.setOnes();
  }
  fitted *= static_cast<double>(values) / fitted.sum();
  return {fitted.data(), fitted.data() + fitted.size()};
}

}  // namespace

TimingProblem::TimingProblem(const std::string& text, const std::string& source,
                             std::vector<ScenarioOverride> overrides)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.text = std::make_unique<ScenarioText>(text, source);
  s.overrides = std::move(overrides);
  s.source = source;
  const Scenario scenario = s.text->load(s.overrides);
  if (!scenario.optimize) {
    throw InputError(source +
                     ": optimize: expected an optimize block (max_residual, max_torque, ...) "
                     "saying what the motion must meet");
  }
  s.limits = *scenario.optimize;
  const trajectory::TrajectorySpec& spec = *scenario.trajectory;
  s.segments = spec.segments.size();
  s.joints = scenario.arm.links.size();
  s.joint_space = spec.jointSpace();
  for (std::size_t k = 0; k < s.segments; ++k) {
    if (spec.segments[k].type == trajectory::SegmentType::kSpinUp) {
      throw InputError(source + ": " + segmentKey(k, "type") +
                       ": expected a joint move or a tip path to time (a spin-up keeps turning; it "
                       "has no rest to reach)");
    }
    s.scenario_durations.push_back(spec.segments[k].duration);
  }
  if (s.limits.max_error_to_path && s.joint_space) {
    throw InputError(source +
                     ": optimize.max_error_to_path: the trajectory is joint moves, which have no "
                     "path to keep to");
  }
  // Enough values to shape one segment's speed freely (a shaper's staircase of ramps), not so
  // many that the Jacobian of a many-segment path costs minutes.
  s.values = s.limits.speed_values > 0
                 ? s.limits.speed_values
                 : std::max(4, kAutomaticSpeedValues / static_cast<int>(s.segments));
  s.output_step = scenario.simulation.output_step;
  s.rtol = std::min(kOptimizeRtol, scenario.simulation.rtol);
  s.atol = std::min(kOptimizeAtol, scenario.simulation.atol);
  for (std::size_t l = 0; l < s.joints; ++l) {
    const std::string link = "arm.links[" + std::to_string(l) + "].";
    for (const char* name : {"flexural_rigidity", "youngs_modulus"}) {
      if (const std::optional<double> value = s.text->number(link + name, s.overrides)) {
        s.stiffness_keys.push_back(link + name);
        s.stiffness_values.push_back(*value);
        break;
      }
    }
    if (s.stiffness_keys.size() != l + 1) {
      throw InputError(source + ": " + link +
                       "youngs_modulus: expected the link's stiffness (youngs_modulus or "
                       "flexural_rigidity), which the band's arms scale");
    }
  }

  // The baseline: the scenario's command shaped by ZVDD (in path space for a tip path), at the
  // first closed-loop mode as it follows the configuration.
  std::vector<ScenarioOverride> zvdd = s.overrides;
  zvdd.push_back({"shaper.type", "zvdd"});
  zvdd.push_back({"shaper.frequency", "auto"});
  zvdd.push_back({"shaper.damping", "auto"});
  zvdd.push_back({"shaper.space", s.joint_space ? "joint" : "path"});
  const RunPlan baseline(s.text->load(zvdd));
  s.nominal_first_mode_hz = firstLinkModeHz(baseline);
  if (!std::isfinite(s.nominal_first_mode_hz)) {
    throw InputError(source +
                     ": control: expected a feedback law under which the arm has a closed-loop "
                     "link mode (the band is of its frequency)");
  }
  // The residual window: the scenario's own time after its motion (2 s without a duration), and
  // at least two periods of the first mode.
  const double scenario_motion =
      std::accumulate(s.scenario_durations.begin(), s.scenario_durations.end(), 0.0);
  const double scenario_window = scenario.simulation.duration > scenario_motion
                                     ? scenario.simulation.duration - scenario_motion
                                     : kSettlingTime;
  s.window = std::max(scenario_window, 2.0 / s.nominal_first_mode_hz);

  if (s.limits.residual_of_baseline) {
    // What the baseline leaves on the nominal arm over the same window.
    s.limits.max_residual = s.figuresOf(zvdd, {1.0}, 0).residual.front();
    if (!(s.limits.max_residual > 0.0)) {
      throw InputError(source +
                       ": optimize.max_residual: baseline: the ZVDD-shaped command's residual "
                       "could not be measured (its run does not complete)");
    }
  }
  const int points = s.limits.band_points;
  for (int p = 0; p < points; ++p) {
    const double ratio = 1.0 + s.limits.frequency_band * (2.0 * p / (points - 1) - 1.0);
    s.band_ratios.push_back(ratio);
    s.band_factors.push_back(p == points / 2 ? 1.0 : s.factorFor(ratio));
  }

  // Variables and their bounds; the warm start.
  const auto n = static_cast<Eigen::Index>(s.segments * (1 + s.values));
  s.initial.resize(n);
  s.lower.resize(n);
  s.upper.resize(n);
  const shaping::Shaper shaper =
      shaping::designZvdk(2, baseline.shaper().lowest_hz, baseline.shaper().damping_ratio);
  for (std::size_t k = 0; k < s.segments; ++k) {
    const trajectory::SegmentSpec& segment = spec.segments[k];
    const trajectory::SegmentTiming timing =
        trajectory::segmentTiming(segment, 1.0, segmentKey(k, ""));
    const auto index = static_cast<Eigen::Index>(k);
    s.initial(index) = segment.duration + shaper.length();
    s.lower(index) = 0.05 * segment.duration;
    s.upper(index) = 4.0 * s.initial(index);
    const std::vector<double> speeds = fittedSpeedValues(timing, shaper, s.values);
    for (int j = 0; j < s.values; ++j) {
      const auto v = static_cast<Eigen::Index>(s.segments + k * s.values + j);
      s.initial(v) = speeds[static_cast<std::size_t>(j)];
      s.lower(v) = 0.0;
      s.upper(v) = s.values;
    }
  }

  // The constraints.
  const auto add = [&](const char* limit, int index, double bound, Eigen::Index count) {
    s.groups.push_back({limit, index, bound, s.constraint_count, count});
    s.constraint_count += count;
  };
  for (int b = 0; b < points; ++b) {
    add("max_residual", b, s.limits.max_residual, kResidualWindows);
  }
  for (std::size_t j = 0; j < s.joints; ++j) {
    add("max_torque", static_cast<int>(j), s.limits.max_torque(static_cast<Eigen::Index>(j)),
        kMotionWindows + kResidualWindows);
  }
  if (s.limits.max_tip_deflection.size() > 0) {
    for (std::size_t l = 0; l < s.joints; ++l) {
      add("max_tip_deflection", static_cast<int>(l),
          s.limits.max_tip_deflection(static_cast<Eigen::Index>(l)),
          kMotionWindows + kResidualWindows);
    }
  }
  if (s.limits.max_error_to_path) {
    for (std::size_t k = 0; k < s.segments; ++k) {
      add("max_error_to_path", static_cast<int>(k), *s.limits.max_error_to_path, 1);
    }
  }
}

TimingProblem::~TimingProblem() = default;

Eigen::Index TimingProblem::variableCount() const {
  return state_->initial.size();
}
std::size_t TimingProblem::segmentCount() const {
  return state_->segments;
}
int TimingProblem::speedValues() const {
  return state_->values;
}
const Eigen::VectorXd& TimingProblem::initialPoint() const {
  return state_->initial;
}
const Eigen::VectorXd& TimingProblem::lowerBounds() const {
  return state_->lower;
}
const Eigen::VectorXd& TimingProblem::upperBounds() const {
  return state_->upper;
}
const std::vector<ConstraintGroup>& TimingProblem::constraintGroups() const {
  return state_->groups;
}
Eigen::Index TimingProblem::constraintCount() const {
  return state_->constraint_count;
}
const std::vector<double>& TimingProblem::bandRatios() const {
  return state_->band_ratios;
}
const std::vector<double>& TimingProblem::stiffnessFactors() const {
  return state_->band_factors;
}
double TimingProblem::residualWindow() const {
  return state_->window;
}

Candidate TimingProblem::evaluate(const Eigen::VectorXd& x, unsigned threads) const {
  const State& s = *state_;
  if (x.size() != variableCount()) {
    throw std::invalid_argument("a candidate needs " + std::to_string(variableCount()) +
                                " variables");
  }
  try {
    const std::vector<Result> band =
        s.runBand(s.candidateOverrides(x), s.band_factors, threads, RowStorage::kKeep);
    return s.constraintsOf(band, s.motionOf(x));
  } catch (const InputError&) {
    // A candidate the scenario cannot take (a spline the loader refuses): infeasible.
    return s.failedCandidate(s.motionOf(x));
  }
}

Eigen::MatrixXd TimingProblem::jacobian(const Eigen::VectorXd& x, const Candidate& at,
                                        unsigned threads) const {
  const State& s = *state_;
  const Eigen::Index n = variableCount();
  Eigen::MatrixXd result(s.constraint_count, n);
  parallelFor(static_cast<std::size_t>(n), threads, [&](std::size_t column) {
    const auto i = static_cast<Eigen::Index>(column);
    Eigen::VectorXd moved = x;
    const double step =
        i < static_cast<Eigen::Index>(s.segments) ? kDurationStep * x(i) : kSpeedValueStep;
    // Step down at an upper bound, so that the candidate stays inside the box.
    const double signed_step = moved(i) + step > s.upper(i) ? -step : step;
    moved(i) += signed_step;
    const Candidate other = evaluate(moved, 1);
    result.col(i) = (other.constraints - at.constraints) / signed_step;
  });
  return result;
}

std::string TimingProblem::scenarioYaml(const Eigen::VectorXd& x) const {
  return state_->text->text(state_->candidateOverrides(x));
}

Result TimingProblem::run(const Eigen::VectorXd& x) const {
  const RunPlan plan(state_->text->load(state_->candidateOverrides(x)));
  RunRecorder recorder(plan.description(), RowStorage::kKeep);
  return recorder.finish(plan.simulate(recorder));
}

std::string TimingProblem::reportJson(const Eigen::VectorXd& x, const std::string& solver) const {
  const State& s = *state_;
  const std::size_t nominal = s.band_ratios.size() / 2;
  // One set of runs for the optimum's figures and for its constraints' margins (the runs
  // evaluate(x) makes: the candidate already rests at ΣT and runs to it plus the window).
  const CommandRuns runs = s.runCommand(s.candidateOverrides(x), s.band_factors);
  const CommandFigures optimum = figuresFrom(runs, nominal);
  const Candidate candidate = s.constraintsOf(runs.band, s.motionOf(x));

  ordered_json report;
  report["scenario"] = s.source;
  report["motion_time"] = numberOrNull(optimum.motion_time);
  report["max_residual"] = s.limits.max_residual;
  report["max_residual_from"] = s.limits.residual_of_baseline ? "baseline" : "scenario";
  report["complete"] = optimum.complete;
  report["segments"] = ordered_json::array();
  for (std::size_t k = 0; k < s.segments; ++k) {
    std::vector<double> speeds(static_cast<std::size_t>(s.values));
    for (int j = 0; j < s.values; ++j) {
      speeds[static_cast<std::size_t>(j)] =
          x(static_cast<Eigen::Index>(s.segments + k * s.values + j));
    }
    report["segments"].push_back({{"duration", x(static_cast<Eigen::Index>(k))},
                                  {"scenario_duration", s.scenario_durations[k]},
                                  {"speed_profile", speeds}});
  }
  report["band"] = {{"frequency_band", s.limits.frequency_band},
                    {"first_mode_hz", s.nominal_first_mode_hz},
                    {"frequency_ratios", s.band_ratios},
                    {"stiffness_factors", s.band_factors},
                    {"residual_window_s", s.window}};

  // Each limit at the optimum: its largest value (over the windows; per band arm, joint, link or
  // segment) against its bound (one for all, or one each), whether one binds (within 1 % of its
  // bound) and whether all are met.
  ordered_json constraints = ordered_json::object();
  const auto entry = [](const char* unit, const ordered_json& bound,
                        const std::vector<double>& value) {
    bool active = false;
    bool met = true;
    for (std::size_t k = 0; k < value.size(); ++k) {
      const double limit = bound.is_array() ? bound[k].get<double>() : bound.get<double>();
      active = active || value[k] >= 0.99 * limit;
      met = met && value[k] <= limit;
    }
    return ordered_json{
        {"unit", unit}, {"bound", bound}, {"value", value}, {"active", active}, {"met", met}};
  };
  const auto each = [](const Eigen::VectorXd& bounds) {
    return ordered_json(std::vector<double>(bounds.data(), bounds.data() + bounds.size()));
  };
  constraints["max_residual"] = entry("m", s.limits.max_residual, optimum.residual);
  constraints["max_torque"] = entry("N m", each(s.limits.max_torque), optimum.peak_torque);
  if (s.limits.max_tip_deflection.size() > 0) {
    constraints["max_tip_deflection"] =
        entry("m", each(s.limits.max_tip_deflection), optimum.peak_deflection);
  }
  if (s.limits.max_error_to_path) {
    constraints["max_error_to_path"] =
        entry("m", *s.limits.max_error_to_path, optimum.error_to_path);
  }
  report["constraints"] = constraints;
  report["smallest_constraint_margin"] = numberOrNull(candidate.constraints.minCoeff());

  // The baselines: the scenario's command unshaped and shaped, on the same band.
  std::vector<ScenarioOverride> unshaped = s.overrides;
  unshaped.push_back({"shaper.type", "none"});
  struct Baseline {
    std::string name;
    std::string type;
    std::string space;
  };
  std::vector<Baseline> baselines{{"unshaped", "none", ""}};
  for (const char* type : {"zv", "zvd", "zvdd", "ei"}) {
    baselines.push_back({std::string(type) + "_joint", type, "joint"});
    if (!s.joint_space) {
      baselines.push_back({std::string(type) + "_path", type, "path"});
    }
  }
  const auto commandOf = [&](const Baseline& baseline) {
    std::vector<ScenarioOverride> command = s.overrides;
    command.push_back({"shaper.type", baseline.type});
    if (baseline.type != "none") {
      command.push_back({"shaper.frequency", "auto"});
      command.push_back({"shaper.damping", "auto"});
      command.push_back({"shaper.space", baseline.space});
    }
    return command;
  };
  const auto figuresJson = [&](const CommandFigures& figures) {
    ordered_json item;
    item["motion_time"] = numberOrNull(figures.motion_time);
    item["residual"] = ordered_json::array();
    for (const double r : figures.residual) {
      item["residual"].push_back(numberOrNull(r));
    }
    item["max_torque"] = figures.peak_torque;
    item["max_tip_deflection"] = figures.peak_deflection;
    item["max_error_to_path"] = ordered_json::array();
    for (const double e : figures.error_to_path) {
      item["max_error_to_path"].push_back(numberOrNull(e));
    }
    item["complete"] = figures.complete;
    return item;
  };
  ordered_json commands = ordered_json::object();
  for (const Baseline& baseline : baselines) {
    commands[baseline.name] =
        figuresJson(s.figuresOf(commandOf(baseline), s.band_factors, nominal));
  }
  report["baseline"] = commands[s.joint_space ? "zvdd_joint" : "zvdd_path"];
  report["baseline"]["command"] = s.joint_space ? "zvdd_joint" : "zvdd_path";
  report["commands"] = commands;
  report["commands"]["optimized"] = figuresJson(optimum);

  // Each command's residual across a wider band, for the figure.
  std::vector<double> ratios;
  std::vector<double> factors;
  for (int p = 0; p < kReportBandPoints; ++p) {
    const double ratio = 1.0 + kReportBandHalfWidth * (2.0 * p / (kReportBandPoints - 1) - 1.0);
    ratios.push_back(ratio);
    factors.push_back(p == kReportBandPoints / 2 ? 1.0 : s.factorFor(ratio));
  }
  ordered_json wide;
  wide["frequency_ratios"] = ratios;
  wide["stiffness_factors"] = factors;
  wide["residual"] = ordered_json::object();
  const std::size_t middle = kReportBandPoints / 2;
  wide["residual"]["optimized"] = s.figuresOf(s.candidateOverrides(x), factors, middle).residual;
  for (const Baseline& baseline : baselines) {
    if (baseline.type == "none" || baseline.space == (s.joint_space ? "joint" : "path")) {
      wide["residual"][baseline.name] = s.figuresOf(commandOf(baseline), factors, middle).residual;
    }
  }
  report["band_residual"] = wide;
  report["solver"] = ordered_json::parse(solver);
  return report.dump(2) + "\n";
}

}  // namespace flexarm::optimize
