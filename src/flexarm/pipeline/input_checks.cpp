#include "flexarm/pipeline/input_checks.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "flexarm/control/controller.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/plan.hpp"

namespace flexarm {
namespace {

// A shaper frequency (Hz) given for link mode `mode` (shaper.modes: 1 the lowest closed-loop mode
// dominated by the links' bending) against that mode at the start: nothing when it is within the
// factor.
void checkShaperFrequency(double frequency, int mode, const std::string& key,
                          const ModalAnalysis& modes, std::vector<std::string>& warnings) {
  const std::vector<std::size_t> link_modes = modes.linkModes();
  if (mode < 1 || static_cast<std::size_t>(mode) > link_modes.size() || frequency <= 0.0) {
    return;
  }
  const std::size_t shaped_index = link_modes[static_cast<std::size_t>(mode - 1)];
  const double shaped = modes.modes[shaped_index].frequency_hz;
  const double ratio = frequency > shaped ? frequency / shaped : shaped / frequency;
  if (ratio <= kShaperMismatchFactor) {
    return;
  }
  std::ostringstream text;
  text << std::setprecision(4) << key << ": " << frequency << " Hz is " << ratio << " times "
       << (frequency > shaped ? "above" : "below") << " the closed-loop mode it shapes (link mode "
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
      const Mode& other = modes.modes[k];
      if (k == shaped_index || std::abs(frequency / other.frequency_hz - 1.0) >= 0.1) {
        continue;
      }
      text << "; it is near the closed-loop mode at " << other.frequency_hz << " Hz";
      const auto position = std::find(link_modes.begin(), link_modes.end(), k);
      if (position != link_modes.end()) {
        text << " (link mode " << position - link_modes.begin() + 1
             << "): to shape that mode, list it in shaper.modes";
      } else {
        text << ", a joint mode (" << std::setprecision(2) << 100.0 * other.elastic_energy_fraction
             << " % of its energy in the links' bending: the arm swinging against its "
                "controller), which shaper.modes does not count: to shape it, give its frequency "
                "and damping";
      }
      break;
    }
  }
  warnings.push_back(text.str());
}

// The shaped link modes and the modes below the controller's bandwidth (the highest joint mode's
// frequency, when the loop has joint modes), with the scenario's modes against every flexible link
// given kConvergenceExtraModes more (the same family, the same law, the start analysed again):
// the worst relative move, reported when it passes metrics.convergence_tolerance. A Rayleigh-Ritz
// basis only lowers the held frequencies as it grows, and the closed-loop ones follow them
// (docs/model.md, "Convergence of the assumed modes"). Not for an LQR law (below).
void checkConvergence(const Scenario& scenario, const StartAnalysis& start,
                      std::vector<std::string>& warnings) {
  ArmParameters refined = scenario.arm;
  bool grown = false;
  for (LinkParameters& link : refined.links) {
    if (link.modes > 0 && link.modes < kMaxModesPerLink) {
      link.modes = std::min(link.modes + kConvergenceExtraModes, kMaxModesPerLink);
      grown = true;
    }
  }
  // An LQR gain is designed on the scenario's own modes: more modes would make another controller,
  // and its convergence is that design's question, not the arm's.
  if (!grown || !scenario.control || scenario.control->law == ControlLaw::kLqr) {
    return;
  }
  const ModalAnalysis& coarse = start.modes;
  const ShaperSettings& shaper = scenario.shaper;
  const bool shaped = shaper.active() && shaper.space == ShaperSpace::kJoint;
  double bandwidth = 0.0;
  for (const Mode& mode : coarse.modes) {
    if (!isLinkMode(mode)) {
      bandwidth = std::max(bandwidth, mode.frequency_hz);
    }
  }
  if (!shaped && bandwidth == 0.0) {
    return;  // nothing shaped, and every mode the links': nothing the result hangs on
  }
  // Which modes matter: (position in the coarse list, position in the refined list, what it is).
  struct Checked {
    std::size_t coarse, fine;
    std::string what;
  };
  const Model model = Model::build(refined);
  Workspace workspace(model);
  const ModalAnalysis fine =
      feedbackModes(model, workspace, start.hub_angles,
                    linearFeedback(model, *scenario.control, start.hub_angles));
  std::vector<Checked> checked;
  if (shaped) {
    const std::vector<std::size_t> coarse_links = coarse.linkModes();
    const std::vector<std::size_t> fine_links = fine.linkModes();
    for (const int number : shaper.modes) {
      const auto k = static_cast<std::size_t>(number - 1);
      if (number >= 1 && k < coarse_links.size() && k < fine_links.size()) {
        checked.push_back(
            {coarse_links[k], fine_links[k], "the shaped link mode " + std::to_string(number)});
      }
    }
  }
  for (std::size_t k = 0; k < coarse.modes.size() && k < fine.modes.size(); ++k) {
    if (coarse.modes[k].frequency_hz <= bandwidth) {
      checked.push_back({k, k,
                         "the closed-loop mode " + std::to_string(k + 1) +
                             ", below the controller's bandwidth,"});
    }
  }
  const Checked* worst = nullptr;
  double worst_error = scenario.metrics.convergence_tolerance;
  for (const Checked& entry : checked) {
    const double error = std::abs(
        coarse.modes[entry.coarse].frequency_hz / fine.modes[entry.fine].frequency_hz - 1.0);
    if (error > worst_error) {
      worst_error = error;
      worst = &entry;
    }
  }
  if (worst == nullptr) {
    return;
  }
  std::ostringstream text;
  text << std::setprecision(4) << "arm.links[i].modes: " << worst->what << " is at "
       << coarse.modes[worst->coarse].frequency_hz << " Hz at the start with the scenario's modes "
       << "and at " << fine.modes[worst->fine].frequency_hz << " Hz with " << kConvergenceExtraModes
       << " more per link, " << std::setprecision(2) << 100.0 * worst_error
       << " % apart: not converged to " << std::setprecision(3)
       << 100.0 * scenario.metrics.convergence_tolerance
       << " % (metrics.convergence_tolerance); give more modes per link or clamped-mass modes "
          "(`flexarm modes --convergence` shows how many)";
  warnings.push_back(text.str());
}

}  // namespace

std::string likelierCause(const std::vector<std::string>& implausible_inputs) {
  if (implausible_inputs.empty()) {
    return {};
  }
  return "; but " + implausible_inputs.front() +
         " is outside what real arms have (warned above), the likelier cause";
}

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
  // An `auto` shaper takes the link modes at the start (isLinkMode). It says so when the choice is
  // not clear-cut: the mode it picks has little more than half its energy in the bending, or a
  // mode of the other kind with a fair share of it lies within 15 % in frequency (the two then
  // mix along the path, and which one rings depends on the move).
  if (shaper.active() && !shaper.frequenciesGiven() && shaper.space == ShaperSpace::kJoint) {
    const std::vector<std::size_t> link_modes = modes.linkModes();
    for (const int number : shaper.modes) {
      if (number < 1 || static_cast<std::size_t>(number) > link_modes.size()) {
        continue;
      }
      const std::size_t picked_index = link_modes[static_cast<std::size_t>(number - 1)];
      const Mode& picked = modes.modes[picked_index];
      const Mode* rival = nullptr;
      for (std::size_t k = 0; k < modes.modes.size(); ++k) {
        const Mode& other = modes.modes[k];
        if (k != picked_index && !isLinkMode(other) &&
            other.elastic_energy_fraction >= kAmbiguousRivalEnergyFraction &&
            std::abs(other.frequency_hz / picked.frequency_hz - 1.0) <= kAmbiguousFrequencyBand) {
          rival = &other;
          break;
        }
      }
      if (picked.elastic_energy_fraction >= kClearLinkModeEnergyFraction && rival == nullptr) {
        continue;
      }
      std::ostringstream text;
      text << std::setprecision(3) << "shaper.frequency: auto shapes link mode " << number << " ("
           << picked.frequency_hz << " Hz at the start, " << 100.0 * picked.elastic_energy_fraction
           << " % of its energy in the links' bending)";
      if (rival != nullptr) {
        text << ", but the closed-loop mode at " << rival->frequency_hz << " Hz ("
             << 100.0 * rival->elastic_energy_fraction
             << " % in the bending) is as near and as mixed";
      } else {
        text << ", a mode that is nearly as much the joints' as the links'";
      }
      text << ": check `flexarm modes` and give shaper.frequency and shaper.damping if another "
              "mode rings";
      warnings.push_back(text.str());
    }
  }
  checkConvergence(scenario, start, warnings);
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
              "lower them or shorten the output step"
           << likelierCause(scenario.implausible_inputs);
      warnings.push_back(text.str());
    }
  }
  return warnings;
}

}  // namespace flexarm
