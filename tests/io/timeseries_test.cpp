// timeseries.csv as the recorder writes it: every row recorded reaches the file once, in order,
// across the blocks the background writer formats, and every number reads back as exactly the
// double recorded (shortest round-trip formatting).
#include "flexarm/io/timeseries.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/dynamics/dynamics.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

std::vector<std::vector<double>> parseRows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    const char* position = line.data();
    const char* end = line.data() + line.size();
    while (position < end) {
      double value = 0.0;
      const auto result = std::from_chars(position, end, value);
      EXPECT_EQ(result.ec, std::errc()) << line;
      row.push_back(value);
      position = result.ptr + 1;  // past the comma
    }
    rows.push_back(row);
  }
  return rows;
}

// A state that changes in every digit from row to row.
void stateAt(long k, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& torques) {
  const double s = static_cast<double>(k);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    q(i) = 1e-3 * std::sin(0.37 * s + static_cast<double>(i)) / (1.0 + static_cast<double>(i));
    v(i) = std::cos(0.11 * s * static_cast<double>(i + 1)) * 3.7;
  }
  q(0) = 0.3 + 1e-4 * s;
  q(3) = -0.9 + std::exp(-1e-3 * s);
  torques(0) = 12.5 * std::sin(s / 7.0);
  torques(1) = -1.0 / (1.0 + s);
}

TEST(TimeseriesRecorder, EveryRowReachesTheFileInOrderWithExactNumbers) {
  const Model model = Model::build(testing::paperArm(2));
  JointController controller(model);
  for (long rows : {1L, 127L, 128L, 129L, 1000L, 3001L}) {
    std::ostringstream out;
    Eigen::VectorXd q(6), v(6), torques(2), tip_deflections(2);
    Workspace workspace(model);
    {
      io::TimeseriesRecorder recorder(model, controller, &out);
      for (long k = 0; k < rows; ++k) {
        stateAt(k, q, v, torques);
        recorder.record(1e-3 * static_cast<double>(k), q, v, torques);
      }
      recorder.finish();
    }
    std::string header;
    const auto parsed = parseRows(out.str(), header);
    EXPECT_EQ(header.rfind("t,theta_1,theta_2,dtheta_1,dtheta_2,", 0), 0U) << header;
    ASSERT_EQ(static_cast<long>(parsed.size()), rows);
    for (long k = 0; k < rows; ++k) {
      stateAt(k, q, v, torques);
      tipDeflections(model, q, tip_deflections);
      const std::vector<double>& row = parsed[static_cast<std::size_t>(k)];
      // t, theta_1..2, dtheta_1..2, tip_deflection_1..2, x, y, torque_1..2, d_1_1..d_2_2.
      ASSERT_EQ(row.size(), 15U);
      EXPECT_EQ(row[0], 1e-3 * static_cast<double>(k));
      EXPECT_EQ(row[1], q(0));
      EXPECT_EQ(row[2], q(3));
      EXPECT_EQ(row[3], v(0));
      EXPECT_EQ(row[4], v(3));
      EXPECT_EQ(row[5], tip_deflections(0));
      EXPECT_EQ(row[6], tip_deflections(1));
      // The tip, computed from the row's own columns on the writer's thread.
      const Eigen::Vector2d tip = tipPosition(model, workspace, q);
      EXPECT_EQ(row[7], tip.x());
      EXPECT_EQ(row[8], tip.y());
      EXPECT_EQ(row[9], torques(0));
      EXPECT_EQ(row[10], torques(1));
      EXPECT_EQ(row[11], q(1));
      EXPECT_EQ(row[12], q(2));
      EXPECT_EQ(row[13], q(4));
      EXPECT_EQ(row[14], q(5));
    }
  }
}

TEST(TimeseriesRecorder, RecordingGoesOnAfterFinishAndNothingIsLostOrRepeated) {
  const Model model = Model::build(testing::paperArm(2));
  JointController controller(model);
  std::ostringstream out;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6),
                  torques = Eigen::VectorXd::Zero(2);
  io::TimeseriesRecorder recorder(model, controller, &out);
  for (int k = 0; k < 300; ++k) {
    recorder.record(static_cast<double>(k), q, v, torques);
    if (k == 10 || k == 200) {
      recorder.finish();
    }
  }
  recorder.finish();
  recorder.finish();
  std::string header;
  const auto parsed = parseRows(out.str(), header);
  ASSERT_EQ(parsed.size(), 300U);
  for (std::size_t k = 0; k < parsed.size(); ++k) {
    EXPECT_EQ(parsed[k][0], static_cast<double>(k));
  }
}

TEST(TimeseriesRecorder, WithoutAStreamOnlyTheFiguresAreGathered) {
  const Model model = Model::build(testing::paperArm(2));
  JointController controller(model);
  io::TimeseriesRecorder recorder(model, controller, nullptr);
  Eigen::VectorXd q(6), v(6), torques(2);
  double largest_torque = 0.0;
  for (long k = 0; k < 500; ++k) {
    stateAt(k, q, v, torques);
    largest_torque = std::max(largest_torque, std::abs(torques(0)));
    recorder.record(1e-3 * static_cast<double>(k), q, v, torques);
  }
  recorder.finish();
  EXPECT_EQ(recorder.figures().max_abs_torque(0), largest_torque);
  EXPECT_EQ(recorder.figures().final_theta(0), q(0));
}

}  // namespace
}  // namespace flexarm
