#pragma once
// The most recently opened or saved paintings, newest first, kept in recent.json in the
// app's state folder.

#include <string>
#include <vector>

namespace overcoat::app {

class RecentFiles {
 public:
  // Reads `file` (a missing or unreadable list starts empty: it is a convenience).
  explicit RecentFiles(std::string file, std::size_t maxEntries = 10);

  // Moves `path` (made absolute) to the front and writes the list atomically. Throws IoError.
  void add(const std::string& path);
  void remove(const std::string& path);
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  void write() const;
  std::string file_;
  std::size_t maxEntries_;
  std::vector<std::string> paths_;
};

}  // namespace overcoat::app
