#pragma once
// Runs the built `flexarm` binary as a user would, capturing its exit status and both streams, in
// a scratch folder unique to the running test.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flexarm::testing {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// The cells of one CSV line (no quoting: the numeric lines flexarm writes).
inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    cells.push_back(cell);
  }
  return cells;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fixture with a fresh scratch folder and a way to run `flexarm ARGS` in it.
class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::filesystem::temp_directory_path() /
               ("flexarm_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
                info->name());
    std::filesystem::remove_all(scratch_);
    std::filesystem::create_directories(scratch_);
  }
  void TearDown() override { std::filesystem::remove_all(scratch_); }

  [[nodiscard]] CommandResult flexarm(const std::string& arguments) const {
    const auto out = scratch_ / ".stdout";
    const auto err = scratch_ / ".stderr";
    const std::string command = std::string("'") + FLEXARM_BINARY + "' " + arguments + " > '" +
                                out.string() + "' 2> '" + err.string() + "' < /dev/null";
    const int raw = std::system(command.c_str());
    CommandResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    result.out = readText(out);
    result.err = readText(err);
    return result;
  }

  [[nodiscard]] std::filesystem::path scratch() const { return scratch_; }
  [[nodiscard]] static std::filesystem::path source(const std::string& relative) {
    return std::filesystem::path(FLEXARM_SOURCE_DIR) / relative;
  }

 private:
  std::filesystem::path scratch_;
};

}  // namespace flexarm::testing
