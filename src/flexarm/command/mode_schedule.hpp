#pragma once
// Closed-loop modes of an arm along a command, tabulated in time: what a shaper whose frequency
// follows the configuration (`shaper.frequency: auto`) is designed from.

#include <string>
#include <vector>

#include "flexarm/control/command.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// One closed-loop mode of an arm along a command, tabulated in time. The frequency is
/// interpolated by a natural cubic spline (held beyond the ends), so that the shaper's delays,
/// and with them the shaped command's rates, change smoothly.
struct ModeSchedule {
  std::vector<double> times;         // s, ascending
  std::vector<double> frequency_hz;  // Hz
  std::vector<double> damping_ratio;
  /// Computes the spline's second derivatives; call once the samples are in.
  void prepare();
  [[nodiscard]] double frequencyAt(double t) const;
  [[nodiscard]] double meanDamping() const;
  /// The mean frequency over [begin, end], by the trapezoidal rule on 64 intervals of the spline.
  [[nodiscard]] double meanFrequency(double begin, double end) const;

 private:
  std::vector<double> frequency_curvature_;  // the spline's second derivatives at the samples
};

/// Samples the command every `step` seconds from 0 to its rest time (and at its end), linearising
/// `model` at rest in each configuration under the law's linear feedback (feedbackModes: PD's, a
/// deflection feedback's or an LQR gain's alike); returns the schedule of each link mode numbered
/// in `modes` (1 the lowest closed-loop mode dominated by the links' bending, isLinkMode: the joint
/// modes, the arm swinging against its controller, are not counted). `at_start`, when given, is the
/// analysis of the command's first configuration already made (the run's start analysis), used
/// instead of a new one. Throws flexarm::InputError (with `key` as prefix) if a configuration has
/// fewer link modes.
std::vector<ModeSchedule> modesAlongCommand(const Model& model, const Command& command,
                                            const JointFeedback& feedback, double step,
                                            const std::vector<int>& modes, const std::string& key,
                                            const ModalAnalysis* at_start = nullptr);

}  // namespace flexarm
