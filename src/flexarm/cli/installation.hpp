#pragma once
// Where the tool finds what it did not compile in: its data (the scenarios and study manifests)
// and the Python package that draws the figures. Both are looked for beside the executable, in
// an installed prefix (P/bin/flexarm, P/share/flexarm, P/lib/python3/dist-packages) as in the
// build tree, which is laid out the same way (build/<preset>/flexarm, build/<preset>/share/flexarm,
// build/<preset>/python); environment variables override each.

#include <filesystem>
#include <string>
#include <vector>

namespace flexarm::cli {

/// The folder of the running executable.
std::filesystem::path executableDirectory();

/// The data folder (it holds scenarios/studies/): `given` if not empty, else $FLEXARM_DATA_DIR,
/// else EXE/../share/flexarm, else EXE/share/flexarm. Throws flexarm::InputError naming the
/// places tried when none holds the studies.
std::filesystem::path dataDirectory(const std::filesystem::path& given = {});

/// A Python interpreter that imports the flexarm package, and the folder to put on its
/// PYTHONPATH for it (empty when the interpreter finds the package by itself).
struct PythonForFigures {
  std::string interpreter;  // empty: none found
  std::filesystem::path package_root;
  std::vector<std::string> tried;  // the interpreters tried, for the message
};
/// The package's folder is $FLEXARM_PYTHONPATH, else EXE/../lib/python3/dist-packages, else
/// EXE/python; the interpreter $FLEXARM_PYTHON, else the first `python3` along PATH that imports
/// flexarm.report (with numpy and matplotlib) from there.
PythonForFigures findPythonForFigures();

/// Runs `python -m MODULE ARGUMENTS...` with findPythonForFigures()'s interpreter. Returns an
/// empty string on success, else why it could not run (no interpreter: which were tried) or how
/// it failed.
std::string runPythonModule(const std::string& module, const std::vector<std::string>& arguments);

/// `text` quoted for the POSIX shell.
std::string shellQuoted(const std::string& text);

}  // namespace flexarm::cli
