#pragma once
// Atomic saves (DESIGN.md §8): the content goes to a temporary file beside the target,
// which is renamed over the target only once it is completely written.

#include <string>

namespace overcoat {

// Writes content to path atomically. Throws IoError naming path when the folder does not
// exist or is not writable, or the write fails; the target is then left as it was.
void writeFileAtomically(const std::string& path, const std::string& content);

// Two-phase form, for saving several files only if all can be written: write() creates the
// temporary file, commit() renames it over the target. The destructor removes a temporary
// file that was never committed.
class PendingFile {
 public:
  explicit PendingFile(std::string path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  // Throws IoError as writeFileAtomically.
  void write(const std::string& content);
  void commit();

 private:
  std::string path_;
  std::string temp_;
  bool written_ = false;
};

}  // namespace overcoat
