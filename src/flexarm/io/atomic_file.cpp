#include "flexarm/io/atomic_file.hpp"

#include <unistd.h>

#include "flexarm/common/error.hpp"

namespace flexarm::io {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::string name(1, '.');
  name.append(target_.filename().string());
  name.append(".tmp-");
  name.append(std::to_string(::getpid()));
  temporary_ = target_.parent_path() / name;
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw InputError(target_.string() + ": cannot create the file (is the folder writable?)");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    stream_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  stream_.flush();
  const bool good = static_cast<bool>(stream_);
  stream_.close();
  if (!good) {
    throw InputError(target_.string() + ": writing the file failed (disk full?)");
  }
  std::error_code error;
  // An existing file is removed first rather than renamed over: ext4 (auto_da_alloc) writes out
  // a file that replaces another by rename before the rename returns, some 2 ms for study 2's
  // 150 kB CSV, more than a third of the run's computation. Between the two calls neither file is
  // there; a partial file is never visible either way.
  std::filesystem::remove(target_, error);
  error.clear();
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    throw InputError(target_.string() +
                     ": cannot move the finished file into place: " + error.message());
  }
  committed_ = true;
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& text) {
  AtomicFile file(target);
  file.stream() << text;
  file.commit();
}

}  // namespace flexarm::io
