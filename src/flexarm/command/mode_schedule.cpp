#include "flexarm/command/mode_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/workspace.hpp"

namespace flexarm {

void ModeSchedule::prepare() {
  // Natural cubic spline: tridiagonal system for the second derivatives (Thomas algorithm).
  const std::size_t n = times.size();
  frequency_curvature_.assign(n, 0.0);
  if (n < 3) {
    return;
  }
  std::vector<double> diagonal(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double left = times[k] - times[k - 1];
    const double right = times[k + 1] - times[k];
    const double lower = left / 6.0;
    diagonal[k] = (left + right) / 3.0 - lower * upper[k - 1] / diagonal[k - 1];
    upper[k] = right / 6.0;
    rhs[k] = (frequency_hz[k + 1] - frequency_hz[k]) / right -
             (frequency_hz[k] - frequency_hz[k - 1]) / left - lower * rhs[k - 1] / diagonal[k - 1];
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    frequency_curvature_[k] = (rhs[k] - upper[k] * frequency_curvature_[k + 1]) / diagonal[k];
  }
}

double ModeSchedule::frequencyAt(double t) const {
  if (t <= times.front()) {
    return frequency_hz.front();
  }
  if (t >= times.back()) {
    return frequency_hz.back();
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  const auto k = static_cast<std::size_t>(upper - times.begin());
  const double width = times[k] - times[k - 1];
  const double a = (times[k] - t) / width;
  const double b = 1.0 - a;
  const double curvature_left = frequency_curvature_.empty() ? 0.0 : frequency_curvature_[k - 1];
  const double curvature_right = frequency_curvature_.empty() ? 0.0 : frequency_curvature_[k];
  return a * frequency_hz[k - 1] + b * frequency_hz[k] +
         ((a * a * a - a) * curvature_left + (b * b * b - b) * curvature_right) * width * width /
             6.0;
}

double ModeSchedule::meanDamping() const {
  double sum = 0.0;
  for (double zeta : damping_ratio) {
    sum += zeta;
  }
  return sum / static_cast<double>(damping_ratio.size());
}

double ModeSchedule::meanFrequency(double begin, double end) const {
  const int samples = 64;
  double sum = 0.0;
  for (int n = 0; n <= samples; ++n) {
    const double weight = (n == 0 || n == samples) ? 0.5 : 1.0;
    sum += weight * frequencyAt(begin + (end - begin) * n / samples);
  }
  return sum / samples;
}

std::vector<ModeSchedule> modesAlongCommand(const Model& model, const Command& command,
                                            const JointFeedback& feedback, double step,
                                            const std::vector<int>& modes, const std::string& key,
                                            const ModalAnalysis* at_start) {
  std::vector<ModeSchedule> schedules(modes.size());
  Workspace workspace(model);
  const double end = command.restTime();
  const auto samples = static_cast<long>(std::ceil(end / step - 1e-9));
  const auto joints = static_cast<Eigen::Index>(command.jointCount());
  Eigen::VectorXd angles(joints), rates(joints), accelerations(joints);
  for (long k = 0; k <= samples; ++k) {
    const double t = std::min(end, static_cast<double>(k) * step);
    command.evaluate(t, angles, rates, accelerations);
    const ModalAnalysis analysis = k == 0 && at_start != nullptr
                                       ? *at_start
                                       : feedbackModes(model, workspace, angles, feedback);
    const std::vector<std::size_t> link_modes = analysis.linkModes();
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const auto number = static_cast<std::size_t>(modes[m]);
      if (number < 1 || number > link_modes.size()) {
        throw InputError(key + ": auto found " + std::to_string(link_modes.size()) +
                         " closed-loop modes dominated by the links' bending at t = " +
                         std::to_string(t) + " s (of " + std::to_string(analysis.modes.size()) +
                         " oscillatory modes), not a link mode " + std::to_string(number) +
                         "; give the shaper a frequency and damping");
      }
      const Mode& mode = analysis.modes[link_modes[number - 1]];
      schedules[m].times.push_back(t);
      schedules[m].frequency_hz.push_back(mode.frequency_hz);
      schedules[m].damping_ratio.push_back(mode.damping_ratio);
    }
  }
  for (ModeSchedule& schedule : schedules) {
    schedule.prepare();
  }
  return schedules;
}

}  // namespace flexarm
