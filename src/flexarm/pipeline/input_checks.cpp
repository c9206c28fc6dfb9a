#include "flexarm/pipeline/input_checks.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "flexarm/control/controller.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/plan.hpp"

namespace flexarm {
namespace {

// A shaper frequency (Hz) given for closed-loop mode `mode` (1 the lowest) against that mode at the
// start: nothing when it is within the factor.
void checkShaperFrequency(double frequency, int mode, const std::string& key,
                          const ModalAnalysis& modes, std::vector<std::string>& warnings) {
  if (mode < 1 || static_cast<std::size_t>(mode) > modes.modes.size() || frequency <= 0.0) {
    return;
  }
  const double shaped = modes.modes[static_cast<std::size_t>(mode - 1)].frequency_hz;
  const double ratio = frequency > shaped ? frequency / shaped : shaped / frequency;
  if (ratio <= kShaperMismatchFactor) {
    return;
  }
  std::ostringstream text;
  text << std::setprecision(4) << key << ": " << frequency << " Hz is " << ratio << " times "
       << (frequency > shaped ? "above" : "below") << " the closed-loop mode it shapes (mode "
       << mode << ", " << shaped << " Hz at the start)";
  // The commonest slip: an angular frequency where Hz were meant, or the other way round.
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (std::abs(frequency / kTwoPi / shaped - 1.0) < 0.1) {
    text << "; " << frequency << " rad/s is " << frequency / kTwoPi
         << " Hz: if rad/s were meant, give " << frequency / kTwoPi;
  } else if (std::abs(frequency * kTwoPi / shaped - 1.0) < 0.1) {
    text << "; 2 pi times it is the mode's " << shaped << " Hz";
  } else {
    for (std::size_t k = 0; k < modes.modes.size(); ++k) {
      const double other = modes.modes[k].frequency_hz;
      if (static_cast<int>(k) + 1 != mode && std::abs(frequency / other - 1.0) < 0.1) {
        text << "; it is near mode " << k + 1 << " (" << other
             << " Hz): to shape that mode, list it in shaper.modes";
        break;
      }
    }
  }
  warnings.push_back(text.str());
}

}  // namespace

std::vector<std::string> planWarnings(const Scenario& scenario, const Model& model,
                                      const SimulationSettings& settings,
                                      const StartAnalysis& start) {
  std::vector<std::string> warnings;
  if (!start.analysed()) {
    return warnings;
  }
  // The closed-loop modes at the start, as an `auto` shaper's schedule begins with them.
  const ModalAnalysis& modes = start.modes;
  const ShaperSettings& shaper = scenario.shaper;
  if (shaper.active() && shaper.frequenciesGiven() && shaper.space == ShaperSpace::kJoint) {
    if (shaper.frequency_hz) {
      checkShaperFrequency(*shaper.frequency_hz, shaper.modes.front(), "shaper.frequency", modes,
                           warnings);
    } else {
      const std::size_t segments = shaper.segment_frequencies_hz.size();
      for (std::size_t segment = 0; segment < segments; ++segment) {
        const std::vector<double>& per_mode = shaper.segment_frequencies_hz[segment];
        for (std::size_t m = 0; m < per_mode.size() && m < shaper.modes.size(); ++m) {
          std::ostringstream key;
          key << "shaper.frequency";
          if (segments > 1) {
            key << "[" << segment << "]";
          }
          if (per_mode.size() > 1) {
            key << "[" << m << "]";
          }
          if (segments > 1) {
            key << " (segment " << segment + 1 << ")";
          }
          checkShaperFrequency(per_mode[m], shaper.modes[m], key.str(), modes, warnings);
        }
      }
    }
  }
  // A closed-loop mode faster than the rows can resolve and faster than anything the arm has with
  // its joints held: the controller made the loop this stiff (its motion aliases in
  // timeseries.csv), most often a gain or a small hub inertia. The arm's own fast elastic modes
  // are not reported.
  const double nyquist = 0.5 / settings.output_step;
  if (!modes.modes.empty() && modes.modes.back().frequency_hz > nyquist) {
    Workspace workspace(model);
    const Eigen::VectorXd held = clampedFrequencies(model, workspace, scenario.initial.theta);
    const double held_hz = held.size() > 0 ? held.maxCoeff() / (2.0 * std::numbers::pi) : 0.0;
    const double fastest = modes.modes.back().frequency_hz;
    if (fastest > kShaperMismatchFactor * held_hz) {
      std::ostringstream text;
      text << std::setprecision(4) << "control.kp: the closed loop has a mode at " << fastest
           << " Hz, faster than rows every " << settings.output_step
           << " s (simulation.output_step) can show (" << nyquist
           << " Hz): the gains, or a small arm.links[i].hub_inertia, make the loop this stiff; "
              "lower them or shorten the output step";
      warnings.push_back(text.str());
    }
  }
  return warnings;
}

}  // namespace flexarm
