#pragma once
// A digital controller reads its sensors, not the state: at each sample it gets the outputs it
// names (any row output of the arm, outputs/outputs.hpp: joint angles and rates, root strains and
// moments, the tip's position and acceleration, ...), as a real controller's converters give them
// (Gaussian noise, quantisation), and keeps what state of its own it likes (filters, observers)
// from one sample to the next. The simulator holds its torques between samples (zero-order hold)
// and calls it once per sample.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/outputs/outputs.hpp"

namespace flexarm {

/// What the converters add to the true value y of each measurement: y + N(0, noise^2), rounded to
/// a multiple of the quantisation step (0: none). One entry per measurement (or none at all).
struct MeasurementErrors {
  std::vector<double> noise;         // standard deviations, in the measurement's unit
  std::vector<double> quantization;  // steps
  std::uint64_t seed = 0;            // of the noise's generator (std::mt19937_64)
};

class DigitalController : public Controller {
 public:
  /// A law sampling `measurements` (output names, e.g. "theta_1", "root_strain_1") at
  /// `sample_rate` Hz. Throws InputError naming `key` for a name that is no output of the model's
  /// rows (the command's columns included: a law that follows a command evaluates it itself, its
  /// `command` (which must outlive it) only names what the outputs record as theta_ref), a rate
  /// that is not positive, or errors of the wrong size.
  DigitalController(const Model& model, double sample_rate,
                    const std::vector<std::string>& measurements, MeasurementErrors errors = {},
                    const Command* command = nullptr, const std::string& key = "measurements");

  [[nodiscard]] const std::vector<std::string>& measurements() const { return names_; }
  /// The law may read anything it measured; the simulator never differences it (its torques are
  /// held between samples).
  [[nodiscard]] bool readsDeflections() const override { return true; }

 protected:
  /// The law: the joint torques from the sample's time and its measurements y (in the order of
  /// measurements()), once per sample.
  virtual void step(double t, const Eigen::VectorXd& y, Eigen::Ref<Eigen::VectorXd> torques) = 0;

 private:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) final;

  std::vector<std::string> names_;
  RowLayout sensors_;
  RowContext context_;
  MeasurementErrors errors_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> gaussian_{0.0, 1.0};
  Eigen::VectorXd q_, v_, held_, measured_;  // held_: the torques in effect until this sample
};

}  // namespace flexarm
