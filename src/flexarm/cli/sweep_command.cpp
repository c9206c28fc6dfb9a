// `flexarm sweep SPEC -o DIR [--shard K/N] [--threads N]`: a grid or Monte Carlo sweep over
// scenario keys (docs/sweeps.md), one row per run in DIR/results.csv. With --scheduler ADDRESS
// the sweep goes to a Dask cluster through the Python package (`python3 -m flexarm.sweep`).
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "flexarm/cli/commands.hpp"
#include "flexarm/cli/installation.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/sweep/sweep.hpp"

namespace flexarm::cli {
namespace {

/// A one-line progress bar redrawn in place on a terminal, at most ten times a second.
class ProgressBar {
 public:
  void operator()(std::uint64_t done, std::uint64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total && done != 0 && now - last_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_ = now;
    if (!started_) {
      start_ = now;
      first_ = done;
      started_ = true;
    }
    constexpr int kWidth = 30;
    const double fraction =
        total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
    const int filled = static_cast<int>(fraction * kWidth);
    std::ostringstream line;
    line << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
         << "/" << total << " " << std::fixed << std::setprecision(0) << 100.0 * fraction << "%";
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (done > first_ && done < total) {
      const double rate = static_cast<double>(done - first_) / elapsed;
      line << "  ETA " << std::setprecision(1) << static_cast<double>(total - done) / rate << " s";
    }
    line << "   ";
    std::cerr << line.str() << (done == total ? "\n" : "") << std::flush;
  }

 private:
  bool started_ = false;
  std::uint64_t first_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

// The sweep on a Dask scheduler: the Python package's driver, with this command's arguments.
void sweepOnScheduler(const std::string& spec, const std::string& output,
                      const std::string& scheduler, unsigned chunk) {
  const PythonForFigures python = findPythonForFigures();
  if (python.interpreter.empty()) {
    throw InputError(
        "--scheduler: a sweep on a Dask cluster runs through the Python package, and no Python 3 "
        "here imports it (install python3-distributed and the flexarm package; set "
        "FLEXARM_PYTHON and FLEXARM_PYTHONPATH if they are elsewhere)");
  }
  std::string command;
  if (!python.package_root.empty()) {
    command = "PYTHONPATH=" + shellQuoted(python.package_root.string()) + " ";
  }
  command += shellQuoted(python.interpreter) + " -m flexarm.sweep " + shellQuoted(spec) + " -o " +
             shellQuoted(output) + " --scheduler " + shellQuoted(scheduler);
  if (chunk > 0) {
    command += " --chunk " + std::to_string(chunk);
  }
  const int status = std::system(command.c_str());  // NOLINT(cert-env33-c): quoted arguments
  if (status != 0) {
    // The driver has said why on stderr.
    throw InputError("--scheduler " + scheduler +
                     ": the sweep did not finish (python3 -m "
                     "flexarm.sweep exited with status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ")");
  }
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "sweep", "Run a grid or Monte Carlo sweep over scenario keys into DIR/results.csv");
  auto spec_path = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>("1/1");
  auto threads = std::make_shared<unsigned>(0);
  command->add_option("spec", *spec_path, "Sweep spec (YAML, see docs/sweeps.md)")->required();
  command->add_option("-o,--output", *output, "Output folder (created if missing)")->required();
  command->add_option("--shard", *shard,
                      "Run only shard K of N (a contiguous block of run indices), e.g. 3/16");
  command->add_option("--threads", *threads, "Runs at a time (default: all cores)");
  auto scheduler = std::make_shared<std::string>();
  auto chunk = std::make_shared<unsigned>(0);
  auto* scheduler_option = command->add_option(
      "--scheduler", *scheduler,
      "Run on a Dask scheduler (e.g. tcp://10.0.0.1:8786) through python3 -m flexarm.sweep");
  command->add_option("--chunk", *chunk, "With --scheduler: runs per task (default 25)")
      ->needs(scheduler_option);
  command->callback([=]() {
    if (!scheduler->empty()) {
      if (*shard != "1/1") {
        throw UsageError("--scheduler and --shard: the scheduler spreads the whole sweep itself");
      }
      sweepOnScheduler(*spec_path, *output, *scheduler, *chunk);
      return;
    }
    sweep::Options options;
    options.shard = sweep::parseShard(*shard);
    options.output = *output;
    options.threads = *threads;
    const sweep::Spec spec = sweep::loadSpec(*spec_path);
    const std::uint64_t runs = spec.runCount();
    const sweep::IndexRange range = sweep::shardRange(runs, options.shard);
    std::cout << "flexarm sweep: " << *spec_path << ": " << runs << " runs ("
              << (spec.mode == sweep::Mode::kGrid ? "grid" : "monte carlo") << ", "
              << spec.parameters.size() << " parameters of " << spec.scenario.string() << ")";
    if (options.shard.count > 1) {
      std::cout << "; shard " << options.shard.index << "/" << options.shard.count << ": runs "
                << range.begin << " to " << range.end << " (exclusive)";
    }
    std::cout << "\n" << std::flush;
    if (isatty(STDERR_FILENO) != 0) {
      auto bar = std::make_shared<ProgressBar>();
      options.progress = [bar](std::uint64_t done, std::uint64_t total) { (*bar)(done, total); };
    }
    const sweep::Result result = sweep::run(spec, options);
    if (result.resumed > 0) {
      std::cout << "flexarm sweep: resumed " << result.resumed << " rows from "
                << (options.output / ".results.partial.csv").string() << "\n";
    }
    std::cout << "flexarm sweep: " << result.ran << " runs in " << std::setprecision(3)
              << result.seconds << " s";
    if (result.ran > 0) {
      std::cout << " (" << std::setprecision(3)
                << 1e3 * result.seconds / static_cast<double>(result.ran)
                << " ms of wall time per run, " << result.threads << " at a time)";
    }
    std::cout << "; " << result.incomplete << " of " << (result.range.end - result.range.begin)
              << " incomplete; results in " << result.results.string() << "\n";
  });
}

}  // namespace flexarm::cli
