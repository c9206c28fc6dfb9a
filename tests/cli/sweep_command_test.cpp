// `flexarm sweep`: results.csv, shards that concatenate to the whole sweep, resuming after a
// SIGKILL, and the exit statuses.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/flexarm_command.hpp"

namespace flexarm::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

// The fields of a CSV row (RFC 4180: a quoted field may hold commas and doubled quotes).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
      fields.back() += '"';
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

/// The table without its compute_seconds column (which differs from run to run).
std::vector<std::vector<std::string>> table(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::size_t drop = std::string::npos;
  for (const std::string& line : lines(csv)) {
    std::vector<std::string> fields = split(line);
    if (rows.empty()) {
      for (std::size_t k = 0; k < fields.size(); ++k) {
        if (fields[k] == "compute_seconds") {
          drop = k;
        }
      }
    }
    if (drop < fields.size()) {
      fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(drop));
    }
    rows.push_back(fields);
  }
  return rows;
}

class SweepCommandTest : public CommandTest {
 protected:
  /// A spec beside the scratch folder's scenario copy (so that `scenario:` is relative).
  fs::path writeSpec(const std::string& name, const std::string& body,
                     const std::string& duration = "0.5") const {
    fs::copy_file(source("scenarios/semicircle_flexible.yaml"), scratch() / "base.yaml",
                  fs::copy_options::overwrite_existing);
    const fs::path spec = scratch() / name;
    std::ofstream(spec) << "scenario: base.yaml\n"
                        << "set: {simulation.rtol: 1.0e-4, simulation.atol: 1.0e-6, "
                           "simulation.duration: "
                        << duration << "}\n"
                        << body;
    return spec;
  }
};

const char* kGrid = R"(mode: grid
parameters:
  - {key: arm.payload.mass, values: [0.0, 0.03]}
  - {key: "control.kp[0]", range: [150, 250], count: 3}
)";

TEST_F(SweepCommandTest, WritesOneRowPerRunInIndexOrder) {
  const fs::path spec = writeSpec("grid.yaml", kGrid);
  const CommandResult result =
      flexarm("sweep '" + spec.string() + "' -o '" + (scratch() / "whole").string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("6 runs"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("0 of 6 incomplete"), std::string::npos) << result.out;
  EXPECT_EQ(result.err, "");  // no progress bar when stderr is not a terminal
  EXPECT_FALSE(fs::exists(scratch() / "whole" / ".results.partial.csv"));
  const auto rows = lines(readText(scratch() / "whole" / "results.csv"));
  ASSERT_EQ(rows.size(), 7U);
  // The columns of the earlier rounds first, in their order; later ones follow.
  EXPECT_EQ(
      rows[0].rfind(
          "index,arm.payload.mass,control.kp[0],complete,time_reached,max_abs_tip_deflection_1,"
          "max_abs_tip_deflection_2,max_error_time_aligned_1,max_error_time_aligned_2,"
          "max_error_to_path_1,max_error_to_path_2,residual_max_tip_distance,"
          "residual_max_abs_tip_deflection_1,residual_max_abs_tip_deflection_2,shaper_delay,"
          "compute_seconds,message,shaper_frequency,shaper_damping,warnings,",
          0),
      0U)
      << rows[0];
  for (const char* later : {"settling_time", "max_abs_root_moment_2", "max_abs_torque_1",
                            "added_motion_time", "motion_time"}) {
    EXPECT_NE(rows[0].find(std::string(",") + later), std::string::npos) << later;
  }
  EXPECT_EQ(rows[1].rfind("0,0,150,1,0.5,", 0), 0U) << rows[1];
  EXPECT_EQ(rows[6].rfind("5,0.03,250,1,0.5,", 0), 0U) << rows[6];
  const std::vector<std::string> header = split(rows[0]);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> fields = split(rows[k]);
    ASSERT_EQ(fields.size(), header.size()) << rows[k];
    // No shaper: nothing was designed, so its frequency and damping are empty, not 0.
    EXPECT_EQ(fields[column("shaper_frequency")], "") << rows[k];
    EXPECT_EQ(fields[column("shaper_damping")], "") << rows[k];
  }
}

TEST_F(SweepCommandTest, ShardsConcatenateToTheWholeSweep) {
  for (const std::string& body :
       {std::string(kGrid),
        std::string("mode: monte_carlo\nsamples: 5\nseed: 7\nparameters:\n"
                    "  - {key: arm.payload.mass, distribution: uniform, low: 0, high: 0.05}\n"
                    "  - {key: 'arm.links[1].modes', values: [1, 2]}\n")}) {
    const fs::path spec = writeSpec("spec.yaml", body);
    fs::remove_all(scratch() / "whole");
    const CommandResult whole = flexarm("sweep '" + spec.string() + "' -o '" +
                                        (scratch() / "whole").string() + "' --threads 2");
    ASSERT_EQ(whole.status, 0) << whole.err;
    std::string concatenated;
    for (int k = 1; k <= 3; ++k) {
      const fs::path folder = scratch() / ("shard" + std::to_string(k));
      fs::remove_all(folder);
      const CommandResult shard = flexarm("sweep '" + spec.string() + "' -o '" + folder.string() +
                                          "' --shard " + std::to_string(k) + "/3");
      ASSERT_EQ(shard.status, 0) << shard.err;
      EXPECT_NE(shard.out.find("shard " + std::to_string(k) + "/3"), std::string::npos);
      const std::string text = readText(folder / "results.csv");
      concatenated += k == 1 ? text : text.substr(text.find('\n') + 1);  // the header once
    }
    const auto expected = table(readText(scratch() / "whole" / "results.csv"));
    EXPECT_EQ(table(concatenated), expected);
    EXPECT_EQ(expected.size(), body == kGrid ? 7U : 6U);
  }
}

TEST_F(SweepCommandTest, ResumesAfterBeingKilled) {
  const fs::path spec =
      writeSpec("long.yaml",
                "parameters:\n  - {key: arm.payload.mass, range: [0, 0.05], count: 100}\n", "1.0");
  const fs::path folder = scratch() / "killed";
  const fs::path partial = folder / ".results.partial.csv";
  // Started in a subprocess, one run at a time, and killed once a few rows are in.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execl(FLEXARM_BINARY, FLEXARM_BINARY, "sweep", spec.c_str(), "-o", folder.c_str(), "--threads",
          "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::size_t rows = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    rows = fs::exists(partial) ? lines(readText(partial)).size() : 0;
    if (rows >= 2 + 4) {  // stamp, header and four rows
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
  ASSERT_FALSE(fs::exists(folder / "results.csv"));
  // Whole rows end in '\n'; a row torn by the kill does not. Add a torn fragment of our own (it
  // joins any torn row): it must be ignored.
  const std::string before = readText(partial);
  const auto finished =
      static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')) - 2;
  ASSERT_GE(finished, 4U);
  ASSERT_LT(finished, 100U);
  std::ofstream(partial, std::ios::app) << "99,0.05,1,0.";

  const CommandResult resumed =
      flexarm("sweep '" + spec.string() + "' -o '" + folder.string() + "'");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const std::size_t at = resumed.out.find("resumed ");
  ASSERT_NE(at, std::string::npos) << resumed.out;
  const std::size_t count = std::stoul(resumed.out.substr(at + 8));
  EXPECT_EQ(count, finished);
  EXPECT_NE(resumed.out.find(std::to_string(100 - count) + " runs in"), std::string::npos)
      << resumed.out;
  EXPECT_FALSE(fs::exists(partial));

  const CommandResult whole =
      flexarm("sweep '" + spec.string() + "' -o '" + (scratch() / "whole").string() + "'");
  ASSERT_EQ(whole.status, 0) << whole.err;
  const auto expected = table(readText(scratch() / "whole" / "results.csv"));
  EXPECT_EQ(expected.size(), 101U);
  EXPECT_EQ(table(readText(folder / "results.csv")), expected);
}

TEST_F(SweepCommandTest, RefusesAPartialFileOfAnotherSweep) {
  const fs::path spec = writeSpec("grid.yaml", kGrid);
  const fs::path folder = scratch() / "out";
  fs::create_directories(folder);
  std::ofstream(folder / ".results.partial.csv") << "# flexarm sweep partial results 0 shard 1/1\n"
                                                 << "index\n0,1\n";
  const CommandResult refused =
      flexarm("sweep '" + spec.string() + "' -o '" + folder.string() + "'");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find(".results.partial.csv: left by a different sweep"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(folder / "results.csv"));
}

TEST_F(SweepCommandTest, BadInputExitsWithOneAndBadUsageWithTwo) {
  const fs::path spec =
      writeSpec("bad.yaml", "parameters: [{key: arm.payload.mas, values: [0]}]\n");
  CommandResult result = flexarm("sweep '" + spec.string() + "' -o '" + scratch().string() + "/o'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find(spec.string() + ": run 0: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("arm.payload.mas"), std::string::npos) << result.err;
  EXPECT_EQ(lines(result.err).size(), 1U) << result.err;

  const fs::path negative =
      writeSpec("negative.yaml", "parameters: [{key: arm.payload.mass, values: [0, -0.1]}]\n");
  result = flexarm("sweep '" + negative.string() + "' -o '" + scratch().string() + "/o'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find(negative.string() + ": parameters[0] (arm.payload.mass = -0.1): "),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(scratch() / "o" / "results.csv"));

  const fs::path unknown =
      writeSpec("unknown.yaml", "parameters: [{key: a, values: [0]}]\nsteps: 3\n");
  result = flexarm("sweep '" + unknown.string() + "' -o '" + scratch().string() + "/o'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find(unknown.string() + ": steps: unknown key"), std::string::npos)
      << result.err;

  result = flexarm("sweep '" + (scratch() / "missing.yaml").string() + "' -o '" +
                   scratch().string() + "/o'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("missing.yaml: cannot open the sweep spec"), std::string::npos)
      << result.err;

  const fs::path good = writeSpec("good.yaml", kGrid);
  result = flexarm("sweep '" + good.string() + "' -o '" + scratch().string() + "/o' --shard 4/3");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("--shard"), std::string::npos) << result.err;
  result = flexarm("sweep '" + good.string() + "'");
  EXPECT_EQ(result.status, 2);
}

TEST_F(SweepCommandTest, SweepsWordsAndListsAndLeavesUnmeasuredFiguresEmpty) {
  // Shaper types (in any case) and whole gain lists, on runs shorter than the 3 s motion: the
  // second segment is never reached and the residual never measured, so their cells are empty.
  const fs::path spec = writeSpec("words.yaml", R"(mode: grid
parameters:
  - {key: shaper.frequency, values: [1.82]}
  - {key: shaper.damping, values: [0.02]}
  - {key: shaper.type, values: [zv, ZVD]}
  - {key: control.kp, values: [[150, 150], [250, 250]]}
)",
                                  "1.0");
  const CommandResult result =
      flexarm("sweep '" + spec.string() + "' -o '" + (scratch() / "words").string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto rows = table(readText(scratch() / "words" / "results.csv"));
  ASSERT_EQ(rows.size(), 5U);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(at, rows[0].end()) << name;
    return static_cast<std::size_t>(at - rows[0].begin());
  };
  EXPECT_EQ(rows[1][column("shaper.type")], "zv");
  EXPECT_EQ(rows[3][column("shaper.type")], "ZVD");
  EXPECT_EQ(rows[2][column("control.kp")], "[250, 250]");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][column("complete")], "1");
    EXPECT_EQ(std::stod(rows[k][column("shaper_frequency")]), 1.82);
    EXPECT_EQ(std::stod(rows[k][column("shaper_damping")]), 0.02);
    EXPECT_FALSE(rows[k][column("max_error_to_path_1")].empty());
    EXPECT_EQ(rows[k][column("max_error_to_path_2")], "") << "segment 2 is never reached";
    EXPECT_EQ(rows[k][column("max_error_time_aligned_2")], "");
    EXPECT_EQ(rows[k][column("residual_max_tip_distance")], "") << "the run ends moving";
    EXPECT_EQ(rows[k][column("residual_max_abs_tip_deflection_1")], "");
    EXPECT_NE(rows[k][column("warnings")].find("simulation.duration: the run ends at 1 s"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace flexarm::testing
