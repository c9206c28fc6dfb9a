// `flexarm shaper`, run as a user runs it: the JSON, the plain output, the sensitivity CSV, and
// the exit status and single line of every kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ShaperCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() /
                 ("flexarm_shaper_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  CommandResult flexarm(const std::string& arguments) const {
    const fs::path out = directory_ / "stdout.txt";
    const fs::path err = directory_ / "stderr.txt";
    const std::string command = std::string("'") + FLEXARM_BINARY + "' " + arguments + " > '" +
                                out.string() + "' 2> '" + err.string() + "'";
    const int raw = std::system(command.c_str());
    CommandResult run;
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    run.out = slurp(out);
    run.err = slurp(err);
    return run;
  }

  fs::path directory_;
};

void expectOneLineError(const CommandResult& run, int status) {
  EXPECT_EQ(run.status, status) << run.err;
  ASSERT_FALSE(run.err.empty());
  EXPECT_EQ(run.err.back(), '\n');
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "more than one line: " << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
}

TEST_F(ShaperCommand, JsonHoldsTheDesignTheLibraryMakes) {
  const CommandResult run = flexarm("shaper --type zvdd --frequency 3.6139 --damping 0.025 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  // ordered_json keeps the keys in the order printed: the interface's come first, in this order.
  const auto json = nlohmann::ordered_json::parse(run.out);
  ASSERT_GE(json.size(), 2U);
  EXPECT_EQ(json.begin().key(), "amplitudes");
  EXPECT_EQ(std::next(json.begin()).key(), "times");
  const auto amplitudes = json["amplitudes"].get<std::vector<double>>();
  const auto times = json["times"].get<std::vector<double>>();
  const auto expected = flexarm::shaping::designShaper("zvdd", 3.6139, 0.025);
  ASSERT_EQ(amplitudes.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(amplitudes[i], expected.amplitudes[i]);
    EXPECT_DOUBLE_EQ(times[i], expected.times[i]);
  }
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_DOUBLE_EQ(json["length_s"].get<double>(), expected.length());
  EXPECT_DOUBLE_EQ(json["delay_s"].get<double>(), expected.centroid());
  EXPECT_GT(json["insensitivity_5pct"].get<double>(), 0.4);
}

TEST_F(ShaperCommand, EveryTypeOfTheInterfaceIsAccepted) {
  for (const char* type : {"zv", "zvd", "zvdd", "zvddd", "zvd4", "mzv", "ei", "ei2", "ei3", "si"}) {
    const CommandResult run =
        flexarm(std::string("shaper --type ") + type + " --frequency 2 --damping 0.05 --json");
    ASSERT_EQ(run.status, 0) << type << ": " << run.err;
    const auto json = nlohmann::json::parse(run.out);
    double sum = 0.0;
    for (const double a : json["amplitudes"]) {
      sum += a;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << type;
  }
}

TEST_F(ShaperCommand, PlainOutputListsImpulsesLengthDelayAndInsensitivity) {
  const CommandResult run = flexarm("shaper --type zvd --frequency 1 --damping 0");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("index"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0.250000000"), std::string::npos) << run.out;  // ZVD: 1/4 1/2 1/4
  EXPECT_NE(run.out.find("0.500000000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("length_s: 1.000000000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("delay_s: 0.500000000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("insensitivity_5pct: 0.2871"), std::string::npos) << run.out;
}

TEST_F(ShaperCommand, SensitivityCsvIsTheCurveOfEquation13) {
  const fs::path csv = directory_ / "curve.csv";
  const CommandResult run =
      flexarm("shaper --type ei --frequency 2 --damping 0.02 --sensitivity '" + csv.string() +
              "' --sensitivity-range 0.5,1.5 --sensitivity-points 11");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_FALSE(fs::exists(csv.string() + ".tmp"));
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frequency_ratio,residual_vibration");
  const auto sequence = flexarm::shaping::designShaper("ei", 2.0, 0.02);
  int rows = 0;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    ASSERT_NE(comma, std::string::npos);
    const double ratio = std::stod(line.substr(0, comma));
    const double v = std::stod(line.substr(comma + 1));
    EXPECT_NEAR(ratio, 0.5 + 0.1 * rows, 1e-12);
    EXPECT_NEAR(v,
                flexarm::shaping::residualVibration(sequence, ratio * 4.0 * std::numbers::pi, 0.02),
                1e-10);
    ++rows;
  }
  EXPECT_EQ(rows, 11);
}

TEST_F(ShaperCommand, SpecifiedInsensitivityTakesABandOrAWidth) {
  const CommandResult band =
      flexarm("shaper --type si --frequency 1 --damping 0 --band 0.76,1.24 --json");
  ASSERT_EQ(band.status, 0) << band.err;
  const CommandResult width =
      flexarm("shaper --type si --frequency 1 --damping 0 --insensitivity 0.48 --json");
  ASSERT_EQ(width.status, 0) << width.err;
  const auto a = nlohmann::json::parse(band.out);
  const auto b = nlohmann::json::parse(width.out);
  EXPECT_EQ(a["amplitudes"], b["amplitudes"]);
  EXPECT_GE(a["insensitivity_5pct"].get<double>(), 0.48 - 1e-6);
  EXPECT_LE(a["length_s"].get<double>(), 1.5);  // no longer than ZVDD at 1 Hz
}

TEST_F(ShaperCommand, BadValuesExitOneWithOneLineAndNoFile) {
  const fs::path csv = directory_ / "curve.csv";
  const std::string sensitivity = " --sensitivity '" + csv.string() + "'";
  const struct {
    std::string arguments;
    std::string fragment;
  } cases[] = {
      {"--type zvd --frequency 0 --damping 0.1", "--frequency"},
      {"--type zvd --frequency -3 --damping 0.1", "> 0 Hz"},
      {"--type zvd --frequency 2 --damping -0.1", "--damping"},
      {"--type zvd --frequency 2 --damping 1", "[0, 1)"},
      {"--type ei --frequency 2 --damping 0.1 --tolerance 0", "--tolerance"},
      {"--type ei --frequency 2 --damping 0.1 --tolerance 1.5", "(0, 1)"},
      {"--type zvq --frequency 2 --damping 0.1", "--type: unknown shaper type 'zvq'"},
      {"--type si --frequency 2 --damping 0 --band 1.2,0.8", "--band"},
      {"--type zvd --frequency 2 --damping 0 --sensitivity-range 2,1", "--sensitivity-range"},
  };
  for (const auto& c : cases) {
    const CommandResult run = flexarm("shaper " + c.arguments + sensitivity);
    SCOPED_TRACE(c.arguments);
    expectOneLineError(run, 1);
    EXPECT_NE(run.err.find(c.fragment), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_FALSE(fs::exists(csv.string() + ".tmp"));
  }
  // An unwritable destination is also the user's error, and leaves nothing behind.
  const CommandResult run = flexarm("shaper --type zvd --frequency 2 --damping 0 --sensitivity '" +
                                    (directory_ / "missing" / "curve.csv").string() + "'");
  expectOneLineError(run, 1);
  EXPECT_NE(run.err.find("--sensitivity"), std::string::npos) << run.err;
}

TEST_F(ShaperCommand, UsageErrorsExitTwoWithOneLine) {
  for (const std::string arguments :
       {"--frequency 2 --damping 0.1",                     // no type
        "--type zvd --damping 0.1",                        // no frequency
        "--type zvd --frequency abc --damping 0.1",        // not a number
        "--type zvd --frequency 2 --damping 0.1 --bogus",  // unknown option
        "--type si --frequency 2 --damping 0 --band 0.8",  // one value for two
        "--type si --frequency 2 --damping 0 --band 0.8,1.2 --insensitivity 0.4",
        "--type zvd --frequency 2 --damping 0 --band 0.8,1.2"}) {  // band for a non-si type
    SCOPED_TRACE(arguments);
    expectOneLineError(flexarm("shaper " + arguments), 2);
  }
}

TEST_F(ShaperCommand, TypeNamesAreCaseInsensitive) {
  const auto lower = flexarm("shaper --type zvdd --frequency 1.8 --damping 0.02 --json");
  const auto upper = flexarm("shaper --type ZVDD --frequency 1.8 --damping 0.02 --json");
  ASSERT_EQ(upper.status, 0) << upper.err;
  EXPECT_EQ(upper.out, lower.out);
  EXPECT_EQ(flexarm("shaper --type Ei2 --frequency 1.8 --damping 0.02").status, 0);
}

}  // namespace
