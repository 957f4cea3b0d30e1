#pragma once
// The one way OverCoat writes an output file (DESIGN.md §8): paintings, reports, PNG stills
// and frames, .vdb level sets, videos, autosaves. The content goes to a temporary file
// beside the target (NAME.tmp.PID), which is flushed to disk, renamed over the target, and
// the folder flushed after it. A crash, a SIGKILL or a power cut at any moment leaves
// either the previous file or the new one, complete; never a torn one.

#include <string>
#include <string_view>

namespace overcoat {

class DurableFile {
 public:
  // Throws IoError naming `path` when its folder does not exist or it is a directory.
  // keepExtension: the temporary name ends in the target's extension too (NAME.tmp.PID.EXT),
  // for writers that choose a format by it (ffmpeg).
  explicit DurableFile(std::string path, bool keepExtension = false);
  // Removes the temporary file unless it was committed.
  ~DurableFile();
  DurableFile(const DurableFile&) = delete;
  DurableFile& operator=(const DurableFile&) = delete;

  const std::string& path() const { return path_; }
  // Where a writer that needs a file name (stb, OpenVDB, ffmpeg) writes the content.
  const std::string& tempPath() const { return temp_; }

  // Appends `content` to the temporary file (the first call creates it), so a large output
  // can be written in pieces. Throws IoError (unwritable folder, disk full).
  void write(std::string_view content);
  // Flushes the temporary file, renames it over the target, flushes the folder. Throws
  // IoError when nothing was written or a step fails; the target is then as it was.
  void commit();

 private:
  std::string path_, temp_;
  int fd_ = -1;  // the temporary file while it is being written
  bool committed_ = false;
};

// write() and commit() of one DurableFile.
void writeFileDurably(const std::string& path, const std::string& content);

}  // namespace overcoat
