#include "flexarm/pipeline/result.hpp"

#include <stdexcept>

namespace flexarm {

Eigen::Index Result::column(std::string_view name) const {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) {
      return static_cast<Eigen::Index>(k);
    }
  }
  return -1;
}

Eigen::VectorXd Result::columnValues(std::string_view name) const {
  const Eigen::Index k = column(name);
  if (k < 0) {
    throw std::out_of_range(std::string(name) + ": not a column of this run");
  }
  return values.col(k);
}

Eigen::VectorXd Result::sensitivity(std::string_view key, std::string_view column_name) const {
  const Eigen::Index k = column(column_name);
  if (k < 0) {
    throw std::out_of_range(std::string(column_name) + ": not a column of this run");
  }
  for (std::size_t p = 0; p < sensitivity_keys.size(); ++p) {
    if (sensitivity_keys[p] == key) {
      return sensitivities[p].col(k);
    }
  }
  throw std::out_of_range(
      std::string(key) + ": no sensitivity to this key was asked of the run (sensitivities=[...])");
}

namespace {

// The columns of q's entries (theta_i, d_i_j) or of their rates (dtheta_i, dd_i_j).
Result::Rows gather(const Result& result, const char* prefix) {
  Result::Rows out(result.rows(), static_cast<Eigen::Index>(result.coordinate_names.size()));
  for (std::size_t k = 0; k < result.coordinate_names.size(); ++k) {
    const std::string& name = result.coordinate_names[k];
    out.col(static_cast<Eigen::Index>(k)) = result.columnValues(prefix + name);
  }
  return out;
}

}  // namespace

Result::Rows Result::q() const {
  return gather(*this, "");
}

Result::Rows Result::v() const {
  return gather(*this, "d");
}

}  // namespace flexarm
