#pragma once
// Test corpora of scenario files whose first line announces what each must give
// ("# expect: ..." for a refusal, "# warns: ..." for a warning).

#include <filesystem>
#include <fstream>
#include <string>

namespace flexarm::testing {

/// The rest of the file's first line after `marker`, or empty when it does not start with it.
inline std::string announcedLine(const std::filesystem::path& file, const std::string& marker) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  return first.rfind(marker, 0) == 0 ? first.substr(marker.size()) : std::string();
}

}  // namespace flexarm::testing
