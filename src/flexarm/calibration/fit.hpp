#pragma once
// Calibration of a scenario's physical parameters to measured data (`flexarm fit`, fa.fit;
// docs/calibration.md): weighted least squares of the run against a measured time series at the
// measured times, and/or of the arm's natural frequencies against measured ones, by
// Levenberg–Marquardt on the exact sensitivities (calibration/sensitivities.hpp), within the
// parameters' physical bounds; the fitted values with their standard deviations and correlations,
// and what the data cannot separate.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// A measured time series: MEASURED.csv's `t` and the timeseries.csv columns it has.
struct MeasuredSeries {
  std::string source;  // the file, for messages
  Eigen::VectorXd t;   // s, strictly increasing
  std::vector<std::string> columns;
  Eigen::MatrixXd values;  // (t.size(), columns.size())
};

/// Reads MEASURED.csv: a header line of names, a `t` column, then rows of numbers (lines starting
/// with '#' are comments). Throws flexarm::InputError "FILE: ..." for a file without `t`, a cell
/// that is not a number (NaN and empty cells included), times that do not increase strictly, a
/// column named twice, or no data rows.
MeasuredSeries readMeasuredSeries(const std::string& path);
/// The same from text (`source` names it in messages).
MeasuredSeries parseMeasuredSeries(const std::string& text, const std::string& source);

/// One measured natural frequency: the arm at rest in a configuration, with a payload, its
/// joints held fixed (`held`: a hammer test of the clamped arm) or under the scenario's law
/// (`closed_loop`: the paper's Table 1).
struct MeasuredFrequency {
  bool closed_loop = true;
  Eigen::VectorXd theta;          // rad, one per joint
  std::optional<double> payload;  // kg; absent: the scenario's
  int mode = 1;                   // 1 the lowest (of the held arm's, or of the closed loop's)
  double frequency_hz = 0.0;
  std::optional<double> sigma_hz;  // its standard deviation; absent: estimated from the fit
  std::string label;               // a name for the configuration (P1, ...), or empty
  int line = 0;                    // in the file, for messages
};

/// Reads a frequencies file: CSV with a header naming `frequency_hz` and `mode`, the
/// configuration as `theta_1` ... `theta_N` (rad), `theta_deg_1` ... (degrees) or `tip_x, tip_y`
/// (m, through the inverse kinematics on the scenario's elbow, up by default), and optionally
/// `joints` (held or closed_loop, the default), `payload` (kg), `sigma_hz` and `label` (a name of
/// the configuration, text). Throws
/// flexarm::InputError "FILE: line N: COLUMN: expected ..., got ...".
std::vector<MeasuredFrequency> readMeasuredFrequencies(const std::string& path,
                                                       const Scenario& scenario);
std::vector<MeasuredFrequency> parseMeasuredFrequencies(const std::string& text,
                                                        const std::string& source,
                                                        const Scenario& scenario);

/// The model's natural frequency for a measured one (Hz): the scenario's arm with the row's
/// payload, at rest at its configuration, joints held (the clamped arm's undamped frequencies,
/// without gravity) or under the scenario's law (its linear feedback; the modes' frequencies
/// |lambda| / 2 pi); NaN when the arm has no such mode.
double naturalFrequency(const Scenario& scenario, const MeasuredFrequency& measured);

/// The loosest simulation.rtol a time series is fitted at (a looser scenario's is tightened to it,
/// atol alike, and fitted.yaml says so).
inline constexpr double kFitMaxRtol = 1e-7;

struct FitOptions {
  std::vector<std::string> parameters;  // differentiable keys (differentiableKeyPatterns())
  std::map<std::string, double> sigma;  // a column's (or "frequency_hz"'s) noise, its unit
  int max_iterations = 200;             // Levenberg–Marquardt iterations, over all rounds
  /// Converged when a step changes no parameter by more than this, relative to its scale.
  double step_tolerance = 1e-7;
};

struct FittedParameter {
  std::string key;
  double initial = 0.0;
  double value = 0.0;
  double std = 0.0;       // one standard deviation; NaN when the data cannot determine it
  bool at_bound = false;  // held at its physical bound (std then NaN)
};

/// A combination of parameters the data determine while the parameters alone are not: the
/// product prod_k p_k^exponent_k, its relative standard deviation, and the direction not seen.
struct IdentifiedCombination {
  std::vector<std::string> keys;
  std::vector<double> exponents;
  double relative_std = 0.0;
  double correlation = 0.0;  // of the pair, when two
  std::string text;          // one sentence
};

/// A measured frequency beside the fitted model's (fit.json "frequencies").
struct FrequencyResidual {
  int line = 0;  // in the frequencies file
  double measured_hz = 0.0;
  double model_hz = 0.0;
};

struct FitReport {
  std::vector<FittedParameter> parameters;
  std::vector<FrequencyResidual> frequencies;  // with --frequencies: each row, fitted
  Eigen::MatrixXd correlation;                 // of the parameters, NaN rows for those at bounds
  std::map<std::string, double> residual_rms;  // per measured column, and "frequency_hz"
  std::map<std::string, double> sigma;         // the noise levels used (given or estimated)
  std::map<std::string, bool> sigma_estimated;
  bool converged = false;
  std::string message;  // why it stopped
  int iterations = 0;
  int runs = 0;       // simulations (with sensitivities) and frequency evaluations
  double cost = 0.0;  // the weighted sum of squared residuals / 2 at the end
  long measurements = 0;
  double rtol = 0.0;  // the integration tolerance the time series was fitted at
  std::vector<IdentifiedCombination> unidentified;  // parameters the data cannot separate
  /// The fitted scenario (runnable as is: the scenario's text with the fitted keys set).
  std::string fitted_yaml;
  /// With a time series: the fitted run.
  std::optional<Result> fitted_run;
  /// What the fitted model means for a shaper (docs/calibration.md, "Identify, then shape"):
  /// the first closed-loop link mode at the start before and after, and with an active shaper,
  /// the residual vibration on the fitted arm of the command the nominal model shaped and of the
  /// one shaped for the fitted arm (NaN without a shaper or a trajectory).
  double nominal_first_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  double fitted_first_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  double residual_nominal_shaper = std::numeric_limits<double>::quiet_NaN();  // m
  double residual_fitted_shaper = std::numeric_limits<double>::quiet_NaN();   // m
  double compute_seconds = 0.0;
};

/// Fits options.parameters of the scenario `text` (with `overrides`) to `series` and/or
/// `frequencies` (at least one). Bad input (a key that cannot be differentiated, a column that
/// is no output of the run, data beyond the run's duration, fewer measurements than parameters, a
/// sigma for a column not measured) throws flexarm::InputError before anything is fitted. A fit
/// that does not converge returns converged false with the reason.
FitReport fitScenario(const ScenarioText& text, const std::vector<ScenarioOverride>& overrides,
                      const MeasuredSeries* series,
                      const std::vector<MeasuredFrequency>* frequencies, const FitOptions& options);

/// fit.json's text (docs/interface.md, "Calibration"); `data_source` is the measured series' file
/// (empty for none).
std::string fitJson(const FitReport& report, const std::string& scenario_source,
                    const std::string& data_source = {});

}  // namespace flexarm
