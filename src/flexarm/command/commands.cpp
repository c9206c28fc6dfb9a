#include "flexarm/command/commands.hpp"

#include <algorithm>
#include <cmath>

#include "flexarm/common/error.hpp"

namespace flexarm {

JointCommand::JointCommand(std::vector<double> times, Eigen::MatrixXd angles,
                           const std::string& key)
    : times_(std::move(times)), angles_(std::move(angles)) {
  const auto samples = static_cast<Eigen::Index>(times_.size());
  if (samples < 2 || angles_.rows() != samples || angles_.cols() < 1) {
    throw InputError(key + ": expected at least two samples, one row of hub angles per time");
  }
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = times_[static_cast<std::size_t>(k)];
    if (!std::isfinite(t) || (k > 0 && !(t > times_[static_cast<std::size_t>(k - 1)]))) {
      throw InputError(key + ": expected finite, strictly ascending times in s");
    }
  }
  if (!angles_.allFinite()) {
    throw InputError(key + ": expected finite hub angles in rad");
  }
  // The natural cubic spline of each joint: tridiagonal equations for the second derivatives,
  // zero at both ends, by the Thomas algorithm.
  curvature_ = Eigen::MatrixXd::Zero(samples, angles_.cols());
  if (samples < 3) {
    return;
  }
  std::vector<double> diagonal(static_cast<std::size_t>(samples), 1.0);
  std::vector<double> upper(static_cast<std::size_t>(samples), 0.0);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(samples, angles_.cols());
  for (Eigen::Index k = 1; k + 1 < samples; ++k) {
    const auto s = static_cast<std::size_t>(k);
    const double left = times_[s] - times_[s - 1];
    const double right = times_[s + 1] - times_[s];
    const double lower = left / 6.0;
    diagonal[s] = (left + right) / 3.0 - lower * upper[s - 1] / diagonal[s - 1];
    upper[s] = right / 6.0;
    rhs.row(k) = (angles_.row(k + 1) - angles_.row(k)) / right -
                 (angles_.row(k) - angles_.row(k - 1)) / left -
                 lower * rhs.row(k - 1) / diagonal[s - 1];
  }
  for (Eigen::Index k = samples - 2; k >= 1; --k) {
    const auto s = static_cast<std::size_t>(k);
    curvature_.row(k) = (rhs.row(k) - upper[s] * curvature_.row(k + 1)) / diagonal[s];
  }
}

void JointCommand::evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles,
                            Eigen::Ref<Eigen::VectorXd> rates,
                            Eigen::Ref<Eigen::VectorXd> accelerations) const {
  if (!(t > times_.front()) || t >= times_.back()) {
    angles = t >= times_.back() ? angles_.row(angles_.rows() - 1).transpose()
                                : angles_.row(0).transpose();
    rates.setZero();
    accelerations.setZero();
    return;
  }
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<Eigen::Index>(upper - times_.begin());
  const double width =
      times_[static_cast<std::size_t>(k)] - times_[static_cast<std::size_t>(k - 1)];
  const double a = (times_[static_cast<std::size_t>(k)] - t) / width;
  const double b = 1.0 - a;
  for (Eigen::Index j = 0; j < angles_.cols(); ++j) {
    const double left = angles_(k - 1, j);
    const double right = angles_(k, j);
    const double c_left = curvature_(k - 1, j);
    const double c_right = curvature_(k, j);
    angles(j) = a * left + b * right +
                ((a * a * a - a) * c_left + (b * b * b - b) * c_right) * width * width / 6.0;
    rates(j) = (right - left) / width +
               ((1.0 - 3.0 * a * a) * c_left + (3.0 * b * b - 1.0) * c_right) * width / 6.0;
    accelerations(j) = a * c_left + b * c_right;
  }
}

std::vector<double> JointCommand::discontinuities() const {
  return {times_.front(), times_.back()};
}

}  // namespace flexarm
