#pragma once
// Reading a user's file whole, with a limit: a huge file, or an endless one (/dev/zero, a pipe),
// is refused without being held in memory.

#include <cstddef>
#include <filesystem>
#include <string>

namespace flexarm {

/// The largest file a reader of scenarios, specs and manifests accepts.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 20;

/// The file's bytes. Throws InputError "FILE: cannot open the FILE_KIND" when it cannot be read
/// (or is a folder), and "FILE: the file is larger than 1 MiB (1048576 bytes), the most a KIND may
/// have" past kMaxInputFileBytes (yaml-cpp holds some 60 bytes per byte of input; a scenario of the
/// largest arm with a long B-spline is far below this).
[[nodiscard]] std::string readFileCapped(const std::filesystem::path& path,
                                         const std::string& file_kind, const std::string& kind);
/// The same with a limit of `max_bytes` (measured data: 64 MiB, kMaxDataFileBytes).
[[nodiscard]] std::string readFileCapped(const std::filesystem::path& path,
                                         const std::string& file_kind, const std::string& kind,
                                         std::size_t max_bytes);
/// The largest measured-data file `flexarm fit` reads (a minute of ten channels at 10 kHz).
inline constexpr std::size_t kMaxDataFileBytes = std::size_t{64} << 20;

/// The refusal of text longer than kMaxInputFileBytes from `source` (a file, or text given
/// directly), as readFileCapped words it.
[[noreturn]] void refuseOversizedInput(const std::string& source, const std::string& kind,
                                       std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace flexarm
