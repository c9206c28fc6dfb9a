#include "flexarm/shaping/designs.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/shaping/matrix_game.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::shaping {
namespace {

constexpr double kPi = std::numbers::pi;

void checkFrequency(double frequency_hz) {
  // The bounds keep 2 pi f and the times 1 / (2 pi f) finite normal numbers.
  if (!(frequency_hz >= kMinFrequencyHz && frequency_hz <= kMaxFrequencyHz)) {
    throw InputError("shaper frequency: expected a frequency > 0 Hz (from 1e-300 to 1e+300), got " +
                     formatSignificant(frequency_hz, 10));
  }
}

void checkDamping(double damping_ratio) {
  if (!(damping_ratio >= 0.0 && damping_ratio < 1.0)) {
    throw InputError("shaper damping: expected a damping ratio in [0, 1), got " +
                     formatSignificant(damping_ratio, 10));
  }
}

void checkTolerance(double tolerance) {
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw InputError("shaper tolerance: expected a vibration tolerance in (0, 1), got " +
                     formatSignificant(tolerance, 10));
  }
}

double angularFrequency(double frequency_hz) {
  return 2.0 * kPi * frequency_hz;
}

// ---- ZV-D^k and MZV: closed forms, normalised (w = 1 rad/s) ----------------------------------

Shaper normalisedZvdk(unsigned derivative_order, double zeta) {
  // Half a damped period apart; the damping factor M per half period makes every impulse's
  // vibration phasor the same length once decayed, so (1 + M e^{j pi s})^{k+1} has a (k+1)-fold
  // zero at the mode: V and its first k derivatives vanish (Singer & Seering 1990; eq. 15 k = 2).
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double decay = std::exp(-zeta * kPi / root);
  const double half_period = kPi / root;
  const unsigned count = derivative_order + 2;
  Shaper sequence;
  double binomial = 1.0;
  double power = 1.0;
  for (unsigned i = 0; i < count; ++i) {
    sequence.amplitudes.push_back(binomial * power);
    sequence.times.push_back(half_period * i);
    binomial = binomial * (count - 1 - i) / (i + 1);
    power *= decay;
  }
  return sequence.normalised();
}

Shaper normalisedMzv(double zeta) {
  // Vector diagram (Singhose, Seering & Singer 1994): phasors at 0, 135 and 270 degrees of the
  // damped period cancel with lengths (1/sqrt 2, 1, 1/sqrt 2) relative to the middle one.
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double spacing = 0.75 * kPi / root;  // 3/8 of the damped period
  const double decay = std::exp(-zeta * spacing);
  const double outer = 1.0 - 1.0 / std::numbers::sqrt2;
  const double middle = std::numbers::sqrt2 - 1.0;
  Shaper sequence{{outer, middle * decay, outer * decay * decay}, {0.0, spacing, 2.0 * spacing}};
  return sequence.normalised();
}

// ---- Extra-insensitive family --------------------------------------------------------------

// Undamped closed forms (Singhose, Seering & Singer 1994 for EI; Singhose, Porter, Tuttle & Singer
// 1997 for the two- and three-hump EI), impulses half a period (pi at w = 1) apart.
Shaper undampedExtraInsensitive(unsigned humps, double tolerance) {
  const double v = tolerance;
  std::vector<double> amplitudes;
  if (humps == 1) {
    amplitudes = {(1.0 + v) / 4.0, (1.0 - v) / 2.0, (1.0 + v) / 4.0};
  } else if (humps == 2) {
    const double x = std::cbrt(v * v * (std::sqrt(1.0 - v * v) + 1.0));
    const double first = (3.0 * x * x + 2.0 * x + 3.0 * v * v) / (16.0 * x);
    amplitudes = {first, 0.5 - first, 0.5 - first, first};
  } else {
    const double first = (1.0 + 3.0 * v + 2.0 * std::sqrt(2.0 * v * (v + 1.0))) / 16.0;
    const double second = (1.0 - v) / 4.0;
    amplitudes = {first, second, 1.0 - 2.0 * (first + second), second, first};
  }
  Shaper sequence;
  sequence.amplitudes = amplitudes;
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    sequence.times.push_back(kPi * static_cast<double>(i));
  }
  return sequence;
}

// Unknowns of the m-hump design at w_m = 1: amplitudes A_1..A_n (n = m + 2), times t_2..t_n
// (t_1 = 0), hump frequencies h_1..h_m, zero frequencies z_1..z_{m+1}: 4m + 4 in all.
// Equations: sum A = 1; at every hump V^2 = tol^2 and d(V^2)/dw = 0; at every zero Re S = Im S =
// 0; and the middle feature (hump for odd m, zero for even m) at w = 1. Also 4m + 4.
class ExtraInsensitiveEquations {
 public:
  ExtraInsensitiveEquations(unsigned humps, double tolerance)
      : humps_(humps), impulses_(humps + 2), tolerance_(tolerance) {}

  [[nodiscard]] Eigen::Index size() const { return 4 * humps_ + 4; }

  [[nodiscard]] Shaper sequence(const Eigen::VectorXd& x) const {
    Shaper result;
    result.amplitudes.assign(x.data(), x.data() + impulses_);
    result.times.push_back(0.0);
    for (unsigned i = 1; i < impulses_; ++i) {
      result.times.push_back(x(impulses_ + i - 1));
    }
    return result;
  }
  [[nodiscard]] double hump(const Eigen::VectorXd& x, unsigned j) const {
    return x(2 * impulses_ - 1 + j);
  }
  [[nodiscard]] double zero(const Eigen::VectorXd& x, unsigned j) const {
    return x(2 * impulses_ - 1 + humps_ + j);
  }

  [[nodiscard]] Eigen::VectorXd pack(const Shaper& sequence,
                                     const std::vector<double>& hump_frequencies,
                                     const std::vector<double>& zero_frequencies) const {
    Eigen::VectorXd x(size());
    for (unsigned i = 0; i < impulses_; ++i) {
      x(i) = sequence.amplitudes[i];
    }
    for (unsigned i = 1; i < impulses_; ++i) {
      x(impulses_ + i - 1) = sequence.times[i];
    }
    for (unsigned j = 0; j < humps_; ++j) {
      x(2 * impulses_ - 1 + j) = hump_frequencies[j];
    }
    for (unsigned j = 0; j <= humps_; ++j) {
      x(2 * impulses_ - 1 + humps_ + j) = zero_frequencies[j];
    }
    return x;
  }

  void residual(const Eigen::VectorXd& x, double zeta, Eigen::VectorXd& f) const {
    const Shaper s = sequence(x);
    Eigen::Index row = 0;
    f(row++) = s.amplitudeSum() - 1.0;
    for (unsigned j = 0; j < humps_; ++j) {
      const double w = hump(x, j);
      const double v = residualVibration(s, w, zeta);
      f(row++) = v * v - tolerance_ * tolerance_;
      f(row++) = residualVibrationSquaredSlope(s, w, zeta);
    }
    const double root = std::sqrt(1.0 - zeta * zeta);
    for (unsigned j = 0; j <= humps_; ++j) {
      const double w = zero(x, j);
      std::complex<double> sum{0.0, 0.0};
      for (std::size_t i = 0; i < s.size(); ++i) {
        sum += s.amplitudes[i] * std::exp(std::complex<double>{zeta * w * (s.times[i] - s.length()),
                                                               w * root * s.times[i]});
      }
      f(row++) = sum.real();
      f(row++) = sum.imag();
    }
    f(row) = (humps_ % 2 == 1 ? hump(x, humps_ / 2) : zero(x, humps_ / 2)) - 1.0;
  }

  // Newton's method with a central-difference Jacobian (the systems have at most 16 unknowns)
  // and step halving. Returns whether it converged.
  bool solve(Eigen::VectorXd& x, double zeta) const {
    const Eigen::Index n = size();
    Eigen::VectorXd f(n), f_plus(n), f_minus(n), trial(n), f_trial(n);
    Eigen::MatrixXd jacobian(n, n);
    residual(x, zeta, f);
    for (int iteration = 0; iteration < 40; ++iteration) {
      if (!f.allFinite()) {
        return false;
      }
      if (f.lpNorm<Eigen::Infinity>() < 1e-14) {
        return true;
      }
      for (Eigen::Index j = 0; j < n; ++j) {
        const double h = 1e-7 * std::max(1.0, std::abs(x(j)));
        trial = x;
        trial(j) += h;
        residual(trial, zeta, f_plus);
        trial(j) -= 2.0 * h;
        residual(trial, zeta, f_minus);
        jacobian.col(j) = (f_plus - f_minus) / (2.0 * h);
      }
      const Eigen::VectorXd step = jacobian.fullPivLu().solve(f);
      if (!step.allFinite()) {
        return false;
      }
      double scale = 1.0;
      bool improved = false;
      for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
        trial = x - scale * step;
        residual(trial, zeta, f_trial);
        if (f_trial.allFinite() && f_trial.norm() < f.norm()) {
          improved = true;
          break;
        }
      }
      if (!improved) {
        return f.lpNorm<Eigen::Infinity>() < 1e-11;
      }
      x = trial;
      f = f_trial;
    }
    return f.lpNorm<Eigen::Infinity>() < 1e-11;
  }

  // A solution is a design only if it is ordered and positive: times ascending, features
  // interleaved z_1 < h_1 < z_2 < ... < z_{m+1}, amplitudes > 0.
  [[nodiscard]] bool admissible(const Eigen::VectorXd& x) const {
    const Shaper s = sequence(x);
    if (!s.allPositive()) {
      return false;
    }
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (!(s.times[i] > s.times[i - 1])) {
        return false;
      }
    }
    for (unsigned j = 0; j < humps_; ++j) {
      if (!(zero(x, j) < hump(x, j) && hump(x, j) < zero(x, j + 1)) || !(zero(x, 0) > 0.0)) {
        return false;
      }
    }
    return true;
  }

 private:
  unsigned humps_;
  unsigned impulses_;
  double tolerance_;
};

Shaper normalisedExtraInsensitive(unsigned humps, double zeta, double tolerance) {
  const Shaper undamped = undampedExtraInsensitive(humps, tolerance);
  // The features of the undamped design, located on its sensitivity curve (period 2 in w).
  std::vector<double> zeros;
  std::vector<double> maxima;
  constexpr double kStep = 1e-4;
  double previous = residualVibration(undamped, kStep, 0.0);
  double current = residualVibration(undamped, 2.0 * kStep, 0.0);
  // An integer counter: w = k kStep exactly, with no drift from summing kStep 20 000 times.
  for (int k = 3; k * kStep < 2.0; ++k) {
    const double w = k * kStep;
    const double next = residualVibration(undamped, w, 0.0);
    if (current <= previous && current <= next && current < 1e-3) {
      zeros.push_back((k - 1) * kStep);
    } else if (current >= previous && current >= next && !zeros.empty()) {
      maxima.push_back((k - 1) * kStep);
    }
    previous = current;
    current = next;
  }
  std::vector<double> hump_frequencies;
  for (double w : maxima) {
    if (w < zeros.back()) {
      hump_frequencies.push_back(w);
    }
  }
  if (zeros.size() != humps + 1 || hump_frequencies.size() != humps) {
    throw InputError("shaper tolerance: no " + std::to_string(humps) +
                     "-hump EI design exists for tolerance " + formatSignificant(tolerance, 10));
  }
  const ExtraInsensitiveEquations equations(humps, tolerance);
  Eigen::VectorXd x = equations.pack(undamped, hump_frequencies, zeros);
  bool ok = equations.solve(x, 0.0);
  // Continuation in damping: the undamped design is the starting point for a little damping,
  // that design for a little more, and so on; the step halves when Newton's method fails.
  double reached = 0.0;
  double step = 0.02;
  while (ok && reached < zeta) {
    const double next = std::min(zeta, reached + step);
    Eigen::VectorXd candidate = x;
    if (equations.solve(candidate, next) && equations.admissible(candidate)) {
      x = candidate;
      reached = next;
      step = std::min(0.05, step * 1.5);
    } else {
      step *= 0.5;
      ok = step > 1e-5;
    }
  }
  if (!ok || !equations.admissible(x)) {
    const std::string name = humps == 1 ? "ei" : "ei" + std::to_string(humps);
    throw InputError("shaper damping: no " + name + " design found for damping ratio " +
                     formatSignificant(zeta, 10) + " at tolerance " +
                     formatSignificant(tolerance, 10) +
                     " (the EI family stops existing at heavy damping)");
  }
  return equations.sequence(x);
}

// ---- Specified insensitivity ----------------------------------------------------------------

// Normalised (w_m = 1). The linear programme: amplitudes on a uniform time grid over [0, T],
// minimising the largest Re(e^{-j phi} S(w)) over constraint rows (w, phi); |S| <= tol is
// enforced through a few directions phi per frequency plus cuts in the direction of S wherever
// the solution still exceeds the tolerance. Returns whether length T can meet the band.
class SpecifiedInsensitivityDesign {
 public:
  SpecifiedInsensitivityDesign(double zeta, double band_low, double band_high, double tolerance)
      : zeta_(zeta), low_(band_low), high_(band_high), tolerance_(tolerance) {
    constexpr int kInitialFrequencies = 48;
    constexpr int kDirections = 8;
    for (int i = 0; i < kInitialFrequencies; ++i) {
      const double w = low_ + (high_ - low_) * i / (kInitialFrequencies - 1);
      for (int l = 0; l < kDirections; ++l) {
        base_rows_.push_back({w, 2.0 * kPi * l / kDirections});
      }
    }
  }

  bool feasible(double length, Shaper& result) const {
    constexpr int kGridSteps = 120;
    constexpr int kCheckPoints = 1201;
    constexpr int kCutRounds = 40;
    // Design a little inside the tolerance so that the cuts converge in finitely many rounds.
    const double design_tolerance = tolerance_ * (1.0 - 1e-3);
    const double root = std::sqrt(1.0 - zeta_ * zeta_);
    std::vector<Row> rows = base_rows_;
    std::vector<double> grid(kGridSteps + 1);
    std::vector<double> check_omega(kCheckPoints);
    std::vector<double> check_value(kCheckPoints);
    for (int k = 0; k <= kGridSteps; ++k) {
      grid[static_cast<std::size_t>(k)] = length * k / kGridSteps;
    }
    for (int round = 0; round < kCutRounds; ++round) {
      Eigen::MatrixXd payoff(static_cast<Eigen::Index>(rows.size()), kGridSteps + 1);
      for (std::size_t r = 0; r < rows.size(); ++r) {
        for (int k = 0; k <= kGridSteps; ++k) {
          const double t = grid[static_cast<std::size_t>(k)];
          payoff(static_cast<Eigen::Index>(r), k) =
              std::exp(zeta_ * rows[r].omega * (t - length)) *
              std::cos(rows[r].omega * root * t - rows[r].direction);
        }
      }
      const detail::MatrixGameSolution game = detail::solveMatrixGame(payoff);
      if (game.value > design_tolerance) {
        return false;  // even the relaxed programme cannot meet the band at this length
      }
      Shaper candidate;
      const double largest = *std::max_element(game.weights.begin(), game.weights.end());
      for (int k = 0; k <= kGridSteps; ++k) {
        const double a = game.weights[static_cast<std::size_t>(k)];
        if (a > 1e-10 * largest) {
          candidate.amplitudes.push_back(a);
          candidate.times.push_back(grid[static_cast<std::size_t>(k)]);
        }
      }
      candidate = candidate.normalised();
      const double shift = candidate.times.front();  // the LP may leave the first grid time empty
      for (double& t : candidate.times) {
        t -= shift;
      }
      // Check the true V (eq. 13) finely; cut at every local maximum above the tolerance.
      bool violated = false;
      for (int i = 0; i < kCheckPoints; ++i) {
        check_omega[static_cast<std::size_t>(i)] = low_ + (high_ - low_) * i / (kCheckPoints - 1);
        check_value[static_cast<std::size_t>(i)] =
            residualVibration(candidate, check_omega[static_cast<std::size_t>(i)], zeta_);
      }
      for (std::size_t i = 0; i < check_value.size(); ++i) {
        const double v = check_value[i];
        const bool local_maximum = (i == 0 || v >= check_value[i - 1]) &&
                                   (i + 1 == check_value.size() || v >= check_value[i + 1]);
        if (v > tolerance_ && local_maximum) {
          violated = true;
          rows.push_back({check_omega[i], phaseOf(game.weights, grid, check_omega[i], length)});
        }
      }
      if (!violated) {
        result = candidate;
        return true;
      }
    }
    return false;
  }

 private:
  struct Row {
    double omega;
    double direction;
  };

  [[nodiscard]] double phaseOf(const std::vector<double>& weights, const std::vector<double>& grid,
                               double omega, double length) const {
    const double root = std::sqrt(1.0 - zeta_ * zeta_);
    std::complex<double> sum{0.0, 0.0};
    for (std::size_t k = 0; k < grid.size(); ++k) {
      sum += weights[k] * std::exp(std::complex<double>{zeta_ * omega * (grid[k] - length),
                                                        omega * root * grid[k]});
    }
    return std::arg(sum);
  }

  double zeta_;
  double low_;
  double high_;
  double tolerance_;
  std::vector<Row> base_rows_;
};

Shaper normalisedSpecifiedInsensitivity(double zeta, double band_low, double band_high,
                                        double tolerance) {
  const SpecifiedInsensitivityDesign design(zeta, band_low, band_high, tolerance);
  Shaper best;
  double infeasible = 0.0;  // a single impulse (length 0) leaves V = 1 > tolerance
  const double longest = 64.0 * kPi;
  // From pi / band_high, but not from below 2^-16 of the longest: a band up to a ratio of 1e300
  // would otherwise double a thousand times, each a linear programme.
  double feasible = std::max(kPi / band_high, longest / 65536.0);
  while (!design.feasible(feasible, best)) {
    infeasible = feasible;
    feasible *= 2.0;
    if (feasible > longest) {
      throw InputError("shaper band: no positive sequence up to 32 periods keeps V <= " +
                       formatSignificant(tolerance, 10) + " over the frequency ratios " +
                       formatSignificant(band_low, 10) + " .. " + formatSignificant(band_high, 10));
    }
  }
  // Bisection on the length: feasibility is monotone in it up to the time grid's resolution.
  Shaper candidate;
  while (feasible - infeasible > 2e-4 * feasible) {
    const double middle = 0.5 * (feasible + infeasible);
    if (design.feasible(middle, candidate)) {
      feasible = middle;
      best = candidate;
    } else {
      infeasible = middle;
    }
  }
  return best;
}

// ---- Names ----------------------------------------------------------------------------------

// zv -> 0, zvd -> 1, zvdd -> 2, zvddd -> 3, zvd<k> -> k; otherwise -1.
int zvdkOrder(std::string_view type) {
  if (type.size() < 2 || type.substr(0, 2) != "zv") {
    return -1;
  }
  const std::string_view rest = type.substr(2);
  if (rest.empty()) {
    return 0;
  }
  if (std::all_of(rest.begin(), rest.end(), [](char c) { return c == 'd'; })) {
    return rest.size() <= 20 ? static_cast<int>(rest.size()) : -1;  // as zvd<k>: k <= 20
  }
  if (rest[0] == 'd' && rest.size() > 1) {
    int order = 0;
    const auto digits = rest.substr(1);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), order);
    if (error == std::errc{} && end == digits.data() + digits.size() && order >= 1 && order <= 20) {
      return order;
    }
  }
  return -1;
}

std::string knownTypesText() {
  std::string text;
  for (const std::string& name : knownShaperTypes()) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

}  // namespace

Shaper designZvdk(unsigned derivative_order, double frequency_hz, double damping_ratio) {
  checkFrequency(frequency_hz);
  checkDamping(damping_ratio);
  return normalisedZvdk(derivative_order, damping_ratio)
      .timeScaled(1.0 / angularFrequency(frequency_hz));
}

Shaper designMzv(double frequency_hz, double damping_ratio) {
  checkFrequency(frequency_hz);
  checkDamping(damping_ratio);
  return normalisedMzv(damping_ratio).timeScaled(1.0 / angularFrequency(frequency_hz));
}

Shaper designExtraInsensitive(unsigned humps, double frequency_hz, double damping_ratio,
                              double tolerance) {
  ShaperSpec spec;
  spec.type = humps == 1 ? "ei" : "ei" + std::to_string(humps);
  spec.frequency_hz = frequency_hz;
  spec.damping_ratio = damping_ratio;
  spec.tolerance = tolerance;
  return designShaper(spec);
}

Shaper designSpecifiedInsensitivity(double frequency_hz, double damping_ratio, double band_low,
                                    double band_high, double tolerance) {
  ShaperSpec spec;
  spec.type = "si";
  spec.frequency_hz = frequency_hz;
  spec.damping_ratio = damping_ratio;
  spec.tolerance = tolerance;
  spec.band_low = band_low;
  spec.band_high = band_high;
  return designShaper(spec);
}

Shaper normalisedDesign(const ShaperSpec& spec) {
  checkDamping(spec.damping_ratio);
  const std::string_view type = spec.type;
  if (const int order = zvdkOrder(type); order >= 0) {
    return normalisedZvdk(static_cast<unsigned>(order), spec.damping_ratio);
  }
  if (type == "mzv") {
    return normalisedMzv(spec.damping_ratio);
  }
  const bool extra_insensitive = type == "ei" || type == "ei2" || type == "ei3";
  if (!extra_insensitive && type != "si") {
    throw InputError("shaper type: unknown type '" + spec.type + "', expected one of " +
                     knownTypesText());
  }
  checkTolerance(spec.tolerance);
  if (type == "si" &&
      !(spec.band_low > 0.0 && spec.band_high > spec.band_low && std::isfinite(spec.band_high))) {
    throw InputError("shaper band: expected frequency ratios 0 < low < high, got " +
                     formatSignificant(spec.band_low, 10) + " .. " +
                     formatSignificant(spec.band_high, 10));
  }
  // The numerical designs are memoised: a time-varying shaper redesigns at every instant, mostly
  // for a damping ratio it has seen already. One cache per thread keeps this free of locks.
  using Key = std::tuple<std::string, double, double, double, double>;
  thread_local std::map<Key, Shaper> cache;
  const Key key{spec.type, spec.damping_ratio, spec.tolerance, type == "si" ? spec.band_low : 0.0,
                type == "si" ? spec.band_high : 0.0};
  if (const auto found = cache.find(key); found != cache.end()) {
    return found->second;
  }
  Shaper design =
      extra_insensitive
          ? normalisedExtraInsensitive(type == "ei" ? 1 : static_cast<unsigned>(type[2] - '0'),
                                       spec.damping_ratio, spec.tolerance)
          : normalisedSpecifiedInsensitivity(spec.damping_ratio, spec.band_low, spec.band_high,
                                             spec.tolerance);
  if (cache.size() >= 256) {
    cache.clear();
  }
  cache.emplace(key, design);
  return design;
}

Shaper designShaper(const ShaperSpec& spec) {
  checkFrequency(spec.frequency_hz);
  return normalisedDesign(spec).timeScaled(1.0 / angularFrequency(spec.frequency_hz));
}

Shaper designShaper(std::string_view type, double frequency_hz, double damping_ratio,
                    double tolerance) {
  ShaperSpec spec;
  spec.type = std::string(type);
  spec.frequency_hz = frequency_hz;
  spec.damping_ratio = damping_ratio;
  spec.tolerance = tolerance;
  return designShaper(spec);
}

std::vector<std::string> knownShaperTypes() {
  return {"zv", "zvd", "zvdd", "zvddd", "zvd<k>", "mzv", "ei", "ei2", "ei3", "si"};
}

std::string canonicalShaperType(std::string_view type) {
  std::string canonical(type);
  for (char& c : canonical) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return canonical;
}

bool isKnownShaperType(std::string_view type) {
  return zvdkOrder(type) >= 0 || type == "mzv" || type == "ei" || type == "ei2" || type == "ei3" ||
         type == "si";
}

Shaper designMultiMode(std::string_view type, std::span<const double> frequencies_hz,
                       std::span<const double> damping_ratios, double tolerance) {
  if (frequencies_hz.empty() || frequencies_hz.size() != damping_ratios.size()) {
    throw InputError("shaper modes: expected one damping ratio per frequency, at least one mode");
  }
  Shaper result = designShaper(type, frequencies_hz[0], damping_ratios[0], tolerance);
  for (std::size_t i = 1; i < frequencies_hz.size(); ++i) {
    result = convolve(result, designShaper(type, frequencies_hz[i], damping_ratios[i], tolerance));
  }
  return result;
}

}  // namespace flexarm::shaping
