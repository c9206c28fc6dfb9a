#include "flexarm/common/read_file.hpp"

#include <array>
#include <fstream>

#include "flexarm/common/error.hpp"

namespace flexarm {

void refuseOversizedInput(const std::string& source, const std::string& kind,
                          std::size_t max_bytes) {
  throw InputError(source + ": the file is larger than " + std::to_string(max_bytes >> 20) +
                   " MiB (" + std::to_string(max_bytes) + " bytes), the most a " + kind +
                   " may have");
}

std::string readFileCapped(const std::filesystem::path& path, const std::string& file_kind,
                           const std::string& kind) {
  return readFileCapped(path, file_kind, kind, kMaxInputFileBytes);
}

std::string readFileCapped(const std::filesystem::path& path, const std::string& file_kind,
                           const std::string& kind, std::size_t max_bytes) {
  std::error_code error;
  std::ifstream file(path, std::ios::binary);
  if (!file || std::filesystem::is_directory(path, error)) {
    throw InputError(path.string() + ": cannot open the " + file_kind);
  }
  // Read in pieces and stop past the limit.
  std::string text;
  std::array<char, 65536> buffer{};
  while (file.read(buffer.data(), buffer.size()) || file.gcount() > 0) {
    text.append(buffer.data(), static_cast<std::size_t>(file.gcount()));
    if (text.size() > max_bytes) {
      refuseOversizedInput(path.string(), kind, max_bytes);
    }
  }
  return text;
}

}  // namespace flexarm
