#include "flexarm/studies/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexarm/shaping/designs.hpp"

namespace flexarm {
namespace {

using nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number to `digits` significant digits, or "—" for one not measured.
std::string format(double value, int digits = 4) {
  if (!std::isfinite(value)) {
    return "—";
  }
  std::ostringstream out;
  out.precision(digits);
  out << value;
  return out.str();
}

ordered_json cell(double value) {
  return std::isfinite(value) ? ordered_json(value) : ordered_json(nullptr);
}

double number(const ordered_json& value) {
  return value.is_number() ? value.get<double>() : kNaN;
}

// A figure of a run's summary by key path; NaN when the run or the figure is missing.
double figure(const ComparisonInputs& inputs, const std::string& run,
              std::initializer_list<const char*> path) {
  const auto found = inputs.summaries.find(run);
  if (found == inputs.summaries.end()) {
    return kNaN;
  }
  const ordered_json* node = &found->second;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) {
      return kNaN;
    }
    node = &(*node)[key];
  }
  return number(*node);
}

double segmentFigure(const ComparisonInputs& inputs, const std::string& run, std::size_t k,
                     const char* key) {
  const auto found = inputs.summaries.find(run);
  if (found == inputs.summaries.end() || !found->second.is_object()) {
    return kNaN;
  }
  const ordered_json& segments = found->second["tracking"]["segments"];
  return segments.is_array() && k < segments.size() ? number(segments[k][key]) : kNaN;
}

double peakDeflection(const ComparisonInputs& inputs, const std::string& run, std::size_t link) {
  const auto found = inputs.summaries.find(run);
  if (found == inputs.summaries.end() || !found->second.is_object()) {
    return kNaN;
  }
  const ordered_json& peaks = found->second["max_abs_tip_deflection"];
  return peaks.is_array() && link < peaks.size() ? number(peaks[link]) : kNaN;
}

double paperNumber(const PaperValues& paper, const std::string& study, const std::string& run,
                   const std::string& column) {
  const PaperFigure* value = paper.figure(study, run, column);
  return value != nullptr && value->number ? *value->number : kNaN;
}

ordered_json table(const std::string& title, std::initializer_list<const char*> columns) {
  ordered_json out;
  out["title"] = title;
  out["columns"] = ordered_json::array();
  for (const char* column : columns) {
    out["columns"].push_back(column);
  }
  out["rows"] = ordered_json::array();
  return out;
}

// 1/f² is convex in the payload mass m when the payload only adds mass (ω₁² is the minimum over
// x of xᵀKx / xᵀ(M₀ + m M_p)x, so 1/ω₁² is the maximum of functions affine in m). For masses 0,
// 25 and 100 g that makes R = [1/f²(100) − 1/f²(0)] / [1/f²(25) − 1/f²(0)] at least 4.
double convexityRatio(double f0, double f25, double f100) {
  const auto inverse = [](double f) { return 1.0 / (f * f); };
  return (inverse(f100) - inverse(f0)) / (inverse(f25) - inverse(f0));
}

ordered_json frequencyTable(const ComparisonInputs& inputs, const PaperValues& paper,
                            double& lowest_ratio, double& highest_ratio,
                            std::map<double, double>& largest_halved) {
  ordered_json out = table("The first closed-loop frequency against the paper's Table 1",
                           {"payload [g]", "point", "flexarm [Hz]", "paper [Hz]", "paper / flexarm",
                            "paper / 2 [Hz]", "flexarm vs paper / 2 [%]"});
  lowest_ratio = std::numeric_limits<double>::infinity();
  highest_ratio = 0.0;
  for (const PaperFrequencies& row : paper.frequencies) {
    const auto found = inputs.frequencies_hz.find(row.payload_g);
    for (std::size_t k = 0; k < row.hz.size() && k < paper.points.size(); ++k) {
      const double ours = found != inputs.frequencies_hz.end() && k < found->second.size()
                              ? found->second[k]
                              : kNaN;
      const double ratio = row.hz[k] / ours;
      const double halved = 0.5 * row.hz[k];
      const double difference = 100.0 * (ours - halved) / halved;
      if (std::isfinite(ratio)) {
        lowest_ratio = std::min(lowest_ratio, ratio);
        highest_ratio = std::max(highest_ratio, ratio);
        largest_halved[row.payload_g] =
            std::max(largest_halved[row.payload_g], std::abs(difference));
      }
      out["rows"].push_back({row.payload_g, paper.points[k], cell(ours), row.hz[k], cell(ratio),
                             halved, cell(difference)});
    }
  }
  return out;
}

}  // namespace

ordered_json paperComparison(const ComparisonInputs& inputs, const PaperValues& paper) {
  ordered_json out;
  out["name"] = "paper_comparison";
  out["title"] = "Where flexarm and the paper differ, and why";
  out["kind"] = "comparison";
  out["runs"] = ordered_json::array();
  out["tables"] = ordered_json::array();
  std::ostringstream text;
  text << "Every number of the paper stands beside flexarm's in the tables above. Where they "
          "differ, this section sets out what flexarm computes about the difference: its modal "
          "analysis, its shaper designs and runs made for the purpose (studies 9 to 11). The "
          "model is not tuned to the paper anywhere; its checks are the exact solutions, "
          "conservation laws and independent formulations of the tests (docs/model.md).";

  // 1. The frequencies, and the ω/π reading.
  double lowest = kNaN;
  double highest = kNaN;
  std::map<double, double> halved;  // payload g -> the largest |flexarm vs paper / 2| [%]
  ordered_json frequencies = frequencyTable(inputs, paper, lowest, highest, halved);
  {
    std::ostringstream note;
    if (std::isfinite(highest) && highest > 0.0) {
      note << "The paper's frequencies are " << format(lowest, 3) << " to " << format(highest, 3)
           << " times flexarm's, at every point and payload. flexarm's first mode is checked "
              "independently: each link's clamped–free frequencies against the Euler–Bernoulli "
              "closed form, and the whole arm's equations against a literal transcription of the "
              "paper's DeNOC matrices (tests/model, tests/dynamics). Were the paper's values "
              "ω/π, twice the frequency in Hz, quoted as Hz, their halves would agree with "
              "flexarm's without payload to within "
           << format(halved[0.0], 2) << " % at every point;";
      for (const auto& [payload, largest] : halved) {
        if (payload > 0.0) {
          note << " with " << format(payload, 3) << " g to within " << format(largest, 2) << " %;";
        }
      }
      note << " the payloads part because the paper's frequencies fall too little with the "
              "payload (the payload trend below). That reading fits the unloaded frequencies, "
              "the deflections and the delay best.";
    } else {
      note << "The frequency study did not run (flexarm reproduce --only).";
    }
    frequencies["note"] = note.str();
  }
  out["tables"].push_back(frequencies);

  // 2. The time delay.
  {
    const double damping = paper.shaper_damping_ratio.value_or(0.025);
    const PaperFrequencies* unloaded = paper.frequenciesFor(0.0);
    const double p1 = unloaded != nullptr && !unloaded->hz.empty() ? unloaded->hz[0] : kNaN;
    const double p3 = unloaded != nullptr && unloaded->hz.size() > 2 ? unloaded->hz[2] : kNaN;
    const double first =
        std::isfinite(p1) ? shaping::designShaper("zvdd", p1, damping).length() : kNaN;
    const double second =
        std::isfinite(p3) ? shaping::designShaper("zvdd", p3, damping).length() : kNaN;
    ordered_json delay = table("The paper's time delay is two ZVDD lengths", {"quantity", "[s]"});
    delay["rows"].push_back({"ZVDD length at the paper's P1, " + format(p1, 5) + " Hz, ζ " +
                                 format(damping, 3) + " (1.5 damped periods)",
                             cell(first)});
    delay["rows"].push_back(
        {"ZVDD length at the paper's P3, " + format(p3, 5) + " Hz, ζ " + format(damping, 3),
         cell(second)});
    delay["rows"].push_back({"their sum", cell(first + second)});
    delay["rows"].push_back(
        {"the paper's \"time delay\"", cell(paper.time_delay_s.value_or(kNaN))});
    const double reproduced =
        figure(inputs, "paper_shaper/papers_zvdd", {"shaper", "added_motion_time"});
    delay["rows"].push_back(
        {"added motion time of the paper's procedure on flexarm's arm (study 9)",
         cell(reproduced)});
    const double tuned =
        figure(inputs, "semicircle/flexible_zvdd", {"shaper", "added_motion_time"});
    delay["rows"].push_back(
        {"added motion time of flexarm's tuned ZVDD, overlapped (study 2)", cell(tuned)});
    std::ostringstream note;
    note << "To four digits the paper's delay is the sum of two ZVDD lengths at its own P1 and P3 "
            "frequencies ("
         << format(first, 4) << " + " << format(second, 4) << " = " << format(first + second, 4)
         << " s): its shaper was designed for Table 1's frequencies, the arc and the line shaped "
            "one after the other. flexarm's sequential scheme with those frequencies (study 9) "
            "ends the motion "
         << format(reproduced, 4) << " s later. A ZVDD tuned to flexarm's arm at P1 is "
         << format(figure(inputs, "semicircle/flexible_zvdd", {"shaper", "length_s"}), 3)
         << " s long, 1.5 periods of its "
         << format(figure(inputs, "semicircle/flexible_zvdd", {"shaper", "frequency_hz"}), 4)
         << " Hz mode: nearly twice the paper's shaper for P1.";
    delay["note"] = note.str();
    out["tables"].push_back(delay);
  }

  // 3. The payload trend.
  {
    ordered_json convexity =
        table("The payload trend: R = [1/f²(100 g) − 1/f²(0)] / [1/f²(25 g) − 1/f²(0)]",
              {"point", "flexarm", "paper"});
    const auto ours = [&](double payload_g, std::size_t k) {
      const auto found = inputs.frequencies_hz.find(payload_g);
      return found != inputs.frequencies_hz.end() && k < found->second.size() ? found->second[k]
                                                                              : kNaN;
    };
    const PaperFrequencies* p0 = paper.frequenciesFor(0.0);
    const PaperFrequencies* p25 = paper.frequenciesFor(25.0);
    const PaperFrequencies* p100 = paper.frequenciesFor(100.0);
    double smallest_ours = std::numeric_limits<double>::infinity();
    double largest_paper = 0.0;
    for (std::size_t k = 0; k < paper.points.size(); ++k) {
      const double flexarm = convexityRatio(ours(0.0, k), ours(25.0, k), ours(100.0, k));
      const double theirs = p0 != nullptr && p25 != nullptr && p100 != nullptr
                                ? convexityRatio(p0->hz[k], p25->hz[k], p100->hz[k])
                                : kNaN;
      if (std::isfinite(flexarm)) {
        smallest_ours = std::min(smallest_ours, flexarm);
      }
      if (std::isfinite(theirs)) {
        largest_paper = std::max(largest_paper, theirs);
      }
      convexity["rows"].push_back({paper.points[k], cell(flexarm), cell(theirs)});
    }
    std::ostringstream note;
    note << "A payload that only adds mass at the tip makes 1/f₁² convex in its mass m: "
            "ω₁²(m) is the least of the Rayleigh quotients xᵀKx / xᵀ(M₀ + m M_p)x, so 1/ω₁² is "
            "the largest of functions affine in m. For 0, 25 and 100 g convexity gives R ≥ 4. "
            "flexarm's R is "
         << format(smallest_ours, 3) << " or more; the paper's is at most "
         << format(largest_paper, 3)
         << ". No arm that carries its payload as a tip mass can give Table 1's payload trend, "
            "whatever its stiffness: the paper's frequencies fall too little from 25 to 100 g. "
            "This difference flexarm cannot explain.";
    convexity["note"] = note.str();
    out["tables"].push_back(convexity);
  }

  // 4. Arms that vibrate at the paper's frequencies.
  {
    ordered_json arms = table("Arms that vibrate at the paper's frequencies (study 10)",
                              {"arm", "first mode at P1 [Hz]", "peak u₁(L₁), unshaped [mm]",
                               "peak u₁(L₁), ZVDD [mm]", "the paper's [mm]"});
    const double paper_unshaped = paperNumber(paper, "semicircle", "flexible", "max_abs_tip_deflection_1");
    const double paper_shaped = paperNumber(paper, "semicircle", "flexible_zvdd", "max_abs_tip_deflection_1");
    const std::string paper_text = format(paper_unshaped) + " → " + format(paper_shaped);
    const auto row = [&](const std::string& label, const std::string& unshaped,
                         const std::string& shaped) {
      arms["rows"].push_back({label, cell(figure(inputs, shaped, {"shaper", "frequency_hz"})),
                              cell(1e3 * peakDeflection(inputs, unshaped, 0)),
                              cell(1e3 * peakDeflection(inputs, shaped, 0)), paper_text});
    };
    row("the stated arm (2 mm strip, 210 GPa)", "semicircle/flexible", "semicircle/flexible_zvdd");
    row("E × 4.3738 (f₁ at P1 = the paper's 3.6139 Hz)", "calibrated/calibrated",
        "calibrated/calibrated_zvdd");
    row("a 4 mm strip", "calibrated/strip_4mm", "calibrated/strip_4mm_zvdd");
    std::ostringstream note;
    note << "An arm stiff enough to have the paper's first frequency deflects "
         << format(1e3 * peakDeflection(inputs, "calibrated/calibrated", 0), 3)
         << " mm on the paper's task, not the paper's " << format(paper_unshaped)
         << " mm; flexarm's stated arm deflects "
         << format(1e3 * peakDeflection(inputs, "semicircle/flexible", 0), 4) << " mm, "
         << format(
                100.0 *
                    (peakDeflection(inputs, "semicircle/flexible", 0) * 1e3 / paper_unshaped - 1.0),
                2)
         << " % more than the paper's. The paper's deflections belong to an arm about as soft as "
            "the one it states, whose first mode is near 1.8 Hz, which is what the ω/π reading of "
            "its frequencies says too.";
    arms["note"] = note.str();
    out["tables"].push_back(arms);
  }

  // 5. Why shaping does not cut flexarm's error to the path.
  {
    ordered_json shaping =
        table("Shaping and the error to the path, on the arc (studies 2, 9 and 11)",
              {"command", "tip to the path [mm]", "tip to the command [mm]",
               "the command's own distance from the path [mm]", "residual tip motion [mm]",
               "added motion time [s]"});
    struct Case {
      const char* label;
      const char* run;
    };
    const Case cases[] = {{"unshaped", "semicircle/flexible"},
                          {"flexarm's tuned ZVDD, joint space", "semicircle/flexible_zvdd"},
                          {"the paper's ZVDD, joint space", "paper_shaper/papers_zvdd"},
                          {"flexarm's tuned ZVDD, path space", "path_shaping/semicircle_path"}};
    for (const Case& c : cases) {
      shaping["rows"].push_back(
          {c.label, cell(1e3 * segmentFigure(inputs, c.run, 0, "max_error_to_path")),
           cell(1e3 * segmentFigure(inputs, c.run, 0, "max_error_to_command")),
           cell(1e3 * segmentFigure(inputs, c.run, 0, "command_max_deviation_from_path")),
           cell(1e3 * figure(inputs, c.run, {"residual", "max_tip_distance"})),
           cell(figure(inputs, c.run, {"shaper", "added_motion_time"}))});
    }
    const double unshaped = segmentFigure(inputs, "semicircle/flexible", 0, "max_error_to_command");
    const double shaped =
        segmentFigure(inputs, "semicircle/flexible_zvdd", 0, "max_error_to_command");
    std::ostringstream note;
    note << "Convolving the hub-angle command with the tuned ZVDD (about 0.7 s long) averages "
            "configurations up to 0.7 s apart, and the command's own rigid tip cuts "
         << format(1e3 * segmentFigure(inputs, "semicircle/flexible_zvdd", 0,
                                       "command_max_deviation_from_path"),
                   3)
         << " mm inside the arc. The tip follows that command better than the unshaped one (its "
            "error to the command falls from "
         << format(1e3 * unshaped, 3) << " to " << format(1e3 * shaped, 3) << " mm, by "
         << format(100.0 * (1.0 - shaped / unshaped), 2)
         << " %), but the command is off the path. The paper's shorter shaper cuts only "
         << format(1e3 * segmentFigure(inputs, "paper_shaper/papers_zvdd", 0,
                                       "command_max_deviation_from_path"),
                   2)
         << " mm, which is why its error to the path falls; it leaves "
         << format(
                1e3 * figure(inputs, "paper_shaper/papers_zvdd", {"residual", "max_tip_distance"}),
                3)
         << " mm of residual motion against the tuned shaper's "
         << format(
                1e3 * figure(inputs, "semicircle/flexible_zvdd", {"residual", "max_tip_distance"}),
                3)
         << " mm. Shaping the path's timing instead (shaper.space: path) keeps the command on the "
            "path.";
    shaping["note"] = note.str();
    out["tables"].push_back(shaping);
  }

  // What is left unexplained.
  {
    ordered_json open = table("What flexarm cannot explain",
                              {"figure", "the paper's", "flexarm's", "why it is left open"});
    const double link2_0g = paperNumber(paper, "payloads", "flexible_zvdd_0g", "max_abs_tip_deflection_2");
    const double link2_25g = paperNumber(paper, "payloads", "flexible_zvdd_25g", "max_abs_tip_deflection_2");
    open["rows"].push_back(
        {"the payload trend R at P1",
         cell(convexityRatio(
             paper.frequenciesFor(0.0) != nullptr ? paper.frequenciesFor(0.0)->hz.at(0) : kNaN,
             paper.frequenciesFor(25.0) != nullptr ? paper.frequenciesFor(25.0)->hz.at(0) : kNaN,
             paper.frequenciesFor(100.0) != nullptr ? paper.frequenciesFor(100.0)->hz.at(0)
                                                    : kNaN)),
         "≥ 4 (convexity)",
         "no tip mass on any arm gives R < 4; the paper does not say how its frequencies were "
         "computed"});
    open["rows"].push_back({"shaped peak u₂(L₂) at 25 g [mm]", cell(link2_25g),
                            cell(1e3 * peakDeflection(inputs, "payloads/flexible_zvdd_25g", 1)),
                            "the paper's four digits repeat its 0 g value (" + format(link2_0g) +
                                "): a transcription, most likely"});
    const double their_peak = paperNumber(paper, "semicircle", "flexible", "max_abs_tip_deflection_1");
    const double our_peak = 1e3 * peakDeflection(inputs, "semicircle/flexible", 0);
    open["rows"].push_back(
        {"unshaped peak u₁(L₁) at 0 g [mm]", cell(their_peak), cell(our_peak),
         "the unloaded frequencies agree under the ω/π reading, the deflections only to " +
             format(100.0 * std::abs(our_peak / their_peak - 1.0), 2) +
             " %; the paper gives neither its integrator, its tolerances nor any structural "
             "damping"});
    open["rows"].push_back(
        {"the tracking error", "“between desired and obtained trajectory”",
         "set beside the tip's distance to the path",
         "not defined in the paper; the distance to the path is the reading under which a "
         "shaper with a delay can lower it"});
    open["rows"].push_back({"the B-splines' control points", "in a figure only",
                            "study 5's own (docs/studies.md)",
                            "no numbers given, so study 5 cannot be the paper's paths"});
    out["tables"].push_back(open);
  }
  out["text"] = text.str();
  return out;
}

}  // namespace flexarm
