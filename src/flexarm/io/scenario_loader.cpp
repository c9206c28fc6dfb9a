#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string_view>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/io/yaml_reader.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm {
namespace {

using io::YamlReader;

std::string indexed(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

LinkParameters readLink(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  reader.allowOnly(node, key,
                   {"length", "mass_per_length", "flexural_rigidity", "density", "youngs_modulus",
                    "section", "modes", "hub_inertia", "modal_damping", "tip_mass", "mode_shapes",
                    "thickness", "stations"});
  LinkParameters link;
  link.length = reader.positive(node["length"], key + ".length");
  link.modes = reader.integer(node["modes"], key + ".modes", 0, kMaxModesPerLink);
  const bool direct = node["mass_per_length"] || node["flexural_rigidity"];
  const bool material = node["density"] || node["youngs_modulus"] || node["section"];
  if (direct == material) {
    reader.fail(key,
                "either mass_per_length and flexural_rigidity, or density, youngs_modulus "
                "and section (not both, not neither)");
  }
  if (direct) {
    link.mass_per_length = reader.positive(node["mass_per_length"], key + ".mass_per_length");
    if (link.modes > 0 || node["flexural_rigidity"]) {
      link.flexural_rigidity =
          reader.positive(node["flexural_rigidity"], key + ".flexural_rigidity");
    }
  } else {
    const double density = reader.positive(node["density"], key + ".density");
    const YAML::Node section = node["section"];
    reader.allowOnly(section, key + ".section", {"width", "thickness"});
    const double width = reader.positive(section["width"], key + ".section.width");
    const double thickness = reader.positive(section["thickness"], key + ".section.thickness");
    link.mass_per_length = density * width * thickness;
    link.thickness = thickness;
    if (node["thickness"]) {
      reader.fail(key + ".thickness", "no thickness beside section (section.thickness gives it)");
    }
    if (link.modes > 0 || node["youngs_modulus"]) {
      const double modulus = reader.positive(node["youngs_modulus"], key + ".youngs_modulus");
      // Bending across the thickness: I = w t^3 / 12.
      link.flexural_rigidity = modulus * width * thickness * thickness * thickness / 12.0;
    }
  }
  if (direct && node["thickness"]) {
    link.thickness = reader.positive(node["thickness"], key + ".thickness");
  }
  if (const YAML::Node stations = node["stations"]) {
    if (!stations.IsSequence()) {
      reader.fail(key + ".stations", "a list of points along the link, m from its root", stations);
    }
    for (std::size_t s = 0; s < stations.size(); ++s) {
      link.stations.push_back(reader.nonNegative(stations[s], indexed(key + ".stations", s)));
    }
  }
  if (node["hub_inertia"]) {
    link.hub_inertia = reader.nonNegative(node["hub_inertia"], key + ".hub_inertia");
  }
  if (node["modal_damping"]) {
    link.modal_damping = reader.nonNegative(node["modal_damping"], key + ".modal_damping");
    if (link.modal_damping >= 1.0) {
      reader.fail(key + ".modal_damping", "a damping ratio in [0, 1)", node["modal_damping"]);
    }
  }
  if (const YAML::Node tip = node["tip_mass"]) {
    reader.requireMap(tip, key + ".tip_mass");
    reader.allowOnly(tip, key + ".tip_mass", {"mass", "inertia"});
    if (tip["mass"]) {
      link.tip_mass = reader.nonNegative(tip["mass"], key + ".tip_mass.mass");
    }
    if (tip["inertia"]) {
      link.tip_inertia = reader.nonNegative(tip["inertia"], key + ".tip_mass.inertia");
    }
  }
  if (node["mode_shapes"]) {
    link.mode_shapes = reader.choice(node["mode_shapes"], key + ".mode_shapes", kModeShapesNames);
  }
  return link;
}

ArmParameters readArm(const YamlReader& reader, const YAML::Node& node) {
  if (!node) {
    reader.fail("arm", "a map with the arm's links", node);
  }
  reader.allowOnly(node, "arm", {"gravity", "links", "payload", "geometric_stiffening"});
  ArmParameters arm;
  if (node["gravity"]) {
    arm.gravity = reader.nonNegative(node["gravity"], "arm.gravity");
  }
  if (const YAML::Node stiffening = node["geometric_stiffening"]) {
    bool on = false;
    if (!stiffening.IsScalar() || !YAML::convert<bool>::decode(stiffening, on)) {
      reader.fail("arm.geometric_stiffening", "true or false", stiffening);
    }
    arm.geometric_stiffening = on;
  }
  const YAML::Node links = node["links"];
  if (!links.IsDefined() || !links.IsSequence() || links.size() == 0) {
    reader.fail("arm.links", "a list of one or more links", links);
  }
  if (links.size() > static_cast<std::size_t>(kMaxLinks)) {
    reader.fail("arm.links", "at most " + std::to_string(kMaxLinks) + " links", links);
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    arm.links.push_back(readLink(reader, links[i], indexed("arm.links", i)));
  }
  if (const YAML::Node payload = node["payload"]) {
    reader.allowOnly(payload, "arm.payload", {"mass", "inertia"});
    if (payload["mass"]) {
      arm.payload.mass = reader.nonNegative(payload["mass"], "arm.payload.mass");
    }
    if (payload["inertia"]) {
      arm.payload.inertia = reader.nonNegative(payload["inertia"], "arm.payload.inertia");
    }
  }
  return arm;
}

Eigen::VectorXd toVector(const std::vector<double>& values, double scale = 1.0) {
  Eigen::VectorXd vector(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    vector(static_cast<Eigen::Index>(k)) = scale * values[k];
  }
  return vector;
}

// A key given in radians or, with the suffix _deg, in degrees (not both).
std::optional<Eigen::VectorXd> readAngles(const YamlReader& reader, const YAML::Node& parent,
                                          const std::string& parent_key, const std::string& name,
                                          std::size_t size) {
  const YAML::Node radians = parent[name];
  const YAML::Node degrees = parent[name + "_deg"];
  if (radians && degrees) {
    reader.fail(parent_key + "." + name, "either " + name + " or " + name + "_deg, not both");
  }
  if (radians) {
    return toVector(reader.numbers(radians, parent_key + "." + name, size));
  }
  if (degrees) {
    return toVector(reader.numbers(degrees, parent_key + "." + name + "_deg", size),
                    std::numbers::pi / 180.0);
  }
  return std::nullopt;
}

// Modal coordinates per link (initial.deflection, initial.deflection_rate): zero unless given.
std::vector<Eigen::VectorXd> readModal(const YamlReader& reader, const YAML::Node& initial,
                                       const std::string& name, const ArmParameters& arm) {
  std::vector<Eigen::VectorXd> values;
  const std::size_t links = arm.links.size();
  const std::string key = "initial." + name;
  const YAML::Node node = initial ? initial[name] : YAML::Node();
  if (!initial || !initial[name]) {
    for (const LinkParameters& link : arm.links) {
      values.emplace_back(Eigen::VectorXd::Zero(link.modes));
    }
    return values;
  }
  if (!node.IsDefined() || !node.IsSequence() || node.size() != links) {
    reader.fail(key,
                "a list of " + std::to_string(links) + " lists (one per link, one number per mode)",
                node);
  }
  for (std::size_t i = 0; i < links; ++i) {
    values.push_back(toVector(
        reader.numbers(node[i], indexed(key, i), static_cast<std::size_t>(arm.links[i].modes))));
  }
  return values;
}

InitialConditions readInitial(const YamlReader& reader, const YAML::Node& node,
                              const ArmParameters& arm) {
  const std::size_t links = arm.links.size();
  InitialConditions initial;
  initial.theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(links));
  initial.dtheta = initial.theta;
  if (node) {
    reader.allowOnly(node, "initial",
                     {"theta", "theta_deg", "dtheta", "dtheta_deg", "deflection", "deflection_rate",
                      "equilibrium"});
    if (node["equilibrium"]) {
      const YAML::Node flag = node["equilibrium"];
      if (!flag.IsScalar() || (flag.Scalar() != "true" && flag.Scalar() != "false")) {
        reader.fail("initial.equilibrium", "true or false", flag);
      }
      initial.equilibrium = flag.Scalar() == "true";
    }
    if (auto theta = readAngles(reader, node, "initial", "theta", links)) {
      initial.theta = *theta;
    }
    if (auto dtheta = readAngles(reader, node, "initial", "dtheta", links)) {
      initial.dtheta = *dtheta;
    }
  }
  initial.deflection = readModal(reader, node, "deflection", arm);
  initial.deflection_rate = readModal(reader, node, "deflection_rate", arm);
  return initial;
}

Eigen::VectorXd readNonNegativeList(const YamlReader& reader, const YAML::Node& node,
                                    const std::string& key, std::size_t size, const char* what) {
  Eigen::VectorXd values = toVector(reader.numbers(node, key, size));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (values(i) < 0.0) {
      reader.fail(indexed(key, static_cast<std::size_t>(i)), std::string("a non-negative ") + what,
                  node[static_cast<std::size_t>(i)]);
    }
  }
  return values;
}

LqrWeights readLqrWeights(const YamlReader& reader, const YAML::Node& node, std::size_t links) {
  const std::string key = "control.lqr_weights";
  if (!node) {
    reader.fail(key,
                "the LQR weights (theta, and optionally tip_deflection, dtheta, "
                "tip_deflection_rate, modal, torque)",
                node);
  }
  reader.allowOnly(node, key,
                   {"theta", "tip_deflection", "dtheta", "tip_deflection_rate", "modal", "torque"});
  LqrWeights weights;
  const auto list = [&](const char* name, const char* what) {
    return node[name] ? readNonNegativeList(reader, node[name], key + "." + name, links, what)
                      : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(links)).eval();
  };
  weights.theta =
      readNonNegativeList(reader, node["theta"], key + ".theta", links, "weight in 1/rad^2");
  weights.tip_deflection = list("tip_deflection", "weight in 1/m^2");
  weights.dtheta = list("dtheta", "weight in s^2/rad^2");
  weights.tip_deflection_rate = list("tip_deflection_rate", "weight in s^2/m^2");
  if (node["modal"]) {
    weights.modal = reader.nonNegative(node["modal"], key + ".modal");
  }
  weights.torque = node["torque"] ? readNonNegativeList(reader, node["torque"], key + ".torque",
                                                        links, "weight in 1/(N m)^2")
                                  : Eigen::VectorXd::Ones(static_cast<Eigen::Index>(links)).eval();
  for (Eigen::Index i = 0; i < weights.torque.size(); ++i) {
    if (weights.torque(i) <= 0.0) {
      reader.fail(indexed(key + ".torque", static_cast<std::size_t>(i)),
                  "a positive weight (R must be positive definite)", node["torque"][i]);
    }
  }
  return weights;
}

ControllerSettings readControl(const YamlReader& reader, const YAML::Node& node,
                               std::size_t links) {
  reader.allowOnly(node, "control",
                   {"type", "kp", "kd", "feedforward", "torque_limit", "sample_rate",
                    "deflection_gain", "deflection_rate_gain", "lqr_weights"});
  ControllerSettings control;
  if (node["type"]) {
    control.law = reader.choice(node["type"], "control.type", kControlLawNames);
  }
  const std::string type(nameOf(kControlLawNames, control.law));
  // Keys that belong to another law are refused rather than ignored.
  const auto onlyFor = [&](const char* name, bool allowed, const char* laws) {
    if (node[name] && !allowed) {
      reader.fail(std::string("control.") + name,
                  std::string("only with control.type ") + laws + " (this is " + type + ")");
    }
  };
  const bool pd_law = control.law == ControlLaw::kPd || control.law == ControlLaw::kPdDeflection;
  onlyFor("kp", pd_law, "pd or pd_deflection");
  onlyFor("kd", pd_law, "pd or pd_deflection");
  onlyFor("deflection_gain", control.law == ControlLaw::kPdDeflection, "pd_deflection");
  onlyFor("deflection_rate_gain", control.law == ControlLaw::kPdDeflection, "pd_deflection");
  onlyFor("lqr_weights", control.law == ControlLaw::kLqr, "lqr");
  const bool law = control.law != ControlLaw::kPrescribed;
  onlyFor("feedforward", law, "pd, pd_deflection or lqr");
  onlyFor("torque_limit", law, "pd, pd_deflection or lqr");
  onlyFor("sample_rate", law, "pd, pd_deflection or lqr");
  if (pd_law) {
    control.kp = toVector(reader.numbers(node["kp"], "control.kp", links));
    control.kd = toVector(reader.numbers(node["kd"], "control.kd", links));
    for (Eigen::Index i = 0; i < control.kp.size(); ++i) {
      if (control.kp(i) < 0.0) {
        reader.fail(indexed("control.kp", static_cast<std::size_t>(i)), "a non-negative gain",
                    node["kp"][static_cast<std::size_t>(i)]);
      }
      if (control.kd(i) < 0.0) {
        reader.fail(indexed("control.kd", static_cast<std::size_t>(i)), "a non-negative gain",
                    node["kd"][static_cast<std::size_t>(i)]);
      }
    }
  }
  if (control.law == ControlLaw::kPdDeflection) {
    const auto gains = [&](const char* name) {
      return node[name]
                 ? toVector(reader.numbers(node[name], std::string("control.") + name, links))
                 : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(links)).eval();
    };
    control.deflection_gain = gains("deflection_gain");
    control.deflection_rate_gain = gains("deflection_rate_gain");
  }
  if (control.law == ControlLaw::kLqr) {
    control.lqr = readLqrWeights(reader, node["lqr_weights"], links);
  }
  if (node["feedforward"]) {
    control.feedforward =
        reader.choice(node["feedforward"], "control.feedforward", kFeedforwardNames);
  }
  if (node["torque_limit"]) {
    control.torque_limit =
        toVector(reader.numbers(node["torque_limit"], "control.torque_limit", links));
    for (Eigen::Index i = 0; i < control.torque_limit.size(); ++i) {
      if (control.torque_limit(i) <= 0.0) {
        reader.fail(indexed("control.torque_limit", static_cast<std::size_t>(i)),
                    "a positive torque in N m", node["torque_limit"][static_cast<std::size_t>(i)]);
      }
    }
  }
  if (node["sample_rate"]) {
    control.sample_rate = reader.nonNegative(node["sample_rate"], "control.sample_rate");
  }
  return control;
}

SimulationSettings readSimulation(const YamlReader& reader, const YAML::Node& node) {
  SimulationSettings settings;
  if (!node) {
    settings.duration = 0.0;  // the command's length plus a settling time, or refused without one
    return settings;
  }
  reader.allowOnly(node, "simulation",
                   {"duration", "output_step", "rtol", "atol", "method", "max_steps"});
  // Without a duration a run lasts its command's length plus kSettlingTime (pipeline/plan.cpp).
  settings.duration =
      node["duration"] ? reader.positive(node["duration"], "simulation.duration") : 0.0;
  if (node["output_step"]) {
    settings.output_step = reader.positive(node["output_step"], "simulation.output_step");
  }
  if (settings.duration / settings.output_step > kMaxOutputRows) {
    std::ostringstream message;
    message << "expected at most " << kMaxOutputRows
            << " output rows (duration / output_step), got "
            << settings.duration / settings.output_step;
    reader.fail("simulation.output_step", message.str());
  }
  if (node["rtol"]) {
    settings.rtol = reader.positive(node["rtol"], "simulation.rtol");
    if (settings.rtol < 1e-14 || settings.rtol > 0.1) {
      reader.fail("simulation.rtol", "a relative tolerance from 1e-14 to 0.1", node["rtol"]);
    }
  }
  if (node["atol"]) {
    settings.atol = reader.positive(node["atol"], "simulation.atol");
  }
  if (node["method"]) {
    settings.method = reader.choice(node["method"], "simulation.method", kIntegrationMethodNames);
  }
  if (node["max_steps"]) {
    settings.max_steps =
        reader.integer(node["max_steps"], "simulation.max_steps", 1, 1'000'000'000);
  }
  return settings;
}

Eigen::Vector2d readPoint(const YamlReader& reader, const YAML::Node& node,
                          const std::string& key) {
  const std::vector<double> xy = reader.numbers(node, key, 2);
  return {xy[0], xy[1]};
}

trajectory::SegmentSpec readSegment(const YamlReader& reader, const YAML::Node& node,
                                    const std::string& key, std::size_t joints) {
  trajectory::SegmentSpec segment;
  reader.requireMap(node, key);
  const std::string type = reader.text(node["type"], key + ".type");
  const std::string where = reader.source() + ": " + key;
  segment.type = parseName(trajectory::kSegmentTypeNames, type, where + ".type");
  switch (segment.type) {
    case trajectory::SegmentType::kLine:
      reader.allowOnly(
          node, key,
          {"type", "to", "duration", "timing", "acceleration_fraction", "speed_profile"});
      segment.to = readPoint(reader, node["to"], key + ".to");
      break;
    case trajectory::SegmentType::kArc: {
      reader.allowOnly(node, key,
                       {"type", "center", "sweep_deg", "sweep", "duration", "timing",
                        "acceleration_fraction", "speed_profile"});
      segment.center = readPoint(reader, node["center"], key + ".center");
      if (node["sweep"] && node["sweep_deg"]) {
        reader.fail(key + ".sweep", "either sweep or sweep_deg, not both");
      }
      segment.sweep_deg =
          node["sweep"] ? reader.number(node["sweep"], key + ".sweep") * 180.0 / std::numbers::pi
                        : reader.number(node["sweep_deg"], key + ".sweep_deg");
      break;
    }
    case trajectory::SegmentType::kBspline: {
      reader.allowOnly(node, key,
                       {"type", "degree", "control_points", "duration", "timing",
                        "acceleration_fraction", "speed_profile"});
      if (node["degree"]) {
        segment.degree = reader.integer(node["degree"], key + ".degree", 1, 15);
      }
      const YAML::Node points = node["control_points"];
      if (!points.IsDefined() || !points.IsSequence()) {
        reader.fail(key + ".control_points", "a list of [x, y] points", points);
      }
      if (points.size() > 10000) {
        reader.fail(key + ".control_points", "at most 10000 points", points);
      }
      for (std::size_t k = 0; k < points.size(); ++k) {
        segment.control_points.push_back(
            readPoint(reader, points[k], indexed(key + ".control_points", k)));
      }
      break;
    }
    case trajectory::SegmentType::kJoint: {
      reader.allowOnly(
          node, key,
          {"type", "to", "to_deg", "duration", "timing", "acceleration_fraction", "speed_profile"});
      std::optional<Eigen::VectorXd> target = readAngles(reader, node, key, "to", joints);
      if (!target) {
        reader.fail(key + ".to", "the hub angles to move to, one per joint (or to_deg)",
                    node["to"]);
      }
      segment.joint_target = *target;
      break;
    }
    case trajectory::SegmentType::kSpinUp: {
      reader.allowOnly(node, key, {"type", "rate", "rate_deg", "duration"});
      std::optional<Eigen::VectorXd> rate = readAngles(reader, node, key, "rate", joints);
      if (!rate) {
        reader.fail(key + ".rate", "the hub rates to reach in rad/s, one per joint (or rate_deg)",
                    node["rate"]);
      }
      segment.joint_rate = *rate;
      break;
    }
  }
  segment.duration = reader.positive(node["duration"], key + ".duration");
  if (node["timing"]) {
    segment.timing = parseName(trajectory::kTimingLawNames,
                               reader.text(node["timing"], key + ".timing"), where + ".timing");
  }
  if (node["acceleration_fraction"]) {
    segment.acceleration_fraction =
        reader.positive(node["acceleration_fraction"], key + ".acceleration_fraction");
  }
  if (node["speed_profile"]) {
    segment.speed_profile = reader.numberList(node["speed_profile"], key + ".speed_profile", 1,
                                              trajectory::kMaxSpeedProfileValues);
  }
  return segment;
}

trajectory::TrajectorySpec readTrajectory(const YamlReader& reader, const YAML::Node& node,
                                          std::size_t joints) {
  reader.allowOnly(node, "trajectory",
                   {"start", "start_theta", "start_theta_deg", "elbow", "segments"});
  trajectory::TrajectorySpec spec;
  if (std::optional<Eigen::VectorXd> start_theta =
          readAngles(reader, node, "trajectory", "start_theta", joints)) {
    spec.start_theta = *start_theta;
  }
  spec.start_given = node["start"].IsDefined();
  if (spec.start_given || spec.start_theta.size() == 0) {
    spec.start = readPoint(reader, node["start"], "trajectory.start");
  }
  if (node["elbow"]) {
    spec.elbow = parseName(trajectory::kElbowNames, reader.text(node["elbow"], "trajectory.elbow"),
                           reader.source() + ": trajectory.elbow");
  }
  const YAML::Node segments = node["segments"];
  if (!segments.IsDefined() || !segments.IsSequence() || segments.size() == 0) {
    reader.fail("trajectory.segments", "a list of one or more segments", segments);
  }
  if (segments.size() > 10000) {
    reader.fail("trajectory.segments", "at most 10000 segments", segments);
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    spec.segments.push_back(
        readSegment(reader, segments[k], indexed("trajectory.segments", k), joints));
  }
  return spec;
}

ShaperSettings readShaper(const YamlReader& reader, const YAML::Node& node) {
  reader.allowOnly(node, "shaper",
                   {"type", "frequency", "damping", "tolerance", "band", "design_payload",
                    "frequency_scale", "modes", "scheme", "space"});
  ShaperSettings shaper;
  shaper.type = shaping::canonicalShaperType(reader.text(node["type"], "shaper.type"));
  if (shaper.type != "none" && !shaping::isKnownShaperType(shaper.type)) {
    std::string known = "none";
    for (const std::string& name : shaping::knownShaperTypes()) {
      known += ", " + name;
    }
    reader.fail("shaper.type", "one of " + known, node["type"]);
  }
  auto automaticOr = [&](const char* name, const std::string& key) -> std::optional<double> {
    const YAML::Node value = node[name];
    if (!value || (value.IsScalar() && value.Scalar() == "auto")) {
      return std::nullopt;
    }
    return reader.number(value, key);
  };
  if (const YAML::Node modes = node["modes"]) {
    if (!modes.IsSequence() || modes.size() == 0 || modes.size() > 8) {
      reader.fail("shaper.modes", "a list of 1 to 8 closed-loop mode numbers (1 the lowest)",
                  modes);
    }
    shaper.modes.clear();
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const int mode = reader.integer(modes[k], indexed("shaper.modes", k), 1, 64);
      if (std::find(shaper.modes.begin(), shaper.modes.end(), mode) != shaper.modes.end()) {
        reader.fail(indexed("shaper.modes", k), "a mode not listed twice", modes[k]);
      }
      shaper.modes.push_back(mode);
    }
  }
  const std::size_t mode_count = shaper.modes.size();
  if (node["scheme"]) {
    shaper.scheme = reader.choice(node["scheme"], "shaper.scheme", kShaperSchemeNames);
  }
  if (node["space"]) {
    shaper.space = reader.choice(node["space"], "shaper.space", kShaperSpaceNames);
  }
  if (shaper.space == ShaperSpace::kPath) {
    // Each segment's timing law is shaped on its own and the segments run in turn: overlapping
    // them would cross the corners between segments while moving.
    if (node["scheme"] && shaper.scheme != ShaperScheme::kSequential) {
      reader.fail("shaper.scheme",
                  "sequential (or nothing) with shaper.space: path: each segment's timing is "
                  "shaped on its own and the next starts when it has ended, so that the tip never "
                  "crosses a corner of the path while moving",
                  node["scheme"]);
    }
    shaper.scheme = ShaperScheme::kSequential;
  }
  const YAML::Node frequency = node["frequency"];
  const auto positiveFrequency = [&](const YAML::Node& value, const std::string& key) {
    const double f = reader.number(value, key);
    if (!(f > 0.0)) {
      reader.fail(key, "a positive frequency in Hz", value);
    }
    return f;
  };
  if (frequency && frequency.IsSequence()) {
    // One entry per segment (or one for all): a frequency, or a list with one per mode.
    if (frequency.size() == 0) {
      reader.fail("shaper.frequency", "a frequency in Hz, auto, or a list with one per segment",
                  frequency);
    }
    for (std::size_t k = 0; k < frequency.size(); ++k) {
      const std::string key = indexed("shaper.frequency", k);
      std::vector<double> per_mode;
      if (frequency[k].IsSequence()) {
        if (frequency[k].size() != mode_count) {
          reader.fail(key,
                      "a list of " + std::to_string(mode_count) +
                          " frequencies in Hz, one per mode of shaper.modes",
                      frequency[k]);
        }
        for (std::size_t m = 0; m < mode_count; ++m) {
          per_mode.push_back(positiveFrequency(frequency[k][m], indexed(key, m)));
        }
      } else {
        if (mode_count != 1) {
          reader.fail(key,
                      "a list of " + std::to_string(mode_count) +
                          " frequencies in Hz, one per mode of shaper.modes",
                      frequency[k]);
        }
        per_mode.push_back(positiveFrequency(frequency[k], key));
      }
      shaper.segment_frequencies_hz.push_back(per_mode);
    }
  } else {
    shaper.frequency_hz = automaticOr("frequency", "shaper.frequency");
    if (shaper.frequency_hz && *shaper.frequency_hz <= 0.0) {
      reader.fail("shaper.frequency", "a positive frequency in Hz or auto", node["frequency"]);
    }
    if (shaper.frequency_hz && mode_count != 1) {
      reader.fail("shaper.frequency",
                  "auto, or a list of frequencies per mode of shaper.modes ([[f1, f2, ...]]), "
                  "for more than one mode",
                  frequency);
    }
  }
  shaper.damping_ratio = automaticOr("damping", "shaper.damping");
  if (shaper.damping_ratio && (*shaper.damping_ratio < 0.0 || *shaper.damping_ratio >= 1.0)) {
    reader.fail("shaper.damping", "a damping ratio in [0, 1) or auto", node["damping"]);
  }
  if (node["tolerance"]) {
    shaper.tolerance = reader.positive(node["tolerance"], "shaper.tolerance");
    if (shaper.tolerance >= 1.0) {
      reader.fail("shaper.tolerance", "a vibration tolerance in (0, 1)", node["tolerance"]);
    }
  }
  if (node["band"]) {
    const std::vector<double> band = reader.numbers(node["band"], "shaper.band", 2);
    if (!(band[0] > 0.0 && band[1] > band[0])) {
      reader.fail("shaper.band", "two frequency ratios 0 < low < high", node["band"]);
    }
    shaper.band_low = band[0];
    shaper.band_high = band[1];
  }
  if (node["frequency_scale"]) {
    shaper.frequency_scale = reader.positive(node["frequency_scale"], "shaper.frequency_scale");
  }
  if (node["design_payload"]) {
    shaper.design_payload = reader.nonNegative(node["design_payload"], "shaper.design_payload");
  }
  return shaper;
}

// What the shaper block needs of the rest of the scenario, and its designs tried when they are
// given in numbers (a design that does not exist is refused before anything is simulated).
void checkShaper(const YamlReader& reader, const YAML::Node& node, const Scenario& scenario) {
  const ShaperSettings& shaper = scenario.shaper;
  if (!shaper.active()) {
    return;
  }
  const std::size_t segments = scenario.trajectory->segments.size();
  if (shaper.segment_frequencies_hz.size() > 1 &&
      shaper.segment_frequencies_hz.size() != segments) {
    reader.fail("shaper.frequency",
                "a list with one entry per trajectory segment (" + std::to_string(segments) +
                    "), or one for all",
                node["frequency"]);
  }
  if (shaper.space == ShaperSpace::kPath && scenario.trajectory->jointSpace()) {
    reader.fail("shaper.space",
                "joint for a trajectory of joint moves: path shapes the timing along a tip path",
                node["space"]);
  }
  for (const trajectory::SegmentSpec& segment : scenario.trajectory->segments) {
    if (segment.type == trajectory::SegmentType::kSpinUp) {
      reader.fail("shaper",
                  "a command that comes to rest: a spin-up keeps turning, and a shaper's delayed "
                  "copies of it would not add up to it");
    }
  }
  if (scenario.control && scenario.control->law == ControlLaw::kPrescribed && shaper.automatic()) {
    reader.fail("shaper.frequency",
                "frequencies and damping in numbers: with prescribed joints there are no "
                "closed-loop modes for auto to follow");
  }
  if (!shaper.automatic()) {
    for (const auto& per_mode : shaper.segment_frequencies_hz) {
      for (const double frequency : per_mode) {
        (void)shaping::designShaper(
            shaperSpec(shaper, frequency * shaper.frequency_scale, *shaper.damping_ratio));
      }
    }
    if (shaper.frequency_hz) {
      (void)shaping::designShaper(
          shaperSpec(shaper, *shaper.frequency_hz * shaper.frequency_scale, *shaper.damping_ratio));
    }
  }
}

// Four significant digits, for messages.
std::string formatValue(double value) {
  std::ostringstream text;
  text << std::setprecision(4) << value;
  return text.str();
}

// Angles given under a radian key beyond one turn: most likely degrees.
void warnTurns(const YAML::Node& parent, const std::string& parent_key, const std::string& name,
               const std::string& what, std::vector<std::string>& warnings) {
  const YAML::Node radians = parent[name];
  if (!radians || !radians.IsSequence()) {
    return;
  }
  for (std::size_t k = 0; k < radians.size(); ++k) {
    const auto value = radians[k].as<double>();
    if (std::abs(value) > 2.0 * std::numbers::pi) {
      warnings.push_back(parent_key + "." + name + ": " + formatValue(value) + " rad (" + what +
                         " " + std::to_string(k + 1) + ") is " +
                         formatValue(std::abs(value) / (2.0 * std::numbers::pi)) +
                         " turns; if degrees were meant, use " + name + "_deg");
      return;  // one finding per key
    }
  }
}

// The ranges of real structural materials and arms that a link's inputs are checked against (the
// units' slips they catch: g/cm^3 for kg/m^3, GPa or MPa for Pa, mm for m).
constexpr double kLowestDensity = 100.0;       // kg/m^3, rigid foams
constexpr double kHighestDensity = 23000.0;    // kg/m^3, osmium
constexpr double kLowestModulus = 1e8;         // Pa, soft polymers
constexpr double kHighestModulus = 1.2e12;     // Pa, diamond
constexpr double kLowestFirstFrequency = 0.1;  // Hz, an unloaded link as a cantilever
constexpr double kSlenderRatio = 0.1;          // thickness / length of an Euler-Bernoulli beam

// A value outside [low, high], with the scale of a common unit slip that brings it in.
void warnRange(const std::string& key, double value, const char* unit, double low, double high,
               const char* range, std::initializer_list<std::pair<double, const char*>> slips,
               std::vector<std::string>& warnings, std::vector<std::string>& implausible) {
  if (value >= low && value <= high) {
    return;
  }
  std::string text = key + ": " + formatValue(value) + " " + unit + " is outside " + range;
  for (const auto& [scale, meant] : slips) {
    if (value * scale >= low && value * scale <= high) {
      text += "; if " + std::string(meant) + " were meant, give " + formatValue(value * scale);
      break;
    }
  }
  warnings.push_back(text);
  implausible.push_back(key);
}

// Findings about a link's material and section that no real arm has: most often a unit slip, and
// then the likelier cause of whatever else the run finds (docs/errors.md, "Warnings").
void materialWarnings(const YAML::Node& root, const ArmParameters& arm,
                      std::vector<std::string>& warnings, std::vector<std::string>& implausible) {
  const YAML::Node links = root["arm"]["links"];
  for (std::size_t i = 0; i < arm.links.size() && i < links.size(); ++i) {
    const YAML::Node node = links[i];
    const LinkParameters& link = arm.links[i];
    const std::string key = indexed("arm.links", i);
    const std::size_t before = warnings.size();
    if (const YAML::Node density = node["density"]) {
      warnRange(key + ".density", density.as<double>(), "kg/m^3", kLowestDensity, kHighestDensity,
                "the densities of solid materials (about 100 to 23000 kg/m^3)",
                {{1000.0, "g/cm^3"}}, warnings, implausible);
    }
    if (const YAML::Node modulus = node["youngs_modulus"]) {
      warnRange(key + ".youngs_modulus", modulus.as<double>(), "Pa", kLowestModulus,
                kHighestModulus, "the moduli of structural materials (about 0.1 to 1200 GPa)",
                {{1e9, "GPa"}, {1e6, "MPa"}}, warnings, implausible);
    }
    if (const YAML::Node section = node["section"]) {
      for (const char* side : {"width", "thickness"}) {
        const auto value = section[side].as<double>();
        const std::string side_key = key + ".section." + side;
        if (value > link.length) {
          warnings.push_back(side_key + ": " + formatValue(value) + " m is more than the link's " +
                             formatValue(link.length) + " m length; if mm were meant, give " +
                             formatValue(value / 1000.0));
          implausible.push_back(side_key);
        } else if (std::string_view(side) == "thickness" && value > kSlenderRatio * link.length) {
          warnings.push_back(side_key + ": " + formatValue(value) +
                             " m is more than a tenth of the " + formatValue(link.length) +
                             " m length: the link is not slender, and the Euler-Bernoulli beam "
                             "(no shear, no rotary inertia) overstates its frequencies");
          implausible.push_back(side_key);
        }
      }
    }
    // The first clamped-free frequency of the bare link, beta_1 L = 1.8751 (Meirovitch, eq. 7.75).
    if (warnings.size() == before && link.modes > 0 && link.flexural_rigidity > 0.0) {
      const double beta = 1.875104 / link.length;
      const double first_hz = beta * beta *
                              std::sqrt(link.flexural_rigidity / link.mass_per_length) /
                              (2.0 * std::numbers::pi);
      if (first_hz < kLowestFirstFrequency) {
        const std::string stiffness_key =
            node["flexural_rigidity"] ? key + ".flexural_rigidity" : key + ".youngs_modulus";
        warnings.push_back(stiffness_key + ": the link's first frequency as a bare cantilever is " +
                           formatValue(first_hz) +
                           " Hz, softer than any arm (below 0.1 Hz): check its stiffness and mass "
                           "per length");
        implausible.push_back(stiffness_key);
      }
    }
  }
}

// Findings about a well-formed file that probably does not say what was meant (the keys it used,
// not only their values, tell).
std::vector<std::string> meaningWarnings(const YAML::Node& root) {
  std::vector<std::string> warnings;
  if (const YAML::Node initial = root["initial"]; initial && initial.IsMap()) {
    warnTurns(initial, "initial", "theta", "the hub angle of link", warnings);
  }
  const YAML::Node trajectory = root["trajectory"];
  if (!trajectory || !trajectory.IsMap()) {
    return warnings;
  }
  warnTurns(trajectory, "trajectory", "start_theta", "the hub angle of link", warnings);
  const YAML::Node segments = trajectory["segments"];
  for (std::size_t k = 0; segments && segments.IsSequence() && k < segments.size(); ++k) {
    const YAML::Node segment = segments[k];
    const std::string key = indexed("trajectory.segments", k);
    const std::string words = "segment " + std::to_string(k + 1);
    warnTurns(segment, key, "to", words + "'s target for joint", warnings);
    if (const YAML::Node sweep = segment["sweep"]) {
      const auto value = sweep.as<double>();
      if (std::abs(value) > 2.0 * std::numbers::pi) {
        warnings.push_back(key + ".sweep: " + formatValue(value) + " rad (" + words +
                           "'s arc) is " + formatValue(std::abs(value) / (2.0 * std::numbers::pi)) +
                           " turns of the circle; if degrees were meant, use sweep_deg");
      }
    } else if (const YAML::Node degrees = segment["sweep_deg"]) {
      const auto value = degrees.as<double>();
      if (std::abs(value) > 360.0) {
        warnings.push_back(key + ".sweep_deg: " + formatValue(value) + " degrees (" + words +
                           "'s arc) goes round the circle more than once");
      }
    }
  }
  return warnings;
}

}  // namespace

namespace {

// What a scenario read again from the same text can take from an earlier read of it: the checked
// trajectory (its inverse kinematics, reach and singularities), for the same trajectory block and
// link lengths.
struct CheckedTrajectory {
  std::string trajectory_text;  // the trajectory block as flow YAML
  std::vector<double> lengths;
  std::shared_ptr<const trajectory::PathInverseKinematics> reference;
  std::shared_ptr<const trajectory::JointTrajectory> joint_trajectory;
};

std::vector<double> linkLengths(const ArmParameters& arm) {
  std::vector<double> lengths;
  for (const LinkParameters& link : arm.links) {
    lengths.push_back(link.length);
  }
  return lengths;
}

Scenario readScenario(YAML::Node root, const std::string& source,
                      const std::vector<ScenarioOverride>& overrides,
                      const CheckedTrajectory* checked);

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides) {
  if (text.size() > kMaxInputFileBytes) {
    refuseOversizedInput(source, "scenario");
  }
  return readScenario(io::parseYaml(text, source), source, overrides, nullptr);
}

struct ScenarioText::Parsed {
  std::string source;
  YAML::Node root;
  std::optional<CheckedTrajectory> checked;
  // yaml-cpp keeps mutable caches in its nodes, so even reading one is not safe from two threads
  // at once: the clones are made one at a time.
  mutable std::mutex clone;
};

ScenarioText::ScenarioText(const std::string& text, const std::string& source) {
  if (text.size() > kMaxInputFileBytes) {
    refuseOversizedInput(source, "scenario");
  }
  auto parsed = std::make_shared<Parsed>();
  parsed->source = source;
  parsed->root = io::parseYaml(text, source);
  // The base scenario's checked trajectory, when it reads on its own (its runs may complete it).
  try {
    const Scenario base = readScenario(YAML::Clone(parsed->root), source, {}, nullptr);
    if (base.trajectory) {
      parsed->checked =
          CheckedTrajectory{io::flowText(parsed->root["trajectory"]), linkLengths(base.arm),
                            base.checked_reference, base.checked_joint_trajectory};
    }
  } catch (const InputError&) {
    parsed->checked.reset();
  }
  parsed_ = std::move(parsed);
}

Scenario ScenarioText::load(const std::vector<ScenarioOverride>& overrides) const {
  YAML::Node root;
  {
    const std::lock_guard lock(parsed_->clone);
    root = YAML::Clone(parsed_->root);
  }
  return readScenario(root, parsed_->source, overrides,
                      parsed_->checked ? &*parsed_->checked : nullptr);
}

std::optional<double> ScenarioText::number(const std::string& key,
                                           const std::vector<ScenarioOverride>& overrides) const {
  YAML::Node root;
  {
    const std::lock_guard lock(parsed_->clone);
    root = YAML::Clone(parsed_->root);
  }
  for (const ScenarioOverride& override : overrides) {
    io::applyOverride(root, override, parsed_->source);
  }
  const YAML::Node node = io::findNode(root, key, parsed_->source);
  if (!node.IsDefined() || node.IsNull()) {
    return std::nullopt;
  }
  YamlReader reader(parsed_->source);
  return reader.number(node, key);
}

std::string ScenarioText::text(const std::vector<ScenarioOverride>& overrides) const {
  YAML::Node root;
  {
    const std::lock_guard lock(parsed_->clone);
    root = YAML::Clone(parsed_->root);
  }
  for (const ScenarioOverride& override : overrides) {
    io::applyOverride(root, override, parsed_->source);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

const std::string& ScenarioText::source() const {
  return parsed_->source;
}

namespace {

// Per joint or per link: one number for all, or a list of `count`.
Eigen::VectorXd readPerItem(const YamlReader& reader, const YAML::Node& node,
                            const std::string& key, std::size_t count, const char* items) {
  std::vector<double> values;
  if (node.IsScalar()) {
    values.assign(count, reader.positive(node, key));
  } else {
    if (!node.IsSequence() || node.size() != count) {
      reader.fail(
          key,
          "one positive number, or a list of " + std::to_string(count) + " (one per " + items + ")",
          node);
    }
    for (std::size_t k = 0; k < count; ++k) {
      values.push_back(reader.positive(node[k], key + "[" + std::to_string(k) + "]"));
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(count));
}

OptimizeSettings readOptimize(const YamlReader& reader, const YAML::Node& node,
                              const Scenario& scenario) {
  reader.requireMap(node, "optimize");
  if (!scenario.trajectory) {
    reader.fail("optimize", "a trajectory whose timing to optimise");
  }
  reader.allowOnly(node, "optimize",
                   {"objective", "max_residual", "frequency_band", "band_points", "max_torque",
                    "max_error_to_path", "max_tip_deflection", "speed_values"});
  OptimizeSettings settings;
  if (node["objective"] && reader.text(node["objective"], "optimize.objective") != "time") {
    reader.fail("optimize.objective", "time (the shortest motion)", node["objective"]);
  }
  if (!node["max_residual"]) {
    reader.fail("optimize.max_residual",
                "expected the largest tip motion once the command rests, in m, or baseline (what "
                "the ZVDD-shaped command leaves)");
  }
  const YAML::Node residual = node["max_residual"];
  if (residual.IsScalar() && residual.Scalar() == "baseline") {
    settings.residual_of_baseline = true;
  } else {
    settings.max_residual = reader.positive(residual, "optimize.max_residual");
  }
  if (node["frequency_band"]) {
    settings.frequency_band = reader.nonNegative(node["frequency_band"], "optimize.frequency_band");
    if (!(settings.frequency_band < 0.5)) {
      reader.fail("optimize.frequency_band", "a share of the first frequency below 0.5",
                  node["frequency_band"]);
    }
  }
  if (node["band_points"]) {
    settings.band_points = reader.integer(node["band_points"], "optimize.band_points", 3, 15);
    if (settings.band_points % 2 == 0) {
      reader.fail("optimize.band_points", "an odd number (the nominal arm in the middle)",
                  node["band_points"]);
    }
  }
  const std::size_t joints = scenario.arm.links.size();
  if (!node["max_torque"]) {
    reader.fail("optimize.max_torque",
                "expected the largest torque each joint may give, in N m (without it the shortest "
                "motion has no bound)");
  }
  settings.max_torque =
      readPerItem(reader, node["max_torque"], "optimize.max_torque", joints, "joint");
  if (node["max_error_to_path"]) {
    settings.max_error_to_path =
        reader.positive(node["max_error_to_path"], "optimize.max_error_to_path");
  }
  if (node["max_tip_deflection"]) {
    settings.max_tip_deflection = readPerItem(reader, node["max_tip_deflection"],
                                              "optimize.max_tip_deflection", joints, "link");
  }
  if (node["speed_values"]) {
    settings.speed_values = reader.integer(node["speed_values"], "optimize.speed_values", 1, 20);
  }
  return settings;
}

Scenario readScenario(YAML::Node root, const std::string& source,
                      const std::vector<ScenarioOverride>& overrides,
                      const CheckedTrajectory* checked) {
  YamlReader reader(source);
  try {
    for (const ScenarioOverride& override : overrides) {
      io::applyOverride(root, override, source);
    }
    if (!root.IsMap()) {
      reader.fail("(top level)", "a map with arm, initial, control and simulation", root);
    }
    reader.allowOnly(
        root, "",
        {"arm", "initial", "control", "simulation", "trajectory", "shaper", "metrics", "optimize"});
    Scenario scenario;
    scenario.source = source;
    scenario.arm = readArm(reader, root["arm"]);
    scenario.initial = readInitial(reader, root["initial"], scenario.arm);
    if (root["control"]) {
      scenario.control = readControl(reader, root["control"], scenario.arm.links.size());
    }
    scenario.simulation = readSimulation(reader, root["simulation"]);
    if (const YAML::Node metrics = root["metrics"]) {
      reader.requireMap(metrics, "metrics");
      reader.allowOnly(metrics, "metrics", {"settling_tolerance", "convergence_tolerance"});
      if (metrics["settling_tolerance"]) {
        scenario.metrics.settling_tolerance =
            reader.positive(metrics["settling_tolerance"], "metrics.settling_tolerance");
      }
      if (metrics["convergence_tolerance"]) {
        scenario.metrics.convergence_tolerance =
            reader.positive(metrics["convergence_tolerance"], "metrics.convergence_tolerance");
      }
    }
    if (root["trajectory"]) {
      scenario.trajectory = readTrajectory(reader, root["trajectory"], scenario.arm.links.size());
      const YAML::Node initial = root["initial"];
      if (initial && (initial["theta"] || initial["theta_deg"] || initial["dtheta"] ||
                      initial["dtheta_deg"])) {
        reader.fail("initial",
                    "no hub angles or rates with a trajectory (the arm starts at rest "
                    "at the inverse kinematics of trajectory.start)");
      }
    }
    if (root["shaper"]) {
      scenario.shaper = readShaper(reader, root["shaper"]);
      if (scenario.shaper.active() && !scenario.trajectory) {
        reader.fail("shaper", "a trajectory to shape (without one the command is constant)");
      }
      if (scenario.shaper.active() && scenario.shaper.automatic() && !scenario.control) {
        reader.fail("shaper.frequency",
                    "a frequency and damping in numbers: auto follows the closed-loop mode, which "
                    "needs control.kp and control.kd");
      }
    }
    if (const YAML::Node optimize = root["optimize"]) {
      scenario.optimize = readOptimize(reader, optimize, scenario);
    }
    // The model's own validation (it names the same key paths); the model is kept for the run.
    try {
      scenario.checked_model = std::make_shared<const Model>(Model::build(scenario.arm));
    } catch (const InputError& error) {
      throw InputError(source + ": " + error.what() + io::inWords(error.what()));
    }
    // The same trajectory on the same links as a read of this text before: its checks hold.
    const bool reuse = checked != nullptr && scenario.trajectory &&
                       checked->lengths == linkLengths(scenario.arm) &&
                       checked->trajectory_text == io::flowText(root["trajectory"]);
    if (reuse) {
      scenario.checked_reference = checked->reference;
      scenario.checked_joint_trajectory = checked->joint_trajectory;
      scenario.initial.theta = scenario.trajectory->jointSpace()
                                   ? checked->joint_trajectory->startConfiguration()
                                   : checked->reference->initialConfiguration();
    } else if (scenario.trajectory) {
      // The path's geometry, its reach and its singularities (or the joint moves), before
      // anything is simulated.
      if (scenario.trajectory->jointSpace()) {
        scenario.checked_joint_trajectory =
            std::make_shared<const trajectory::JointTrajectory>(jointTrajectory(scenario));
        scenario.initial.theta = scenario.checked_joint_trajectory->startConfiguration();
      } else {
        scenario.checked_reference = std::make_shared<const trajectory::PathInverseKinematics>(
            trajectoryReference(scenario));
        scenario.initial.theta = scenario.checked_reference->initialConfiguration();
      }
    }
    // Clamped-mass modes, and the modal damping of every link, lump the distal load at the
    // run's initial configuration.
    if (std::any_of(
            scenario.arm.links.begin(), scenario.arm.links.end(), [](const LinkParameters& link) {
              return link.mode_shapes == ModeShapes::kClampedMass || link.modal_damping > 0.0;
            })) {
      scenario.arm.load_configuration.assign(
          scenario.initial.theta.data(),
          scenario.initial.theta.data() + scenario.initial.theta.size());
      scenario.checked_model = std::make_shared<const Model>(Model::build(scenario.arm));
    }
    try {
      checkShaper(reader, root["shaper"], scenario);
    } catch (const InputError& error) {
      const std::string message = error.what();
      throw InputError(message.rfind(source, 0) == 0 ? message : source + ": shaper: " + message);
    }
    if (scenario.initial.equilibrium && !scenario.control) {
      reader.fail("initial.equilibrium",
                  "a controller (or control.type: prescribed) to hold the arm: free joints have "
                  "no static equilibrium to start from");
    }
    scenario.warnings = meaningWarnings(root);
    materialWarnings(root, scenario.arm, scenario.warnings, scenario.implausible_inputs);
    return scenario;
  } catch (const YAML::Exception& error) {
    // A structural surprise yaml-cpp detected while we walked the tree (e.g. a map key that is
    // itself a map).
    std::ostringstream message;
    message << source << ": line " << error.mark.line + 1 << ": " << error.msg;
    throw InputError(message.str());
  }
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  return parseScenario(readFileCapped(path, "scenario file", "scenario"), path, overrides);
}

namespace {

trajectory::RigidArm rigidArm(const Scenario& scenario) {
  std::vector<double> lengths;
  for (const LinkParameters& link : scenario.arm.links) {
    lengths.push_back(link.length);
  }
  return trajectory::RigidArm(lengths);
}

std::string formatAngles(const Eigen::VectorXd& theta) {
  std::ostringstream out;
  out.precision(6);
  out << "[";
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    out << (i == 0 ? "" : ", ") << theta(i) * 180.0 / std::numbers::pi;
  }
  out << "] deg";
  return out.str();
}

}  // namespace

trajectory::PathInverseKinematics trajectoryReference(const Scenario& scenario) {
  if (scenario.checked_reference) {
    return *scenario.checked_reference;
  }
  const trajectory::RigidArm arm = rigidArm(scenario);
  trajectory::TrajectorySpec spec = *scenario.trajectory;
  const std::string key = scenario.source + ": trajectory";
  trajectory::ReachCheckOptions options;
  if (spec.start_theta.size() > 0) {
    // The given hub angles start the path: their tip must be the path's start (or is it).
    const Eigen::Vector2d tip = arm.tipPosition(spec.start_theta);
    if (!spec.start_given) {
      spec.start = tip;
    } else if ((tip - spec.start).norm() > 1e-6 * arm.reach()) {
      std::ostringstream message;
      message << key << ".start_theta: the tip of " << formatAngles(spec.start_theta) << " is at ("
              << tip.x() << ", " << tip.y() << ") m, not at trajectory.start (" << spec.start.x()
              << ", " << spec.start.y() << ") m";
      throw InputError(message.str());
    }
    if (arm.linkCount() == 2) {
      // Two links: the branch of the closed form is the one the given angles are on.
      spec.elbow = spec.start_theta(1) <= 0.0 ? trajectory::Elbow::kUp : trajectory::Elbow::kDown;
    }
    options.initial_seed = spec.start_theta;
  }
  return {trajectory::Trajectory(spec, key), arm, options};
}

trajectory::JointTrajectory jointTrajectory(const Scenario& scenario) {
  if (scenario.checked_joint_trajectory) {
    return *scenario.checked_joint_trajectory;
  }
  const trajectory::TrajectorySpec& spec = *scenario.trajectory;
  const std::string key = scenario.source + ": trajectory";
  Eigen::VectorXd start = spec.start_theta;
  if (start.size() == 0) {
    // The start from a tip point: the rigid arm's inverse kinematics on the elbow's branch.
    start = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(scenario.arm.links.size()));
    if (!rigidArm(scenario).initialConfiguration(spec.start, spec.elbow, start)) {
      throw InputError(key + ".start: the arm cannot reach this point");
    }
  }
  return {start, spec.segments, key};
}

shaping::ShaperSpec shaperSpec(const ShaperSettings& shaper, double frequency_hz,
                               double damping_ratio) {
  shaping::ShaperSpec spec;
  spec.type = shaper.type;
  spec.frequency_hz = frequency_hz;
  spec.damping_ratio = damping_ratio;
  spec.tolerance = shaper.tolerance;
  spec.band_low = shaper.band_low;
  spec.band_high = shaper.band_high;
  return spec;
}

void initialState(const Scenario& scenario, const Model& model, Eigen::VectorXd& q,
                  Eigen::VectorXd& v) {
  q = Eigen::VectorXd::Zero(model.coordinateCount());
  v = q;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const auto k = static_cast<std::size_t>(i);
    q(link.coordinate_offset) = scenario.initial.theta(i);
    v(link.coordinate_offset) = scenario.initial.dtheta(i);
    q.segment(link.coordinate_offset + 1, link.modes) = scenario.initial.deflection[k];
    v.segment(link.coordinate_offset + 1, link.modes) = scenario.initial.deflection_rate[k];
  }
}

}  // namespace flexarm
