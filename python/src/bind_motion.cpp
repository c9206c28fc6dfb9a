// Bindings of the motion concerns: command shapers (designs, residual vibration, sensitivity,
// insensitivity, shaping of samples), task-space trajectories and rigid-arm kinematics.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"
#include "flexarm/shaping/shape_samples.hpp"
#include "flexarm/shaping/shaper.hpp"
#include "flexarm/trajectory/kinematics.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"
#include "flexarm/trajectory/spec.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

using shaping::Shaper;
using trajectory::Trajectory;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The scalar function f applied to every element of `values` (a number or an array of any
/// shape): a float back for a number, an array of the same shape otherwise.
template <typename Function>
py::object elementwise(const DoubleArray& values, Function f) {
  if (values.ndim() == 0) {
    return py::float_(f(*values.data()));
  }
  DoubleArray result(std::vector<py::ssize_t>(values.shape(), values.shape() + values.ndim()));
  const double* in = values.data();
  double* out = result.mutable_data();
  for (py::ssize_t k = 0; k < values.size(); ++k) {
    out[k] = f(in[k]);
  }
  return result;
}

Eigen::Vector2d point(const py::handle& value, const std::string& key) {
  try {
    const auto coordinates = value.cast<std::vector<double>>();
    if (coordinates.size() == 2) {
      return {coordinates[0], coordinates[1]};
    }
  } catch (const py::cast_error&) {
  }
  throw InputError(key + ": expected a point [x, y] in m");
}

double number(const py::dict& segment, const char* name, const std::string& key) {
  try {
    return segment[name].cast<double>();
  } catch (const py::cast_error&) {
    throw InputError(key + "." + name + ": expected a number");
  }
}

/// A SegmentSpec from a dict spelled as the scenario file spells a segment.
trajectory::SegmentSpec segmentFromDict(const py::dict& segment, const std::string& key) {
  static const std::set<std::string> allowed = {"type",           "to",
                                                "center",         "sweep_deg",
                                                "sweep",          "degree",
                                                "control_points", "duration",
                                                "timing",         "acceleration_fraction"};
  for (const auto& item : segment) {
    const auto name = py::str(item.first).cast<std::string>();
    if (!allowed.contains(name)) {
      throw InputError(key + "." + name + ": unknown key");
    }
  }
  trajectory::SegmentSpec spec;
  if (!segment.contains("type")) {
    throw InputError(key + ".type: expected line, arc or bspline");
  }
  spec.type = parseName(trajectory::kSegmentTypeNames, py::str(segment["type"]).cast<std::string>(),
                        key + ".type");
  if (!segment.contains("duration")) {
    throw InputError(key + ".duration: expected a duration in s");
  }
  spec.duration = number(segment, "duration", key);
  if (segment.contains("timing")) {
    spec.timing = parseName(trajectory::kTimingLawNames,
                            py::str(segment["timing"]).cast<std::string>(), key + ".timing");
  }
  if (segment.contains("acceleration_fraction")) {
    spec.acceleration_fraction = number(segment, "acceleration_fraction", key);
  }
  switch (spec.type) {
    case trajectory::SegmentType::kLine:
      if (!segment.contains("to")) {
        throw InputError(key + ".to: expected the end point [x, y]");
      }
      spec.to = point(segment["to"], key + ".to");
      break;
    case trajectory::SegmentType::kArc:
      if (!segment.contains("center")) {
        throw InputError(key + ".center: expected the centre [x, y]");
      }
      spec.center = point(segment["center"], key + ".center");
      if (segment.contains("sweep_deg")) {
        spec.sweep_deg = number(segment, "sweep_deg", key);
      } else if (segment.contains("sweep")) {
        spec.sweep_deg = number(segment, "sweep", key) * 180.0 / std::numbers::pi;
      } else {
        throw InputError(key + ".sweep_deg: expected the swept angle in degrees");
      }
      break;
    case trajectory::SegmentType::kBspline: {
      if (segment.contains("degree")) {
        spec.degree = segment["degree"].cast<int>();
      }
      if (!segment.contains("control_points")) {
        throw InputError(key + ".control_points: expected a list of points [x, y]");
      }
      std::size_t k = 0;
      for (const auto& p : segment["control_points"]) {
        spec.control_points.push_back(
            point(p, key + ".control_points[" + std::to_string(k++) + "]"));
      }
      break;
    }
    case trajectory::SegmentType::kJoint:
    case trajectory::SegmentType::kSpinUp:
      // Joint-space motions are commands of the hub angles, not tip paths.
      throw InputError(key +
                       ".type: expected line, arc or bspline (joint-space moves are "
                       "flexarm.JointMoves)");
  }
  return spec;
}

Trajectory makeTrajectory(const Eigen::Vector2d& start, const py::list& segments,
                          const std::string& elbow) {
  trajectory::TrajectorySpec spec;
  spec.start = start;
  spec.elbow = parseName(trajectory::kElbowNames, elbow, "trajectory.elbow");
  std::size_t k = 0;
  for (const auto& item : segments) {
    const std::string key = "trajectory.segments[" + std::to_string(k++) + "]";
    if (!py::isinstance<py::dict>(item)) {
      throw InputError(key + ": expected a dict with the segment's keys");
    }
    spec.segments.push_back(segmentFromDict(item.cast<py::dict>(), key));
  }
  return Trajectory(spec, "trajectory");
}

std::vector<double> timesOf(const DoubleArray& t) {
  return {t.data(), t.data() + t.size()};
}

py::dict evaluateTrajectory(const Trajectory& trajectory, const DoubleArray& t) {
  const std::vector<double> times = timesOf(t);
  const auto rows = static_cast<py::ssize_t>(times.size());
  DoubleArray position({rows, py::ssize_t{2}}), velocity({rows, py::ssize_t{2}}),
      acceleration({rows, py::ssize_t{2}});
  py::array_t<long> segment(rows);
  py::array_t<bool> holding(rows);
  auto p = position.mutable_unchecked<2>();
  auto v = velocity.mutable_unchecked<2>();
  auto a = acceleration.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < rows; ++k) {
    const trajectory::TipSample sample = trajectory.at(times[static_cast<std::size_t>(k)]);
    for (int c = 0; c < 2; ++c) {
      p(k, c) = sample.position(c);
      v(k, c) = sample.velocity(c);
      a(k, c) = sample.acceleration(c);
    }
    segment.mutable_at(k) = static_cast<long>(sample.segment);
    holding.mutable_at(k) = sample.holding;
  }
  py::dict result;
  if (t.ndim() == 0) {
    result["position"] = position[py::int_(0)];
    result["velocity"] = velocity[py::int_(0)];
    result["acceleration"] = acceleration[py::int_(0)];
    result["segment"] = segment.at(0);
    result["holding"] = holding.at(0);
  } else {
    result["position"] = position;
    result["velocity"] = velocity;
    result["acceleration"] = acceleration;
    result["segment"] = segment;
    result["holding"] = holding;
  }
  return result;
}

py::dict evaluatePathInverseKinematics(const trajectory::PathInverseKinematics& reference,
                                       const DoubleArray& t) {
  const std::vector<double> times = timesOf(t);
  const auto rows = static_cast<Eigen::Index>(times.size());
  const auto joints = static_cast<Eigen::Index>(reference.jointCount());
  Eigen::MatrixXd theta(rows, joints), rate(rows, joints), acceleration(rows, joints);
  Eigen::VectorXd th(joints), th_rate(joints), th_acceleration(joints);
  for (Eigen::Index k = 0; k < rows; ++k) {
    reference.evaluate(times[static_cast<std::size_t>(k)], th, th_rate, th_acceleration);
    theta.row(k) = th.transpose();
    rate.row(k) = th_rate.transpose();
    acceleration.row(k) = th_acceleration.transpose();
  }
  py::dict result;
  if (t.ndim() == 0) {
    result["theta"] = Eigen::VectorXd(theta.row(0).transpose());
    result["theta_rate"] = Eigen::VectorXd(rate.row(0).transpose());
    result["theta_acceleration"] = Eigen::VectorXd(acceleration.row(0).transpose());
  } else {
    result["theta"] = theta;
    result["theta_rate"] = rate;
    result["theta_acceleration"] = acceleration;
  }
  return result;
}

Shaper sequenceFrom(const std::vector<double>& amplitudes, const std::vector<double>& times) {
  Shaper sequence{amplitudes, times};
  shaping::validate(sequence);
  return sequence;
}

}  // namespace

void bindMotion(py::module_& m) {
  // ---- Shaping -------------------------------------------------------------------------------
  py::class_<Shaper>(m, "Shaper",
                     "An input shaper: impulses of `amplitudes` at `times` [s, from 0]. "
                     "Shaping a command r(t) gives sum_i A_i r(t - t_i).")
      .def(py::init(&sequenceFrom), py::arg("amplitudes"), py::arg("times"))
      .def_property_readonly("amplitudes",
                             [](const Shaper& s) {
                               return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                                   s.amplitudes.data(), static_cast<Eigen::Index>(s.size())));
                             })
      .def_property_readonly("times",
                             [](const Shaper& s) {
                               return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                                   s.times.data(), static_cast<Eigen::Index>(s.size())));
                             })
      .def_property_readonly("length", &Shaper::length,
                             "time of the last impulse, s: how much longer a shaped command lasts")
      .def_property_readonly("delay", &Shaper::centroid,
                             "amplitude-weighted mean time, s: the delay added to a slow command")
      .def_property_readonly("amplitude_sum", &Shaper::amplitudeSum)
      .def("__len__", &Shaper::size)
      .def("time_scaled", &Shaper::timeScaled, py::arg("factor"))
      .def("normalised", &Shaper::normalised)
      .def("__repr__", [](const Shaper& s) {
        std::string text = "flexarm.Shaper(" + std::to_string(s.size()) + " impulses, length " +
                           std::to_string(s.length()) + " s)";
        return text;
      });

  m.def(
      "design_shaper",
      [](const std::string& type, double frequency_hz, double damping_ratio, double tolerance,
         double band_low, double band_high) {
        shaping::ShaperSpec spec;
        spec.type = shaping::canonicalShaperType(type);
        spec.frequency_hz = frequency_hz;
        spec.damping_ratio = damping_ratio;
        spec.tolerance = tolerance;
        spec.band_low = band_low;
        spec.band_high = band_high;
        return shaping::designShaper(spec);
      },
      py::arg("type"), py::arg("frequency_hz"), py::arg("damping_ratio") = 0.0, py::kw_only(),
      py::arg("tolerance") = 0.05, py::arg("band_low") = 0.8, py::arg("band_high") = 1.2,
      "Designs a shaper for a mode of frequency_hz [Hz] and damping_ratio: type zv, zvd, zvdd, "
      "zvddd, zvd<k>, mzv, ei, ei2, ei3 (tolerance: their vibration tolerance) or si (keeps V <= "
      "tolerance for frequency ratios in [band_low, band_high]). Raises flexarm.InputError on a "
      "bad type or value.");
  m.def("shaper_types", &shaping::knownShaperTypes, "The type names design_shaper accepts.");
  m.def(
      "design_multi_mode",
      [](const std::string& type, const std::vector<double>& frequencies,
         const std::vector<double>& damping, double tolerance) {
        return shaping::designMultiMode(shaping::canonicalShaperType(type), frequencies, damping,
                                        tolerance);
      },
      py::arg("type"), py::arg("frequencies_hz"), py::arg("damping_ratios"),
      py::arg("tolerance") = 0.05, "The convolution of one design per mode.");
  m.def("convolve", &shaping::convolve, py::arg("first"), py::arg("second"),
        "The shaper whose impulses are every product of the two (suppresses both's modes).");
  m.def(
      "residual_vibration",
      [](const Shaper& shaper, const DoubleArray& frequency_hz, double damping_ratio) {
        return elementwise(frequency_hz, [&](double f) {
          return shaping::residualVibration(shaper, kTwoPi * f, damping_ratio);
        });
      },
      py::arg("shaper"), py::arg("frequency_hz"), py::arg("damping_ratio") = 0.0,
      "V of paper eq. 13: the residual vibration left in a mode of frequency_hz [Hz] (a number "
      "or an array) and damping_ratio, relative to an unshaped step; 0 means none is left.");
  m.def(
      "sensitivity_curve",
      [](const Shaper& shaper, double design_frequency_hz, double damping_ratio, double ratio_low,
         double ratio_high, std::size_t points) {
        if (points < 2) {
          throw py::value_error("points: expected at least 2");
        }
        const auto curve = shaping::sensitivityCurve(shaper, kTwoPi * design_frequency_hz,
                                                     damping_ratio, ratio_low, ratio_high, points);
        Eigen::VectorXd ratio(static_cast<Eigen::Index>(curve.size()));
        Eigen::VectorXd vibration(ratio.size());
        for (std::size_t k = 0; k < curve.size(); ++k) {
          ratio(static_cast<Eigen::Index>(k)) = curve[k].frequency_ratio;
          vibration(static_cast<Eigen::Index>(k)) = curve[k].residual_vibration;
        }
        return py::make_tuple(ratio, vibration);
      },
      py::arg("shaper"), py::arg("design_frequency_hz"), py::arg("damping_ratio") = 0.0,
      py::kw_only(), py::arg("ratio_low") = 0.0, py::arg("ratio_high") = 2.0,
      py::arg("points") = 401,
      "(ratios, V): the residual vibration at `points` frequency ratios w / w_design from "
      "ratio_low to ratio_high, damping held at damping_ratio.");
  m.def(
      "insensitivity_band",
      [](const Shaper& shaper, double design_frequency_hz, double damping_ratio, double tolerance,
         double max_ratio) {
        const shaping::InsensitivityBand band = shaping::insensitivityBand(
            shaper, kTwoPi * design_frequency_hz, damping_ratio, tolerance, max_ratio);
        return py::make_tuple(band.low_ratio, band.high_ratio);
      },
      py::arg("shaper"), py::arg("design_frequency_hz"), py::arg("damping_ratio") = 0.0,
      py::kw_only(), py::arg("tolerance") = 0.05, py::arg("max_ratio") = 4.0,
      "(low, high): the band of frequency ratio around 1 where V <= tolerance; its width is the "
      "shaper's insensitivity.");
  m.def(
      "shape_samples",
      [](const std::vector<double>& samples, double dt, const Shaper& shaper, bool extend) {
        return shaping::shapeSamples(samples, dt, shaper, extend);
      },
      py::arg("samples"), py::arg("dt"), py::arg("shaper"), py::arg("extend") = true,
      "Shapes a signal sampled every dt [s] (linear interpolation between samples); with extend "
      "the result is longer by ceil(length / dt) samples so every delayed copy completes.");

  // ---- Trajectories --------------------------------------------------------------------------
  py::class_<Trajectory>(m, "Trajectory",
                         "A task-space tip trajectory: a start point and segments (dicts spelled "
                         "as in a scenario file), each travelled rest to rest; afterwards the "
                         "command holds its end point.")
      .def(py::init(&makeTrajectory), py::arg("start"), py::arg("segments"),
           py::arg("elbow") = "up",
           "start [x, y] m; segments, e.g. [{'type': 'arc', 'center': [0.75, 0], 'sweep_deg': "
           "180, 'duration': 2, 'timing': 'bang_bang'}, {'type': 'line', 'to': [0.9, 0], "
           "'duration': 1}, {'type': 'bspline', 'degree': 3, 'control_points': [...], "
           "'duration': 3}]. Raises flexarm.InputError naming the bad key.")
      .def("evaluate", &evaluateTrajectory, py::arg("t"),
           "The tip at time(s) t [s]: a dict with position, velocity, acceleration ((len(t), 2) "
           "arrays, or (2,) for a number), segment and holding.")
      .def_property_readonly("duration", &Trajectory::duration, "end of the last segment, s")
      .def_property_readonly("segment_count", &Trajectory::segmentCount)
      .def_property_readonly("segment_times", &Trajectory::segmentTimes)
      .def_property_readonly("breakpoints", &Trajectory::breakpoints)
      .def_property_readonly("start", &Trajectory::start)
      .def_property_readonly("end", &Trajectory::end)
      .def(
          "segment_length",
          [](const Trajectory& t, std::size_t k) { return trajectory::pathLength(t.path(k)); },
          py::arg("index"), "arc length of segment `index`, m");

  py::class_<trajectory::RigidArm>(
      m, "RigidArm", "Kinematics of the rigid planar arm with straight links of the given lengths.")
      .def(py::init<std::vector<double>>(), py::arg("link_lengths"))
      .def_property_readonly("reach", &trajectory::RigidArm::reach)
      .def_property_readonly("link_lengths", &trajectory::RigidArm::linkLengths)
      .def(
          "tip_position",
          [](const trajectory::RigidArm& arm, const Eigen::VectorXd& theta) {
            return Eigen::Vector2d(arm.tipPosition(theta));
          },
          py::arg("theta"), "Forward kinematics p(theta), m.")
      .def(
          "joint_positions",
          [](const trajectory::RigidArm& arm, const Eigen::VectorXd& theta) {
            Eigen::Matrix2Xd points(2, static_cast<Eigen::Index>(arm.linkCount() + 1));
            arm.jointPositions(theta, points);
            return Eigen::MatrixXd(points.transpose());
          },
          py::arg("theta"), "Base, joints and tip: an array (N + 1, 2), m.")
      .def(
          "jacobian",
          [](const trajectory::RigidArm& arm, const Eigen::VectorXd& theta) {
            return Eigen::MatrixXd(arm.jacobian(theta));
          },
          py::arg("theta"), "d p / d theta, 2 x N.")
      .def(
          "inverse",
          [](const trajectory::RigidArm& arm, const Eigen::Vector2d& tip,
             const std::string& elbow) {
            Eigen::VectorXd theta =
                Eigen::VectorXd::Zero(static_cast<Eigen::Index>(arm.linkCount()));
            if (!arm.initialConfiguration(tip, parseName(trajectory::kElbowNames, elbow, "elbow"),
                                          theta)) {
              throw py::value_error("tip (" + std::to_string(tip.x()) + ", " +
                                    std::to_string(tip.y()) + ") m is out of reach");
            }
            return theta;
          },
          py::arg("tip"), py::arg("elbow") = "up",
          "Inverse kinematics: hub angles [rad] putting the tip at `tip` on the elbow branch "
          "(closed form for two links). Raises ValueError if out of reach.");

  py::class_<trajectory::PathInverseKinematics>(
      m, "PathInverseKinematics",
      "The hub-angle command theta_ref(t) making the rigid arm's tip follow a trajectory (the "
      "rigid arm's inverse kinematics of the path, continuous in time).")
      .def(py::init([](const Trajectory& trajectory, const std::vector<double>& link_lengths) {
             return std::make_unique<trajectory::PathInverseKinematics>(
                 trajectory, trajectory::RigidArm(link_lengths));
           }),
           py::arg("trajectory"), py::arg("link_lengths"),
           "Raises flexarm.InputError if the trajectory leaves the workspace or passes too close "
           "to a singular configuration.")
      .def("evaluate", &evaluatePathInverseKinematics, py::arg("t"),
           "theta, theta_rate, theta_acceleration at time(s) t: (len(t), N) arrays.")
      .def_property_readonly("initial_configuration",
                             &trajectory::PathInverseKinematics::initialConfiguration)
      .def_property_readonly("final_configuration",
                             &trajectory::PathInverseKinematics::finalConfiguration)
      .def_property_readonly("smallest_singularity_measure",
                             &trajectory::PathInverseKinematics::smallestSingularityMeasure);
}

}  // namespace flexarm::python
