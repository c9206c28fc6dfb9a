#include "flexarm/pipeline/figures.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "flexarm/common/format.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/pipeline/json_number.hpp"

namespace flexarm {
namespace {

using nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One declared figure and its values: a flat number per index (results.csv, study tables), or a
// flat text (results.csv), and its summary.json key(s) when it has them. A flat figure in
// summary.json without a writer of its own writes its number (null when not measured) under each
// expanded name.
struct Figure {
  FigureDescription description;
  double (*number)(const Summary& summary, std::size_t k) = nullptr;
  std::string (*words)(const Summary& summary) = nullptr;
  void (*json)(const Summary& summary, ordered_json& out) = nullptr;
};

std::vector<double> toList(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

// A per-link or per-segment entry of a vector, NaN beyond it.
double entry(const Eigen::VectorXd& values, std::size_t k) {
  return k < static_cast<std::size_t>(values.size()) ? values(static_cast<Eigen::Index>(k)) : kNaN;
}
template <class Member>
double segmentFigure(const Summary& summary, std::size_t k, Member member) {
  return k < summary.tracking.size() ? summary.tracking[k].*member : kNaN;
}
bool ran(const Summary& summary) {
  return summary.rows > 0;
}


ordered_json shaperJson(const ShaperFigures& shaper) {
  ordered_json out;
  out["type"] = shaper.type;
  if (!shaper.active()) {
    return out;
  }
  out["automatic"] = shaper.automatic;
  out["frequency_hz"] = shaper.frequency_hz;
  out["frequency_range_hz"] = {shaper.lowest_hz, shaper.highest_hz};
  out["damping_ratio"] = shaper.damping_ratio;
  out["impulses"] = shaper.impulses;
  out["length_s"] = shaper.length_s;
  out["delay_s"] = shaper.delay_s;
  out["modes"] = shaper.modes;
  out["scheme"] = shaper.scheme;
  out["space"] = shaper.space;
  out["added_motion_time"] = shaper.added_motion_time;
  out["part_frequencies_hz"] = shaper.part_frequencies_hz;
  return out;
}

ordered_json residualJson(const ResidualVibration& residual) {
  ordered_json out;
  out["measured"] = residual.measured;
  out["from_time"] = residual.from_time;
  // Not measured (the run ended before the command came to rest): null, never 0.
  if (residual.measured) {
    out["max_abs_tip_deflection"] = toList(residual.max_abs_tip_deflection);
    out["max_tip_distance"] = residual.max_tip_distance;
    out["tip_distance_at_rest"] = residual.tip_distance_at_rest;
  } else {
    out["max_abs_tip_deflection"] = nullptr;
    out["max_tip_distance"] = nullptr;
    out["tip_distance_at_rest"] = nullptr;
  }
  return out;
}

ordered_json trackingJson(const Summary& summary) {
  ordered_json segments = ordered_json::array();
  for (std::size_t k = 0; k < summary.tracking.size(); ++k) {
    const SegmentTracking& figures = summary.tracking[k];
    // A segment the run never reached has no figures: null (NaN dumps as null), never 0.
    segments.push_back(
        {{"index", k},
         {"type", summary.segment_types[k]},
         {"reached", !std::isnan(figures.max_error_time_aligned)},
         {"max_error_to_path", figures.max_error_to_path},
         {"max_error_time_aligned", figures.max_error_time_aligned},
         {"max_error_to_command", figures.max_error_to_command},
         {"command_max_deviation_from_path", figures.command_max_deviation_from_path}});
  }
  return {{"segments", segments}};
}

constexpr unsigned kBoth = kInSummary | kInSweep;

// The declarations, in the order of summary.json's keys and of results.csv's columns (the
// columns docs/interface.md fixes first, later ones appended).
const std::vector<Figure>& figures() {
  static const std::vector<Figure> kFigures = {
      {{{"index", "", "the run's index in the sweep (grid: row-major, the last key fastest)",
         kInSweep},
        "run",
        OutputIndex::kNone}},
      {{{"{parameter}", "", "the value of each swept key, the column named by its key path",
         kInSweep},
        "{parameter}",
        OutputIndex::kParameter}},
      {{{"complete", "", "whether the run reached its duration (1 or 0 in results.csv)", kBoth},
        "outcome",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return s.complete ? 1.0 : 0.0; },
       nullptr,
       [](const Summary& s, ordered_json& out) { out["complete"] = s.complete; }},
      {{{"time_reached", "s", "how far the run was simulated", kBoth},
        "simulated to",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return ran(s) ? s.time_reached : kNaN; }},
      {{{"max_abs_tip_deflection", "m", "the largest |tip deflection| of each link (a list)",
         kInSummary},
        "peak tip deflection",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         out["max_abs_tip_deflection"] = toList(s.max_abs_tip_deflection);
       }},
      {{{"max_abs_tip_deflection_{link}", "m", "the largest |u_i(L_i)| over the run", kBoth},
        "peak tip deflection {link}",
        OutputIndex::kLink},
       [](const Summary& s, std::size_t k) { return entry(s.max_abs_tip_deflection, k); }},
      {{{"max_abs_torque", "N m", "the largest |torque| of each joint (a list)", kInSummary},
        "peak torque",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         out["max_abs_torque"] = toList(s.max_abs_torque);
       }},
      {{{"final_theta", "rad", "the hub angles at the end of the run (a list)", kInSummary},
        "final theta",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) { out["final_theta"] = toList(s.final_theta); }},
      {{{"final_tip", "m", "the tip at the end of the run, [x, y]", kInSummary},
        "final tip",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         out["final_tip"] = {s.final_tip.x(), s.final_tip.y()};
       }},
      {{{"trajectory", "s",
         "with a trajectory: its unshaped duration, and motion_time (settle_time, its older key), "
         "when the shaped command comes to rest",
         kInSummary},
        "trajectory",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         if (s.has_trajectory) {
           out["trajectory"] = {{"duration", s.trajectory_duration},
                                {"settle_time", s.settle_time},
                                {"motion_time", s.settle_time}};
         }
       }},
      {{{"tracking", "m",
         "with a trajectory, per segment: whether it was reached, the largest error to the path, "
         "time-aligned and to the command, and the command's own deviation from the path",
         kInSummary},
        "tracking",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         if (s.has_trajectory) {
           out["tracking"] = trackingJson(s);
         }
       }},
      {{{"residual", "m",
         "with a trajectory: the vibration once the command rests (from_time on): peak |tip "
         "deflection| per link, the tip's largest distance from the end point and its distance "
         "when the command comes to rest; null when not measured",
         kInSummary},
        "residual",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         if (s.has_trajectory) {
           out["residual"] = residualJson(s.residual);
         }
       }},
      {{{"shaper", "",
         "with a trajectory: the shaper as designed (type, frequency and damping at the start and "
         "their range, impulses, length, centroid delay, modes, scheme, space, added motion time, "
         "the frequencies of each part)",
         kInSummary},
        "shaper",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         if (s.has_trajectory) {
           out["shaper"] = shaperJson(s.shaper);
         }
       }},
      {{{"rows", "", "output rows recorded", kInSummary}, "rows", OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) { out["rows"] = s.rows; }},
      {{{"integrator", "",
         "how the run was integrated: method, rtol, atol, steps, right-hand sides, Jacobians",
         kInSummary},
        "integrator",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         out["integrator"] = {{"method", nameOf(kIntegrationMethodNames, s.method)},
                              {"rtol", s.rtol},
                              {"atol", s.atol},
                              {"steps", s.steps},
                              {"rhs_evaluations", s.rhs_evaluations},
                              {"jacobian_evaluations", s.jacobian_evaluations}};
       }},
      {{{"max_error_time_aligned_{segment}", "m",
         "segment k's largest |tip - desired tip| at the same time (includes any shaper's delay)",
         kInSweep},
        "segment {segment} max error, time-aligned (includes the shaper's delay)",
        OutputIndex::kSegment},
       [](const Summary& s, std::size_t k) {
         return segmentFigure(s, k, &SegmentTracking::max_error_time_aligned);
       }},
      {{{"max_error_to_path_{segment}", "m",
         "segment k's largest distance from the tip to the path", kInSweep},
        "segment {segment} max error to path",
        OutputIndex::kSegment},
       [](const Summary& s, std::size_t k) {
         return segmentFigure(s, k, &SegmentTracking::max_error_to_path);
       }},
      {{{"residual_max_tip_distance", "m",
         "the tip's largest distance from the end point once the command rests", kInSweep},
        "residual tip motion",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return s.residual.measured ? s.residual.max_tip_distance : kNaN;
       }},
      {{{"residual_max_abs_tip_deflection_{link}", "m",
         "link i's largest |tip deflection| once the command rests", kInSweep},
        "residual tip deflection {link}",
        OutputIndex::kLink},
       [](const Summary& s, std::size_t k) {
         return s.residual.measured ? entry(s.residual.max_abs_tip_deflection, k) : kNaN;
       }},
      {{{"shaper_delay", "s", "the shaper's centroid delay (0 unshaped)", kInSweep},
        "shaper centroid delay",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return ran(s) ? (s.shaper.active() ? s.shaper.delay_s : 0.0) : kNaN;
       }},
      {{{"compute_seconds", "s", "wall time of the run in memory (files not included)", kBoth},
        "compute",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return s.compute_seconds; }},
      {{{"message", "", "why the run stopped early or was refused; absent or empty when complete",
         kBoth},
        "message",
        OutputIndex::kNone},
       nullptr,
       [](const Summary& s) { return s.complete ? std::string() : s.message; },
       [](const Summary& s, ordered_json& out) {
         if (!s.complete) {
           out["message"] = s.message;
         }
       }},
      {{{"shaper_frequency", "Hz", "the shaper's frequency at the start (empty unshaped)",
         kInSweep},
        "shaper frequency at start",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return s.shaper.active() ? s.shaper.frequency_hz : kNaN;
       }},
      {{{"shaper_damping", "1", "the shaper's damping ratio (empty unshaped)", kInSweep},
        "shaper damping",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return s.shaper.active() ? s.shaper.damping_ratio : kNaN;
       }},
      {{{"warnings", "",
         "findings about input that is probably not what was meant (a list; joined by \" | \" in "
         "results.csv)",
         kBoth},
        "warnings",
        OutputIndex::kNone},
       nullptr,
       [](const Summary& s) {
         std::string joined;
         for (std::size_t k = 0; k < s.warnings.size(); ++k) {
           joined += (k == 0 ? "" : " | ") + s.warnings[k];
         }
         return joined;
       },
       [](const Summary& s, ordered_json& out) { out["warnings"] = s.warnings; }},
      {{{"max_abs_torque_{joint}", "N m", "joint i's largest |torque|", kInSweep},
        "peak torque {joint}",
        OutputIndex::kJoint},
       [](const Summary& s, std::size_t k) { return entry(s.max_abs_torque, k); }},
      {{{"final_theta_{joint}", "rad", "joint i's hub angle at the end of the run", kInSweep},
        "final theta {joint}",
        OutputIndex::kJoint},
       [](const Summary& s, std::size_t k) { return entry(s.final_theta, k); }},
      {{{"max_error_to_command_{segment}", "m",
         "segment k's largest distance from the tip to the rigid tip of the command it was given",
         kInSweep},
        "segment {segment} max error to the command",
        OutputIndex::kSegment},
       [](const Summary& s, std::size_t k) {
         return segmentFigure(s, k, &SegmentTracking::max_error_to_command);
       }},
      {{{"command_max_deviation_from_path_{segment}", "m",
         "how far the command's own rigid tip strays from the path on segment k", kInSweep},
        "segment {segment} command's own max distance from the path",
        OutputIndex::kSegment},
       [](const Summary& s, std::size_t k) {
         return segmentFigure(s, k, &SegmentTracking::command_max_deviation_from_path);
       }},
      {{{"residual_tip_distance_at_rest", "m",
         "the tip's distance from the end point when the command comes to rest", kInSweep},
        "tip from the end point when the command stops",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return s.residual.measured ? s.residual.tip_distance_at_rest : kNaN;
       }},
      {{{"added_motion_time", "s",
         "how much later the shaped command comes to rest than the unshaped one (0 unshaped)",
         kInSweep},
        "added motion time",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) {
         return ran(s) ? (s.shaper.active() ? s.shaper.added_motion_time : 0.0) : kNaN;
       }},
      {{{"motion_time", "s", "when the (shaped) command comes to rest; with a trajectory",
         kInSweep},
        "motion time",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return s.has_trajectory ? s.settle_time : kNaN; }},
      {{{"settling_time", "s",
         "from when on the tip stays within metrics.settling_tolerance of its final point; null "
         "when it does not come to rest (summary.json's settling says why)",
         kBoth},
        "settling time",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return s.settling_time; }},
      {{{"settling", "m",
         "the settling time's tolerance, and the reason when there is no settling time",
         kInSummary},
        "settling",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         ordered_json settling = {{"tolerance", s.settling_tolerance}};
         if (std::isnan(s.settling_time)) {
           settling["reason"] = s.settling_note;
         }
         out["settling"] = settling;
       }},
      {{{"max_abs_root_moment", "N m", "the largest |bending moment| at each link's root (a list)",
         kInSummary},
        "peak root moment",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         out["max_abs_root_moment"] = toList(s.max_abs_root_moment);
       }},
      {{{"max_abs_root_moment_{link}", "N m", "link i's largest |bending moment| at its root",
         kInSweep},
        "peak root moment {link}",
        OutputIndex::kLink},
       [](const Summary& s, std::size_t k) { return entry(s.max_abs_root_moment, k); }},
      {{{"max_abs_root_strain", "1",
         "the largest |surface strain| at each link's root (a list; null where the thickness is "
         "not known)",
         kInSummary},
        "peak root strain",
        OutputIndex::kNone},
       nullptr,
       nullptr,
       [](const Summary& s, ordered_json& out) {
         ordered_json strains = ordered_json::array();
         for (Eigen::Index i = 0; i < s.max_abs_root_strain.size(); ++i) {
           strains.push_back(numberOrNull(s.max_abs_root_strain(i)));
         }
         out["max_abs_root_strain"] = strains;
       }},
      {{{"max_abs_root_strain_{link}", "1",
         "link i's largest |surface strain| at its root (empty where the thickness is not known)",
         kInSweep},
        "peak root strain {link}",
        OutputIndex::kLink},
       [](const Summary& s, std::size_t k) { return entry(s.max_abs_root_strain, k); }},
      {{{"within_model", "",
         "whether the run completed inside the model's range (small deflections and slopes, a "
         "torque not pinned at its limit; docs/model.md, \"Validity\"): 1 or 0 in results.csv",
         kBoth},
        "within the model",
        OutputIndex::kNone},
       [](const Summary& s, std::size_t) { return s.within_model ? 1.0 : 0.0; },
       nullptr,
       [](const Summary& s, ordered_json& out) { out["within_model"] = s.within_model; }},
  };
  return kFigures;
}

std::size_t countOf(OutputIndex index, const FigureLayout& layout) {
  switch (index) {
    case OutputIndex::kJoint:
    case OutputIndex::kLink:
      return layout.links;
    case OutputIndex::kSegment:
      return layout.segments;
    default:
      return 1;
  }
}

// The name (or label) with the index placeholder filled in by k + 1.
std::string filled(std::string_view pattern, std::size_t k) {
  const std::size_t open = pattern.find('{');
  if (open == std::string_view::npos) {
    return std::string(pattern);
  }
  const std::size_t close = pattern.find('}', open);
  return std::string(pattern.substr(0, open)) + std::to_string(k + 1) +
         std::string(pattern.substr(close + 1));
}

bool flat(const Figure& figure) {
  return figure.number != nullptr || figure.words != nullptr;
}

}  // namespace

std::vector<FigureDescription> figureDescriptions() {
  std::vector<FigureDescription> out;
  for (const Figure& figure : figures()) {
    out.push_back(figure.description);
  }
  return out;
}

std::vector<OutputDescription> outputDescriptions() {
  std::vector<OutputDescription> out;
  for (const RowOutput& output : rowOutputs()) {
    out.push_back(output.text);
  }
  for (const Figure& figure : figures()) {
    out.push_back(figure.description.text);
  }
  return out;
}

std::string summaryJson(const Summary& summary) {
  ordered_json out;
  const FigureLayout layout{static_cast<std::size_t>(summary.max_abs_tip_deflection.size()),
                            summary.tracking.size()};
  for (const Figure& figure : figures()) {
    if ((figure.description.text.places & kInSummary) == 0U) {
      continue;
    }
    if (figure.json != nullptr) {
      figure.json(summary, out);
      continue;
    }
    const std::size_t count = countOf(figure.description.index, layout);
    for (std::size_t k = 0; k < count; ++k) {
      out[filled(figure.description.text.name, k)] = numberOrNull(figure.number(summary, k));
    }
  }
  return out.dump(2) + "\n";
}

std::vector<std::string> sweepFigureHeader(const FigureLayout& layout) {
  std::vector<std::string> header;
  for (const Figure& figure : figures()) {
    if ((figure.description.text.places & kInSweep) == 0U || !flat(figure)) {
      continue;  // index and the swept keys are the sweep's own columns
    }
    const std::size_t count = countOf(figure.description.index, layout);
    for (std::size_t k = 0; k < count; ++k) {
      header.push_back(filled(figure.description.text.name, k));
    }
  }
  return header;
}

void appendSweepFigures(const Summary& summary, const FigureLayout& layout, std::string& line) {
  for (const Figure& figure : figures()) {
    if ((figure.description.text.places & kInSweep) == 0U || !flat(figure)) {
      continue;
    }
    const std::size_t count = countOf(figure.description.index, layout);
    for (std::size_t k = 0; k < count; ++k) {
      line += ',';
      if (figure.words != nullptr) {
        io::appendCsvText(line, figure.words(summary));
      } else if (const double value = figure.number(summary, k); std::isfinite(value)) {
        appendShortest(line, value);
      }
    }
  }
}

namespace {

struct FigureMatch {
  const Figure* figure = nullptr;
  std::size_t k = 0;
};

// The numeric figure a flat name stands for: its pattern with the placeholder filled in by a
// positive integer of at most 3 digits.
std::optional<FigureMatch> match(std::string_view name) {
  for (const Figure& figure : figures()) {
    if (figure.number == nullptr) {
      continue;
    }
    const std::string_view pattern = figure.description.text.name;
    const std::size_t open = pattern.find('{');
    if (open == std::string_view::npos) {
      if (name == pattern) {
        return FigureMatch{&figure, 0};
      }
      continue;
    }
    const std::string_view prefix = pattern.substr(0, open);
    const std::string_view suffix = pattern.substr(pattern.find('}', open) + 1);
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
        !name.ends_with(suffix)) {
      continue;
    }
    const std::string_view digits =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() <= 3 && digits.front() != '0' &&
        digits.find_first_not_of("0123456789") == std::string_view::npos) {
      return FigureMatch{&figure, std::stoul(std::string(digits)) - 1};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<FigureColumn> figureColumn(std::string_view name) {
  const std::optional<FigureMatch> found = match(name);
  if (!found) {
    return std::nullopt;
  }
  const FigureDescription& description = found->figure->description;
  return FigureColumn{std::string(name), filled(description.label, found->k),
                      std::string(description.text.unit)};
}

double figureValue(const Summary& summary, std::string_view name) {
  const std::optional<FigureMatch> found = match(name);
  return found ? found->figure->number(summary, found->k) : kNaN;
}

}  // namespace flexarm
