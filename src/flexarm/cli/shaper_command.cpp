// `flexarm shaper`: designs a command shaper and prints its impulses, length, delay and 5 %
// insensitivity, or the JSON the interface fixes; optionally writes its sensitivity curve.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/pipeline/shaper_report.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::cli {
namespace {

struct ShaperOptions {
  std::string type;
  std::vector<double> frequencies_hz;  // one per mode
  std::vector<double> damping_ratios;  // one per mode, or one for all
  double tolerance = 0.05;
  std::vector<double> band;    // si: LO,HI as frequency ratios
  double insensitivity = 0.0;  // si: a band of this width centred on ratio 1
  bool json = false;
  std::string sensitivity_file;
  std::vector<double> sensitivity_range{0.0, 2.0};
  std::size_t sensitivity_points = 401;
};

std::string number(double value, int precision = 10) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

// The library checks the physics; these checks name the options, as the interface asks. One spec
// per mode (a multi-mode shaper convolves their designs).
std::vector<shaping::ShaperSpec> specsFrom(const ShaperOptions& options, const CLI::App& command) {
  const std::string type = shaping::canonicalShaperType(options.type);
  if (!shaping::isKnownShaperType(type)) {
    std::string names;
    for (const std::string& name : shaping::knownShaperTypes()) {
      names += (names.empty() ? "" : ", ") + name;
    }
    throw InputError("--type: unknown shaper type '" + options.type + "', expected one of " +
                     names);
  }
  for (const double frequency : options.frequencies_hz) {
    if (!(frequency >= shaping::kMinFrequencyHz && frequency <= shaping::kMaxFrequencyHz)) {
      throw InputError("--frequency: expected a frequency > 0 Hz (from 1e-300 to 1e+300), got " +
                       number(frequency));
    }
  }
  for (const double damping : options.damping_ratios) {
    if (!(damping >= 0.0 && damping < 1.0)) {
      throw InputError("--damping: expected a damping ratio in [0, 1), got " + number(damping));
    }
  }
  if (options.damping_ratios.size() != 1 &&
      options.damping_ratios.size() != options.frequencies_hz.size()) {
    throw UsageError(
        "--damping: expected one damping ratio, or one per frequency of --frequency (" +
        std::to_string(options.frequencies_hz.size()) + "), got " +
        std::to_string(options.damping_ratios.size()));
  }
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0)) {
    throw InputError("--tolerance: expected a vibration tolerance in (0, 1), got " +
                     number(options.tolerance));
  }
  shaping::ShaperSpec spec;
  spec.type = type;
  spec.frequency_hz = options.frequencies_hz.front();
  spec.damping_ratio = options.damping_ratios.front();
  spec.tolerance = options.tolerance;
  const bool has_band = command.count("--band") > 0;
  const bool has_width = command.count("--insensitivity") > 0;
  if ((has_band || has_width) && type != "si") {
    throw UsageError("--band and --insensitivity apply to --type si only");
  }
  if (has_band) {
    if (!(options.band[0] > 0.0 && options.band[1] > options.band[0])) {
      throw InputError("--band: expected frequency ratios 0 < LO < HI, got " +
                       number(options.band[0]) + "," + number(options.band[1]));
    }
    spec.band_low = options.band[0];
    spec.band_high = options.band[1];
  } else if (has_width) {
    if (!(options.insensitivity > 0.0 && options.insensitivity < 2.0)) {
      throw InputError("--insensitivity: expected a band width in (0, 2), got " +
                       number(options.insensitivity));
    }
    spec.band_low = 1.0 - 0.5 * options.insensitivity;
    spec.band_high = 1.0 + 0.5 * options.insensitivity;
  }
  std::vector<shaping::ShaperSpec> specs;
  for (std::size_t k = 0; k < options.frequencies_hz.size(); ++k) {
    spec.frequency_hz = options.frequencies_hz[k];
    spec.damping_ratio = options.damping_ratios[options.damping_ratios.size() == 1 ? 0 : k];
    specs.push_back(spec);
  }
  return specs;
}

void checkSensitivityOptions(const ShaperOptions& options) {
  const auto& range = options.sensitivity_range;
  if (!(range[0] >= 0.0 && range[1] > range[0] && std::isfinite(range[1]))) {
    throw InputError("--sensitivity-range: expected frequency ratios 0 <= LO < HI, got " +
                     number(range[0]) + "," + number(range[1]));
  }
  if (options.sensitivity_points < 2 || options.sensitivity_points > 10000000) {
    throw InputError("--sensitivity-points: expected 2 .. 10000000 points, got " +
                     std::to_string(options.sensitivity_points));
  }
}

// The CSV appears whole or not at all (io::AtomicFile: a hidden temporary, renamed into place).
void writeSensitivity(const std::string& path,
                      const std::vector<shaping::SensitivityPoint>& curve) {
  try {
    io::AtomicFile file{std::filesystem::path(path)};
    std::ostream& out = file.stream();
    out.precision(12);
    out << "frequency_ratio,residual_vibration\n";
    for (const shaping::SensitivityPoint& point : curve) {
      out << point.frequency_ratio << ',' << point.residual_vibration << '\n';
    }
    file.commit();
  } catch (const InputError& error) {
    throw InputError(std::string("--sensitivity: ") + error.what());
  }
}

void run(const ShaperOptions& options, const CLI::App& command) {
  const std::vector<shaping::ShaperSpec> specs = specsFrom(options, command);
  if (!options.sensitivity_file.empty()) {
    checkSensitivityOptions(options);
  }
  // One mode: its design; several: the convolution of one design per mode.
  const shaping::Shaper sequence = designModes(specs);
  // The curve and the band are about the first mode.
  const shaping::ShaperSpec& spec = specs.front();
  const double omega = 2.0 * std::numbers::pi * spec.frequency_hz;
  const shaping::InsensitivityBand band =
      shaping::insensitivityBand(sequence, omega, spec.damping_ratio, 0.05);

  if (!options.sensitivity_file.empty()) {
    writeSensitivity(
        options.sensitivity_file,
        shaping::sensitivityCurve(sequence, omega, spec.damping_ratio, options.sensitivity_range[0],
                                  options.sensitivity_range[1], options.sensitivity_points));
  }

  if (options.json) {
    std::cout << shaperJson(sequence, specs) << "\n";
    return;
  }
  std::string modes;
  for (const shaping::ShaperSpec& mode : specs) {
    modes += (modes.empty() ? "" : " and ") + number(mode.frequency_hz) + " Hz, damping ratio " +
             number(mode.damping_ratio);
  }
  std::printf("%s shaper for %s: %zu impulses\n", spec.type.c_str(), modes.c_str(),
              sequence.size());
  std::printf("%6s  %14s  %14s\n", "index", "time_s", "amplitude");
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    std::printf("%6zu  %14.9f  %14.9f\n", i + 1, sequence.times[i], sequence.amplitudes[i]);
  }
  std::printf("length_s: %.9f\n", sequence.length());
  std::printf("delay_s: %.9f (centroid)\n", sequence.centroid());
  std::printf("insensitivity_5pct: %.4f (V <= 5%% for frequency ratios %.4f .. %.4f)\n",
              band.width(), band.low_ratio, band.high_ratio);
}

}  // namespace

void registerShaperCommand(CLI::App& app) {
  auto options = std::make_shared<ShaperOptions>();
  CLI::App* command = app.add_subcommand(
      "shaper", "Design a command shaper and print its impulse sequence (see docs/shaping.md)");
  command
      ->add_option("--type", options->type, "zv, zvd, zvdd, zvddd, zvd<k>, mzv, ei, ei2, ei3 or si")
      ->required();
  command
      ->add_option("--frequency", options->frequencies_hz,
                   "Mode frequency, Hz; several (F1,F2,...) for a multi-mode shaper")
      ->required()
      ->delimiter(',');
  command
      ->add_option("--damping", options->damping_ratios,
                   "Mode damping ratio, [0, 1); one per frequency, or one for all")
      ->required()
      ->delimiter(',');
  command->add_option("--tolerance", options->tolerance,
                      "Vibration tolerance of ei, ei2, ei3 and si (default 0.05)");
  auto* band = command
                   ->add_option("--band", options->band,
                                "si: frequency ratios LO,HI to keep V <= tolerance in "
                                "(default 0.8,1.2)")
                   ->delimiter(',')
                   ->expected(2);
  command
      ->add_option("--insensitivity", options->insensitivity,
                   "si: width of a band centred on the design frequency (ratio)")
      ->excludes(band);
  command->add_flag("--json", options->json, R"(Print {"amplitudes": [...], "times": [...]})");
  command->add_option("--sensitivity", options->sensitivity_file,
                      "Write the sensitivity curve V(ratio) to this CSV file");
  command
      ->add_option("--sensitivity-range", options->sensitivity_range,
                   "Frequency ratios LO,HI of the curve (default 0,2)")
      ->delimiter(',')
      ->expected(2);
  command->add_option("--sensitivity-points", options->sensitivity_points,
                      "Number of points of the curve (default 401)");
  command->callback([options, command] { run(*options, *command); });
}

}  // namespace flexarm::cli
