#pragma once
// Runs a third-party mesh importer in a forked child process, with a wall-clock limit and
// an address-space budget, and brings its mesh back through a socket. assimp 5.2 can loop
// forever or crash on malformed files (fuzz findings, docs/hardening.md); here either
// becomes a FormatError naming the file, and the program goes on.

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct ChildImportLimits {
  double seconds = 120.0;      // wall clock for the child; past it, it is killed
  std::size_t extraBytes = 0;  // address space the child may add to what it inherits; 0: no limit
                               // (always 0 under AddressSanitizer, whose shadow memory it would break)
};

// What a child runs for one request: the file, and the most triangles it may read.
using ChildImport = std::function<TriangleMesh(const std::string& path, std::size_t maxTriangles)>;

// A child process kept between imports, for callers that import many files: the mesh fuzz
// target, where under ASan a fork costs ~35 ms and the import of a small file a few. The
// child starts on the first import. A crash or a hang costs only the file that caused it:
// the child is reaped (or killed) and the next import starts a fresh one. Its address-space
// budget is set once, when it starts. One import at a time (imports from several threads
// wait for each other).
class ImportChild {
 public:
  ImportChild(ChildImport import, std::size_t extraBytes);
  ~ImportChild();
  ImportChild(const ImportChild&) = delete;
  ImportChild& operator=(const ImportChild&) = delete;

  // The child's mesh for `path`. Its Error (IoError, FormatError, ArgumentError) is rethrown
  // here with its file, place and problem; running out of the budget, passing `seconds`, a
  // crash or any other failure is a FormatError on `path`.
  TriangleMesh import(const std::string& path, std::size_t maxTriangles, double seconds);

 private:
  void start(const std::string& path);
  void reap(bool kill);  // waits for the child (killing it first if asked); no child after it

  ChildImport import_;
  std::size_t extraBytes_;
  pid_t pid_ = -1;
  int socket_ = -1;  // the parent's end of the socket pair
  int status_ = 0;   // the last reaped child's wait status
  std::mutex mutex_;
};

// One import in a fresh child process (an ImportChild used once).
TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits = {});

}  // namespace overcoat
