#include "flexarm/control/digital_controller.hpp"

#include <cmath>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"

namespace flexarm {

DigitalController::DigitalController(const Model& model, double sample_rate,
                                     const std::vector<std::string>& measurements,
                                     MeasurementErrors errors, const Command* command,
                                     const std::string& key)
    : Controller(model, command),
      names_(measurements),
      sensors_(model, measurements, key),
      context_(model),
      errors_(std::move(errors)),
      generator_(errors_.seed),
      q_(Eigen::VectorXd::Zero(model.coordinateCount())),
      v_(Eigen::VectorXd::Zero(model.coordinateCount())),
      held_(Eigen::VectorXd::Zero(model.linkCount())),
      measured_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(measurements.size()))) {
  if (!(sample_rate > 0.0) || !std::isfinite(sample_rate)) {
    throw InputError(
        "sample_rate: expected a positive rate in Hz (a digital controller samples), "
        "got " +
        formatSignificant(sample_rate));
  }
  const auto check = [&](const std::vector<double>& values, const char* what) {
    if (!values.empty() && values.size() != measurements.size()) {
      throw InputError(std::string(what) + ": expected one value per measurement (" +
                       std::to_string(measurements.size()) + "), got " +
                       std::to_string(values.size()));
    }
    for (const double value : values) {
      if (!(value >= 0.0) || !std::isfinite(value)) {
        throw InputError(std::string(what) + ": expected non-negative values, got " +
                         formatSignificant(value));
      }
    }
  };
  check(errors_.noise, "noise");
  check(errors_.quantization, "quantization");
  setSampleRate(sample_rate);
}

void DigitalController::computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       Eigen::Ref<Eigen::VectorXd> torques) {
  // The sensors read the arm as it is at the sample, under the torques held since the last one
  // (an accelerometer sees their effect).
  q_ = q;
  v_ = v;
  held_ = appliedTorques();
  context_.set(t, q_, v_, held_);
  sensors_.evaluate(context_, measured_.data());
  for (Eigen::Index k = 0; k < measured_.size(); ++k) {
    const auto index = static_cast<std::size_t>(k);
    if (!errors_.noise.empty() && errors_.noise[index] > 0.0) {
      measured_(k) += errors_.noise[index] * gaussian_(generator_);
    }
    if (!errors_.quantization.empty() && errors_.quantization[index] > 0.0) {
      measured_(k) =
          errors_.quantization[index] * std::round(measured_(k) / errors_.quantization[index]);
    }
  }
  step(t, measured_, torques);
}

}  // namespace flexarm
