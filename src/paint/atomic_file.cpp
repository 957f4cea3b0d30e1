#include "paint/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cerrno>

#include "util/error.h"

namespace overcoat {

PendingFile::PendingFile(std::string path) : path_(std::move(path)) {}

PendingFile::~PendingFile() {
  if (!temp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void PendingFile::write(const std::string& content) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec)) throw IoError(path_, "", "is a directory");
  // Same folder as the target, so the rename cannot cross file systems.
  temp_ = path_ + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    temp_.clear();
    throw IoError(path_, "", "cannot be written (does its folder exist and is it writable?)");
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw IoError(path_, "", "writing failed (disk full?)");
    }
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename, so a power cut cannot leave the new name on empty blocks.
  const bool synced = ::fsync(fd) == 0;
  if (::close(fd) != 0 || !synced) throw IoError(path_, "", "writing failed (disk full?)");
  written_ = true;
}

void PendingFile::commit() {
  if (!written_) throw IoError(path_, "", "nothing was written");
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw IoError(path_, "", "cannot replace the file: " + ec.message());
  temp_.clear();
  written_ = false;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  PendingFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace overcoat
