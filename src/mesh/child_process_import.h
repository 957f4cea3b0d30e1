#pragma once
// Runs a third-party mesh importer in a child process, with a wall-clock limit and an
// address-space budget, and brings its mesh back through a socket. assimp 5.2 can loop
// forever or crash on malformed files (fuzz findings, docs/hardening.md); here either
// becomes a FormatError naming the file, and the program goes on.

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "mesh/import_server.h"
#include "mesh/triangle_mesh.h"

namespace overcoat {

struct ChildImportLimits {
  double seconds = 120.0;      // wall clock for the child; past it, it is killed
  std::size_t extraBytes = 0;  // address space the child may add to what it maps when it starts; 0: no limit
                               // (always 0 under AddressSanitizer, whose shadow memory it would break)
};

// An executable that serves imports (import_helper_main.cpp), started as
// `EXECUTABLE --serve-fd 3 --extra-bytes N` with its socket on descriptor 3.
struct ImportHelper {
  std::string executable;
};

// A child process kept between imports, for callers that import many files: the mesh fuzz
// target, where under ASan starting a child cost ~35 ms and the import of a small file a few. The
// child starts on the first import. A crash or a hang costs only the file that caused it:
// the child is reaped (or killed) and the next import starts a fresh one. Its address-space
// budget is set once, when it starts. One import at a time (imports from several threads
// wait for each other).
class ImportChild {
 public:
  // The child is the helper executable, started by posix_spawn: it shares nothing with this
  // process, so no lock another thread held (TBB's, the allocator's, a worker's) can hang it.
  ImportChild(ImportHelper helper, std::size_t extraBytes);
  // The child is a fork() of this process that runs `import`. Only for a process with no
  // other threads (the child-process tests): a fork copies a lock another
  // thread holds, locked, and a valid file would then fail by timeout.
  ImportChild(ChildImport import, std::size_t extraBytes);
  ~ImportChild();
  ImportChild(const ImportChild&) = delete;
  ImportChild& operator=(const ImportChild&) = delete;

  // The child's mesh for `path`, its warnings appended to `warnings` (if given). Its Error
  // (IoError, FormatError, ArgumentError) is rethrown here with its file, place and problem;
  // running out of the budget, passing `seconds`, a crash or any other failure is a
  // FormatError on `path`; a child that cannot be started, or stops or hangs before it is
  // ready for requests, is an IoError naming the helper (or `path`, forked).
  TriangleMesh import(const std::string& path, std::size_t maxTriangles, double seconds,
                      std::vector<std::string>* warnings = nullptr);

 private:
  void start(const std::string& path);
  void awaitReady(const std::string& path);  // the server's ready byte, or an IoError and no child
  void reap(bool kill);  // waits for the child (killing it first if asked); no child after it

  ImportHelper helper_;  // executable empty: fork and run import_
  ChildImport import_;
  std::size_t extraBytes_;
  pid_t pid_ = -1;
  int socket_ = -1;  // the parent's end of the socket pair
  int status_ = 0;   // the last reaped child's wait status
  std::mutex mutex_;
};

// One import in a fresh forked child process (an ImportChild used once; the same rule on
// threads applies).
TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits = {});

}  // namespace overcoat
