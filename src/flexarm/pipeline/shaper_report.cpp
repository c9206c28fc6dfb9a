#include "flexarm/pipeline/shaper_report.hpp"

#include <nlohmann/json.hpp>
#include <numbers>

#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm {

shaping::Shaper designModes(const std::vector<shaping::ShaperSpec>& specs) {
  shaping::Shaper sequence = shaping::designShaper(specs.front());
  for (std::size_t k = 1; k < specs.size(); ++k) {
    sequence = shaping::convolve(sequence, shaping::designShaper(specs[k]));
  }
  return sequence;
}

std::string shaperJson(const shaping::Shaper& sequence,
                       const std::vector<shaping::ShaperSpec>& specs) {
  // The band is about the first mode, as the sensitivity curve is.
  const shaping::ShaperSpec& first = specs.front();
  const double omega = 2.0 * std::numbers::pi * first.frequency_hz;
  const shaping::InsensitivityBand band =
      shaping::insensitivityBand(sequence, omega, first.damping_ratio, 0.05);
  nlohmann::ordered_json out;
  out["amplitudes"] = sequence.amplitudes;
  out["times"] = sequence.times;
  out["type"] = first.type;
  out["frequency_hz"] = first.frequency_hz;
  out["damping_ratio"] = first.damping_ratio;
  if (specs.size() > 1) {
    std::vector<double> frequencies;
    std::vector<double> dampings;
    frequencies.reserve(specs.size());
    dampings.reserve(specs.size());
    for (const shaping::ShaperSpec& mode : specs) {
      frequencies.push_back(mode.frequency_hz);
      dampings.push_back(mode.damping_ratio);
    }
    out["frequencies_hz"] = frequencies;
    out["damping_ratios"] = dampings;
  }
  out["length_s"] = sequence.length();
  out["delay_s"] = sequence.centroid();
  out["insensitivity_5pct"] = band.width();
  return out.dump();
}

}  // namespace flexarm
