#include "flexarm/outputs/outputs.hpp"

#include <array>
#include <limits>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {

RowContext::RowContext(const Model& model)
    : model_(model),
      workspace_(model),
      deflections_(Eigen::VectorXd::Zero(model.linkCount())),
      moments_(Eigen::VectorXd::Zero(model.linkCount())),
      applied_(Eigen::VectorXd::Zero(model.coordinateCount())),
      accelerations_(Eigen::VectorXd::Zero(model.coordinateCount())) {}

void RowContext::set(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                     const Eigen::VectorXd& torques) {
  t_ = t;
  q_ = &q;
  v_ = &v;
  torques_ = &torques;
  has_tip_ = has_deflections_ = has_moments_ = has_accelerations_ = has_tip_acceleration_ = false;
}

void RowContext::setCommand(const Eigen::VectorXd& commanded_angles,
                            const Eigen::Vector2d& desired_tip) {
  commanded_ = &commanded_angles;
  desired_ = &desired_tip;
}

const Eigen::Vector2d& RowContext::tip() {
  if (!has_tip_) {
    tip_ = tipPosition(model_, workspace_, *q_);
    has_tip_ = true;
  }
  return tip_;
}

const Eigen::VectorXd& RowContext::tipDeflections() {
  if (!has_deflections_) {
    flexarm::tipDeflections(model_, *q_, deflections_);
    has_deflections_ = true;
  }
  return deflections_;
}

const Eigen::VectorXd& RowContext::rootMoments() {
  if (!has_moments_) {
    flexarm::rootMoments(model_, *q_, moments_);
    has_moments_ = true;
  }
  return moments_;
}

const Eigen::VectorXd& RowContext::accelerations() {
  if (!has_accelerations_) {
    const std::vector<int>& joints = model_.jointIndices();
    for (int i = 0; i < model_.linkCount(); ++i) {
      applied_(joints[static_cast<std::size_t>(i)]) = (*torques_)(i);
    }
    forwardDynamics(model_, workspace_, *q_, *v_, applied_);
    accelerations_ = workspace_.accelerations;
    has_accelerations_ = true;
  }
  return accelerations_;
}

const Eigen::Vector2d& RowContext::tipAcceleration() {
  if (!has_tip_acceleration_) {
    const Eigen::VectorXd& a = accelerations();
    tip_acceleration_ = flexarm::tipAcceleration(model_, workspace_, *q_, *v_, a);
    has_tip_acceleration_ = true;
  }
  return tip_acceleration_;
}

namespace {

// Which outputs a model and run have.
bool always(const Model& /*model*/, int /*link*/, bool /*with_command*/) {
  return true;
}
bool withCommand(const Model& /*model*/, int /*link*/, bool with_command) {
  return with_command;
}
bool withThickness(const Model& model, int link, bool /*with_command*/) {
  return model.link(link).parameters.thickness > 0.0;
}

int jointIndex(const Model& model, int joint) {
  return model.jointIndices()[static_cast<std::size_t>(joint)];
}

// w''(x) of link i: phi''(x)^T d at the root (station -1) or at a station.
double curvature(RowContext& context, int link, int station) {
  const LinkModel& model = context.model().link(link);
  const auto d = context.q().segment(model.coordinate_offset + 1, model.modes);
  return station < 0 ? model.root_curvature.dot(d) : model.station_curvature.col(station).dot(d);
}

// The declarations: timeseries.csv's columns in their order (docs/interface.md fixes the first
// ones; later outputs are appended).
const std::array<RowOutput, 18> kRowOutputs{{
    {{"t", "s", "time", kInTimeseries},
     OutputIndex::kNone,
     always,
     [](RowContext& c, int, int) { return c.time(); }},
    {{"theta_{joint}", "rad",
      "hub angle of joint i (theta_1 from the x axis, theta_i from the tangent at link i-1's tip)",
      kInTimeseries},
     OutputIndex::kJoint,
     always,
     [](RowContext& c, int joint, int) { return c.q()(jointIndex(c.model(), joint)); }},
    {{"dtheta_{joint}", "rad/s", "rate of theta_i", kInTimeseries},
     OutputIndex::kJoint,
     always,
     [](RowContext& c, int joint, int) { return c.v()(jointIndex(c.model(), joint)); }},
    {{"tip_deflection_{link}", "m", "u_i(L_i): link i's deflection at its tip, in its own frame",
      kInTimeseries},
     OutputIndex::kLink,
     always,
     [](RowContext& c, int link, int) { return c.tipDeflections()(link); }},
    {{"x", "m", "the last link's tip, deflection included: x", kInTimeseries},
     OutputIndex::kNone,
     always,
     [](RowContext& c, int, int) { return c.tip().x(); }},
    {{"y", "m", "the last link's tip, deflection included: y", kInTimeseries},
     OutputIndex::kNone,
     always,
     [](RowContext& c, int, int) { return c.tip().y(); }},
    {{"torque_{joint}", "N m", "the torque in effect at joint i", kInTimeseries},
     OutputIndex::kJoint,
     always,
     [](RowContext& c, int joint, int) { return c.torques()(joint); }},
    {{"x_ref", "m",
      "the desired tip (the unshaped path, or the rigid tip of the unshaped joint "
      "command): x; with a trajectory",
      kInTimeseries},
     OutputIndex::kNone,
     withCommand,
     [](RowContext& c, int, int) { return c.desiredTip().x(); }},
    {{"y_ref", "m", "the desired tip: y; with a trajectory", kInTimeseries},
     OutputIndex::kNone,
     withCommand,
     [](RowContext& c, int, int) { return c.desiredTip().y(); }},
    {{"theta_ref_{joint}", "rad",
      "the hub-angle command joint i's controller receives, after shaping; with a trajectory",
      kInTimeseries},
     OutputIndex::kJoint,
     withCommand,
     [](RowContext& c, int joint, int) { return c.commandedAngles()(joint); }},
    {{"d_{link}_{mode}", "m",
      "modal coordinate d_ij of link i's mode j (u_i(x) = sum_j phi_ij(x) d_ij)", kInTimeseries},
     OutputIndex::kLinkMode,
     always,
     [](RowContext& c, int link, int mode) {
       return c.q()(c.model().link(link).coordinate_offset + mode);
     }},
    {{"dd_{link}_{mode}", "m/s", "rate of d_ij", kInTimeseries},
     OutputIndex::kLinkMode,
     always,
     [](RowContext& c, int link, int mode) {
       return c.v()(c.model().link(link).coordinate_offset + mode);
     }},
    {{"root_moment_{link}", "N m",
      "bending moment at link i's root, EI w''(0) (positive when the link bends "
      "counter-clockwise)",
      kInTimeseries},
     OutputIndex::kLink,
     always,
     [](RowContext& c, int link, int) { return c.rootMoments()(link); }},
    {{"root_strain_{link}", "1",
      "surface strain at link i's root, (thickness / 2) w''(0): the fibre on the clockwise side "
      "(tension when the link bends counter-clockwise); where the thickness is known",
      kInTimeseries},
     OutputIndex::kLink,
     withThickness,
     [](RowContext& c, int link, int) {
       return 0.5 * c.model().link(link).parameters.thickness * curvature(c, link, -1);
     }},
    {{"moment_{link}_{station}", "N m",
      "bending moment EI w''(x) at station s of link i (arm.links[i].stations)", kInTimeseries},
     OutputIndex::kStation,
     always,
     [](RowContext& c, int link, int station) {
       return c.model().link(link).parameters.flexural_rigidity * curvature(c, link, station);
     }},
    {{"strain_{link}_{station}", "1",
      "surface strain (thickness / 2) w''(x) at station s of link i; where the thickness is known",
      kInTimeseries},
     OutputIndex::kStation,
     withThickness,
     [](RowContext& c, int link, int station) {
       return 0.5 * c.model().link(link).parameters.thickness * curvature(c, link, station);
     }},
    {{"tip_acceleration_x", "m/s^2",
      "the tip's acceleration in the world frame (kinematic, gravity not included): x",
      kInTimeseries},
     OutputIndex::kNone,
     always,
     [](RowContext& c, int, int) { return c.tipAcceleration().x(); }},
    {{"tip_acceleration_y", "m/s^2", "the tip's acceleration in the world frame: y", kInTimeseries},
     OutputIndex::kNone,
     always,
     [](RowContext& c, int, int) { return c.tipAcceleration().y(); }},
}};

// The name with its placeholders filled in: {joint} and {link} by link + 1, {mode} by item,
// {station} by item + 1.
std::string columnName(std::string_view pattern, int link, int item) {
  std::string name;
  for (std::size_t k = 0; k < pattern.size();) {
    if (pattern[k] != '{') {
      name += pattern[k++];
      continue;
    }
    const std::size_t close = pattern.find('}', k);
    const std::string_view placeholder = pattern.substr(k + 1, close - k - 1);
    if (placeholder == "joint" || placeholder == "link") {
      name += std::to_string(link + 1);
    } else if (placeholder == "mode") {
      name += std::to_string(item);
    } else {
      name += std::to_string(item + 1);
    }
    k = close + 1;
  }
  return name;
}

// Every column of one output for a model.
void expand(const RowOutput& output, const Model& model, bool with_command,
            std::vector<OutputColumn>& columns) {
  const auto add = [&](int link, int item) {
    columns.push_back({&output, link, item, columnName(output.text.name, link, item)});
  };
  const int links = model.linkCount();
  switch (output.index) {
    case OutputIndex::kNone:
      if (output.exists(model, 0, with_command)) {
        add(-1, -1);
      }
      break;
    case OutputIndex::kJoint:
    case OutputIndex::kLink:
      for (int i = 0; i < links; ++i) {
        if (output.exists(model, i, with_command)) {
          add(i, i);
        }
      }
      break;
    case OutputIndex::kLinkMode:
      for (int i = 0; i < links; ++i) {
        for (int j = 1; j <= model.link(i).modes && output.exists(model, i, with_command); ++j) {
          add(i, j);
        }
      }
      break;
    case OutputIndex::kStation:
      for (int i = 0; i < links; ++i) {
        const auto stations = static_cast<int>(model.link(i).parameters.stations.size());
        for (int s = 0; s < stations && output.exists(model, i, with_command); ++s) {
          add(i, s);
        }
      }
      break;
    case OutputIndex::kSegment:
    case OutputIndex::kParameter:
      break;  // not row outputs
  }
}

}  // namespace

std::span<const RowOutput> rowOutputs() {
  return kRowOutputs;
}

RowLayout::RowLayout(const Model& model, bool with_command) {
  for (const RowOutput& output : kRowOutputs) {
    expand(output, model, with_command, columns_);
  }
}

RowLayout::RowLayout(const Model& model, const std::vector<std::string>& names,
                     const std::string& key) {
  const RowLayout all(model, false);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const Eigen::Index found = all.find(names[k]);
    if (found < 0) {
      std::string known;
      for (const OutputColumn& column : all.columns()) {
        known += (known.empty() ? "" : ", ") + column.name;
      }
      throw InputError(key + "[" + std::to_string(k) +
                       "]: expected an output of this arm's rows (" + known + "), got '" +
                       names[k] + "'");
    }
    columns_.push_back(all.columns()[static_cast<std::size_t>(found)]);
  }
}

std::vector<std::string> RowLayout::header() const {
  std::vector<std::string> names;
  names.reserve(columns_.size());
  for (const OutputColumn& column : columns_) {
    names.push_back(column.name);
  }
  return names;
}

Eigen::Index RowLayout::find(std::string_view name) const {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k].name == name) {
      return static_cast<Eigen::Index>(k);
    }
  }
  return -1;
}

void RowLayout::evaluate(RowContext& context, double* row) const {
  for (const OutputColumn& column : columns_) {
    *row++ = column.output->value(context, column.link, column.item);
  }
}

}  // namespace flexarm
