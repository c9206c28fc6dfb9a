#include "flexarm/pipeline/modes_report.hpp"

#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "flexarm/common/names.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/modal/modal.hpp"

namespace flexarm {
namespace {

using nlohmann::ordered_json;

ordered_json modeJson(const Mode& mode) {
  return {{"frequency_hz", mode.frequency_hz},
          {"damping_ratio", mode.damping_ratio},
          {"elastic_energy_fraction", mode.elastic_energy_fraction},
          {"character", isLinkMode(mode) ? "link" : "joint"}};
}

ordered_json modesJson(const ModalAnalysis& analysis, const Eigen::VectorXd& angles,
                       const char* joints) {
  ordered_json out;
  out["joints"] = joints;
  out["modes"] = ordered_json::array();
  for (const Mode& mode : analysis.modes) {
    out["modes"].push_back(modeJson(mode));
  }
  out["real_eigenvalues"] = analysis.real_eigenvalues;
  out["theta"] = std::vector<double>(angles.data(), angles.data() + angles.size());
  return out;
}

// The analysis a scenario's controller implies: its law's linear feedback (PD's gains as joint
// stiffness and damping, the deflection gains of pd_deflection, the LQR gain designed where the
// controller designs it, the run's initial hub angles), or, without a feedback law (no control,
// or prescribed joints), every joint held where it is.
struct Analysed {
  ModalAnalysis analysis;
  const char* joints = "held";
};

Analysed analyse(const Scenario& scenario, const Model& model, const Eigen::VectorXd& angles) {
  Workspace workspace(model);
  const bool feedback_law = scenario.control && scenario.control->law != ControlLaw::kPrescribed;
  if (!feedback_law) {
    return {rotatingModes(model, workspace, angles, 0.0), "held"};
  }
  const JointFeedback feedback = linearFeedback(model, *scenario.control, scenario.initial.theta);
  return {feedbackModes(model, workspace, angles, feedback), "closed_loop"};
}

// The held and the closed-loop frequencies with 1 to 8 modes on every flexible link, for each
// family of assumed modes: how many a result needs (docs/model.md, "How many modes").
ordered_json convergenceJson(const Scenario& scenario, const Eigen::VectorXd& angles) {
  ordered_json rows = ordered_json::array();
  for (const ModeShapes family : {ModeShapes::kClampedFree, ModeShapes::kClampedMass}) {
    for (int modes = 1; modes <= kConvergenceMaxModes; ++modes) {
      ArmParameters arm = scenario.arm;
      for (LinkParameters& link : arm.links) {
        if (link.modes > 0) {
          link.modes = modes;
          link.mode_shapes = family;
        }
      }
      arm.load_configuration.assign(angles.data(), angles.data() + angles.size());
      const Model model = Model::build(arm);
      Workspace workspace(model);
      ordered_json row;
      row["mode_shapes"] = std::string(nameOf(kModeShapesNames, family));
      row["modes_per_link"] = modes;
      const Eigen::VectorXd held =
          clampedFrequencies(model, workspace, angles) / (2.0 * std::numbers::pi);
      row["held_hz"] = std::vector<double>(held.data(), held.data() + held.size());
      if (scenario.control && scenario.control->law != ControlLaw::kPrescribed) {
        const Analysed closed = analyse(scenario, model, angles);
        ordered_json loop = ordered_json::array();
        for (const Mode& mode : closed.analysis.modes) {
          loop.push_back(modeJson(mode));
        }
        row["closed_loop"] = loop;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace

std::string modesReport(const Scenario& scenario, const Model& model, const Eigen::VectorXd& angles,
                        std::optional<double> hub_rate, bool convergence, int indent) {
  if (hub_rate) {
    Workspace workspace(model);
    ordered_json out =
        modesJson(rotatingModes(model, workspace, angles, *hub_rate), angles, "held");
    out["hub_rate"] = *hub_rate;
    out["geometric_stiffening"] = model.geometricStiffening();
    return out.dump(indent);
  }
  const Analysed analysed = analyse(scenario, model, angles);
  ordered_json out = modesJson(analysed.analysis, angles, analysed.joints);
  if (convergence) {
    out["convergence"] = convergenceJson(scenario, angles);
  }
  return out.dump(indent);
}

}  // namespace flexarm
