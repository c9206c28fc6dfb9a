// Hostile input and faults, as a user meets them: every malformed scenario of the corpus is
// refused by `flexarm run` with one line and nothing written; a run killed part-way leaves no
// output file behind (at most a hidden temporary); absurd `flexarm shaper` values, and the command
// lines the fuzzer turned up (fuzz/), are refused or answered, never a crash or a hang.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "support/flexarm_command.hpp"

namespace flexarm {
namespace {

namespace fs = std::filesystem;
using testing::CommandTest;

class Robustness : public CommandTest {};

std::string expectedMessage(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string marker = "# expect: ";
  return first.rfind(marker, 0) == 0 ? first.substr(marker.size()) : std::string();
}

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

TEST_F(Robustness, EveryMalformedScenarioIsRefusedWithOneLineAndWritesNothing) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(source("tests/io/bad_scenarios"))) {
    if (entry.path().extension() != ".yaml") {
      continue;
    }
    ++files;
    const fs::path out = scratch() / ("out_" + entry.path().stem().string());
    const auto result = flexarm("run '" + entry.path().string() + "' -o '" + out.string() + "'");
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(result.status, 1) << name << ": " << result.err;
    EXPECT_EQ(lines(result.err), 1) << name << ": " << result.err;
    EXPECT_FALSE(result.err.empty() || result.err.back() != '\n') << name;
    EXPECT_NE(result.err.find(entry.path().string() + ": " + expectedMessage(entry.path())),
              std::string::npos)
        << name << ": " << result.err;
    EXPECT_EQ(result.err.find("internal error"), std::string::npos) << name << ": " << result.err;
    EXPECT_FALSE(fs::exists(out)) << name << " created " << out;
  }
  EXPECT_GE(files, 40);
}

// Starts `flexarm run SCENARIO -o OUT -q` as a child process, stdout and stderr to /dev/null.
pid_t startRun(const fs::path& scenario, const fs::path& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(FLEXARM_BINARY, FLEXARM_BINARY, "run", scenario.c_str(), "-o", out.c_str(), "-q",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

TEST_F(Robustness, ARunKilledPartWayLeavesNoOutputFile) {
  // 200 s of the free fall: tens of seconds of work, far more than the 0.3 s it gets.
  std::string text = testing::readText(source("scenarios/free_fall_validation.yaml"));
  const std::string duration = "duration: 5.0";
  const auto at = text.find(duration);
  ASSERT_NE(at, std::string::npos) << "scenarios/free_fall_validation.yaml changed its duration";
  text.replace(at, duration.size(), "duration: 200.0");
  const fs::path scenario = scratch() / "long.yaml";
  std::ofstream(scenario) << text;
  const fs::path out = scratch() / "out";

  // The outputs are written once the simulation has ended, each file under a hidden temporary
  // name renamed into place; a run killed while it computes has written nothing at all.
  const pid_t pid = startRun(scenario, out);
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the run ended before it was killed (status " << status << "): make it longer";

  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out, error)) {
    const std::string name = entry.path().filename().string();
    // Only a hidden temporary, never a name a reader of the outputs would take for a result.
    EXPECT_TRUE(name.front() == '.' && name.find(".tmp-") != std::string::npos) << name;
    EXPECT_EQ(name.find(".csv", name.size() - 4), std::string::npos) << name;
    EXPECT_EQ(name.find(".json", name.size() - 5), std::string::npos) << name;
  }
}

TEST_F(Robustness, AFinishedRunLeavesNoTemporaryBehind) {
  const fs::path out = scratch() / "out";
  const auto result = flexarm("run '" + source("scenarios/paper_arm.yaml").string() + "' -o '" +
                              out.string() + "' -q");
  ASSERT_EQ(result.status, 0) << result.err;
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
  }
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(Robustness, AnUnwritableOutputIsOneLineAndLeavesNothing) {
  // A file where the output folder should be.
  const fs::path blocker = scratch() / "blocker";
  std::ofstream(blocker) << "not a folder";
  const auto run = flexarm("run '" + source("scenarios/paper_arm.yaml").string() + "' -o '" +
                           (blocker / "out").string() + "'");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_NE(run.err.find((blocker / "out").string()), std::string::npos) << run.err;

  const auto shaper = flexarm("shaper --type zvd --frequency 2 --damping 0 --sensitivity '" +
                              (blocker / "curve.csv").string() + "'");
  EXPECT_EQ(shaper.status, 1) << shaper.err;
  EXPECT_EQ(lines(shaper.err), 1) << shaper.err;
  EXPECT_NE(shaper.err.find("--sensitivity"), std::string::npos) << shaper.err;
}

TEST_F(Robustness, TheSensitivityCurveIsWrittenWholeWithNoTemporaryLeft) {
  const fs::path csv = scratch() / "curve.csv";
  std::ofstream(csv) << "an older curve\n";
  const auto result = flexarm("shaper --type zvdd --frequency 3.6 --damping 0.02 --sensitivity '" +
                              csv.string() + "' --sensitivity-points 1001");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(lines(testing::readText(csv)), 1002);
  for (const auto& entry : fs::directory_iterator(scratch())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

// One command line of `flexarm shaper` that must end in an answer or one line of refusal.
struct ShaperCase {
  std::string arguments;
  int status;            // the exit status it must give
  std::string message;   // a part of the refusal (status 1 or 2)
};

TEST_F(Robustness, AbsurdShaperValuesAreRefusedOrAnswered) {
  const std::string many_ds(5000, 'd');
  const std::vector<ShaperCase> cases = {
      // Extreme but representable: the times are 1 / (2 pi f), finite.
      {"--type zv --frequency 1e-300 --damping 0 --json", 0, ""},
      {"--type zvdd --frequency 1e300 --damping 0.5 --json", 0, ""},
      // Beyond: 1 / (2 pi f) overflows, or 2 pi f does.
      {"--type zv --frequency 1e-310 --damping 0 --json", 1, "--frequency: expected a frequency > 0 Hz"},
      {"--type zv --frequency 1.7e308 --damping 0 --json", 1, "--frequency: expected a frequency > 0 Hz"},
      {"--type zv --frequency 1e999 --damping 0", 1, "--frequency: expected a frequency > 0 Hz"},
      {"--type zv --frequency inf --damping 0", 1, "--frequency"},
      {"--type zv --frequency nan --damping 0", 1, "--frequency"},
      {"--type zv --frequency 2 --damping nan", 1, "--damping"},
      // A damping ratio within 1e-12 of 1: the damped period is near infinite and the search of
      // the 5 % band walked in steps of 1e-9 (a hang) before its step had a floor.
      {"--type zv --frequency 2 --damping 0.999999999999", 0, ""},
      {"--type zvd20 --frequency 2 --damping 0.999999999999 --json", 0, ""},
      // Huge orders of ZV-D^k: the spelled-out form is held to k <= 20 as zvd<k> is.
      {"--type zvd20 --frequency 3 --damping 0.9 --json", 0, ""},
      {"--type zvd21 --frequency 3 --damping 0.1", 1, "--type: unknown shaper type 'zvd21'"},
      {"--type zvd999999999999999999999 --frequency 3 --damping 0.1", 1, "--type: unknown shaper type"},
      {"--type zv" + std::string(20, 'd') + " --frequency 3 --damping 0.1 --json", 0, ""},
      {"--type zv" + std::string(21, 'd') + " --frequency 3 --damping 0.1", 1, "--type: unknown shaper type"},
      {"--type zv" + many_ds + " --frequency 3 --damping 0.1", 1, "--type: unknown shaper type"},
      // Absurd curve sizes are refused before the curve is allocated.
      {"--type zvd --frequency 2 --damping 0 --sensitivity curve.csv --sensitivity-points 1e12", 2,
       "--sensitivity-points"},
      {"--type zvd --frequency 2 --damping 0 --sensitivity curve.csv --sensitivity-points 1000000000000",
       1, "--sensitivity-points: expected 2 .. 10000000 points"},
      {"--type zvd --frequency 2 --damping 0 --sensitivity curve.csv --sensitivity-points -1", 1,
       "--sensitivity-points"},
      {"--type zvd --frequency 2 --damping 0 --sensitivity curve.csv --sensitivity-range 0,1e308 "
       "--sensitivity-points 3", 0, ""},
      {"--type zvd --frequency 2 --damping 0 --sensitivity curve.csv --sensitivity-range 0,inf", 1,
       "--sensitivity-range"},
      // The EI family and si at their limits.
      {"--type ei3 --frequency 2 --damping 0.9", 1, "damping"},
      {"--type ei --frequency 2 --damping 0 --tolerance 1e-300", 1, "no 1-hump EI design exists"},
      {"--type si --frequency 2 --damping 0 --band 1e-300,1e300", 1, "band"},
      {"--type si --frequency 2 --damping 0 --insensitivity 1.999999", 1, ""},
      // Found by the fuzzer as a timeout (12 s under the sanitizers and coverage instrumentation
      // on a busy machine): 0.14 s of CPU in a Release build, an answer, not a hang.
      {"--type si --frequency 1.6 --damping 0.022 --insensitivity 0.4 --tolerance 0.03", 0, ""},
  };
  const std::string csv = "'" + (scratch() / "curve.csv").string() + "'";
  for (const ShaperCase& c : cases) {
    std::string arguments = c.arguments;
    if (const auto at = arguments.find("curve.csv"); at != std::string::npos) {
      arguments.replace(at, 9, csv);  // never a file in the folder the tests run in
    }
    const auto result = flexarm("shaper " + arguments);
    const std::string shown = c.arguments.size() > 200 ? c.arguments.substr(0, 200) + "..." : c.arguments;
    if (c.status == 1 && c.message.empty()) {
      // Either outcome is an answer; only the form is checked.
      EXPECT_TRUE(result.status == 0 || result.status == 1) << shown << ": " << result.err;
    } else {
      EXPECT_EQ(result.status, c.status) << shown << ": " << result.err << result.out.substr(0, 300);
    }
    if (result.status == 0) {
      EXPECT_TRUE(result.err.empty()) << shown << ": " << result.err;
      if (c.arguments.find("--json") != std::string::npos) {
        const auto json = nlohmann::json::parse(result.out);
        // nlohmann writes NaN and infinity as null: every figure must be a finite number.
        EXPECT_EQ(result.out.find("null"), std::string::npos) << shown << ": " << result.out;
        ASSERT_FALSE(json["amplitudes"].empty()) << shown;
      }
    } else {
      EXPECT_EQ(lines(result.err), 1) << shown << ": " << result.err;
      EXPECT_NE(result.err.find(c.message), std::string::npos) << shown << ": " << result.err;
      EXPECT_EQ(result.err.find("internal error"), std::string::npos) << shown << ": " << result.err;
    }
  }
}

}  // namespace
}  // namespace flexarm
