#include "util/durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "util/error.h"

namespace overcoat {
namespace {

// fsync of a file or folder by name. Linux flushes a file's data through any descriptor of
// it, so one opened for reading serves files other writers (stb, OpenVDB, ffmpeg) closed.
bool syncPath(const std::string& path, bool folder) {
  const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  return ::close(fd) == 0 && synced;
}

}  // namespace

DurableFile::DurableFile(std::string path, bool keepExtension) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  const fs::path target(path_);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IoError(path_, "", "cannot be written: the folder " + folder.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path_, "", "is a directory");
  // Same folder as the target, so the rename cannot cross file systems.
  temp_ = path_ + ".tmp." + std::to_string(::getpid()) + (keepExtension ? target.extension().string() : std::string());
}

DurableFile::~DurableFile() {
  if (fd_ >= 0) ::close(fd_);
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

void DurableFile::write(std::string_view content) {
  if (committed_) throw IoError(path_, "", "was already written");
  if (fd_ < 0) fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path_, "", "cannot be written (is its folder writable?)");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd_, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError(path_, "", "writing failed (disk full?)");
    done += static_cast<std::size_t>(n);
  }
}

void DurableFile::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fd_ >= 0) {
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!closed) throw IoError(path_, "", "writing failed (disk full?)");
  }
  if (committed_ || !fs::is_regular_file(temp_, ec)) throw IoError(path_, "", "nothing was written");
  // On disk before the rename, so a power cut cannot leave the new name on empty blocks.
  if (!syncPath(temp_, false)) throw IoError(path_, "", "writing failed (disk full?)");
  fs::rename(temp_, path_, ec);
  if (ec) throw IoError(path_, "", "cannot replace the file: " + ec.message());
  committed_ = true;
  // The rename itself is durable once the folder is: without this a power cut can bring
  // back the old name.
  const fs::path target(path_);
  if (!syncPath(target.has_parent_path() ? target.parent_path().string() : std::string("."), true))
    throw IoError(path_, "", "was written, but its folder could not be flushed to disk");
}

void writeFileDurably(const std::string& path, const std::string& content) {
  DurableFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace overcoat
