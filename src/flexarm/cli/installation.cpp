#include "flexarm/cli/installation.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "flexarm/common/error.hpp"

namespace flexarm::cli {
namespace fs = std::filesystem;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);  // NOLINT(concurrency-mt-unsafe): read before threads
  return value != nullptr ? value : "";
}

bool holdsStudies(const fs::path& folder) {
  std::error_code error;
  return fs::is_directory(folder / "scenarios" / "studies", error);
}

// Whether `interpreter` imports flexarm.report with `root` on its PYTHONPATH.
bool importsReport(const std::string& interpreter, const fs::path& root) {
  std::string command;
  if (!root.empty()) {
    command = "PYTHONPATH=" + shellQuoted(root.string()) + " ";
  }
  command += shellQuoted(interpreter) + " -c 'import flexarm.report' > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;  // NOLINT(cert-env33-c): a fixed command, quoted
}

}  // namespace

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

fs::path executableDirectory() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : executable.parent_path();
}

fs::path dataDirectory(const fs::path& given) {
  std::vector<fs::path> candidates;
  if (!given.empty()) {
    candidates.push_back(given);
  } else if (const std::string variable = environment("FLEXARM_DATA_DIR"); !variable.empty()) {
    candidates.emplace_back(variable);
  } else {
    const fs::path here = executableDirectory();
    candidates = {here.parent_path() / "share" / "flexarm", here / "share" / "flexarm"};
  }
  std::string tried;
  for (const fs::path& candidate : candidates) {
    if (holdsStudies(candidate)) {
      return fs::weakly_canonical(candidate);
    }
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw InputError("cannot find flexarm's data (scenarios/studies/) in " + tried +
                   "; set FLEXARM_DATA_DIR to the folder that holds it");
}

PythonForFigures findPythonForFigures() {
  PythonForFigures found;
  if (const std::string variable = environment("FLEXARM_PYTHONPATH"); !variable.empty()) {
    found.package_root = variable;
  } else {
    const fs::path here = executableDirectory();
    for (const fs::path& candidate :
         {here.parent_path() / FLEXARM_PYTHON_INSTALL_DIR, here / "python"}) {
      std::error_code error;
      if (fs::is_regular_file(candidate / "flexarm" / "__init__.py", error)) {
        found.package_root = candidate;
        break;
      }
    }
  }
  std::vector<std::string> interpreters;
  if (const std::string variable = environment("FLEXARM_PYTHON"); !variable.empty()) {
    interpreters.push_back(variable);
  } else {
    std::istringstream path(environment("PATH"));
    std::string folder;
    std::vector<fs::path> seen;
    while (std::getline(path, folder, ':')) {
      std::error_code error;
      const fs::path candidate = fs::path(folder.empty() ? "." : folder) / "python3";
      if (!fs::exists(candidate, error)) {
        continue;
      }
      // /bin/python3 and /usr/bin/python3 are one interpreter on Debian: tried once.
      const fs::path resolved = fs::weakly_canonical(candidate, error);
      if (std::find(seen.begin(), seen.end(), resolved) == seen.end()) {
        seen.push_back(resolved);
        interpreters.push_back(candidate.string());
      }
    }
  }
  for (const std::string& interpreter : interpreters) {
    found.tried.push_back(interpreter);
    if (importsReport(interpreter, found.package_root)) {
      found.interpreter = interpreter;
      return found;
    }
  }
  return found;
}

std::string runPythonModule(const std::string& module, const std::vector<std::string>& arguments) {
  const PythonForFigures python = findPythonForFigures();
  if (python.interpreter.empty()) {
    std::string tried;
    for (const std::string& interpreter : python.tried) {
      tried += (tried.empty() ? "" : ", ") + interpreter;
    }
    return "needs Python: no Python 3 here imports the flexarm package with numpy and matplotlib" +
           (tried.empty() ? std::string(" (no python3 on PATH)") : " (tried " + tried + ")") +
           "; set FLEXARM_PYTHON to an interpreter that does, and FLEXARM_PYTHONPATH to the "
           "package's folder if it is not installed beside this program";
  }
  std::string command;
  if (!python.package_root.empty()) {
    command = "PYTHONPATH=" + shellQuoted(python.package_root.string()) + " ";
  }
  command += shellQuoted(python.interpreter) + " -m " + shellQuoted(module);
  for (const std::string& argument : arguments) {
    command += ' ';
    command += shellQuoted(argument);
  }
  const int status = std::system(command.c_str());  // NOLINT(cert-env33-c): quoted, no user shell
  if (status != 0) {
    return "failed: `" + command + "` exited with status " + std::to_string(status);
  }
  return {};
}

}  // namespace flexarm::cli
