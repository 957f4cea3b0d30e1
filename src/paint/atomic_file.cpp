#include "paint/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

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
  {
    std::ofstream out(temp_, std::ios::binary | std::ios::trunc);
    if (!out) {
      temp_.clear();
      throw IoError(path_, "", "cannot be written (does its folder exist and is it writable?)");
    }
    out << content;
    out.flush();
    if (!out) throw IoError(path_, "", "writing failed (disk full?)");
  }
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
