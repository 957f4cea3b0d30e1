#pragma once
// Runs a third-party mesh importer in a forked child process, with a wall-clock limit and
// an address-space budget, and brings its mesh back through a pipe. assimp 5.2 can loop
// forever or crash on malformed files (fuzz findings, docs/hardening.md); here either
// becomes a FormatError naming the file, and the program goes on.

#include <cstddef>
#include <functional>
#include <string>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct ChildImportLimits {
  double seconds = 120.0;      // wall clock for the child; past it, it is killed
  std::size_t extraBytes = 0;  // address space the child may add to what it inherits; 0: no limit
                               // (always 0 under AddressSanitizer, whose shadow memory it would break)
};

// Calls `import` in a child process and returns its mesh. The Error it throws (IoError,
// FormatError, ArgumentError) is rethrown here with its file, place and problem; running out
// of the budget, the time limit, a crash or any other failure is a FormatError on `path`.
TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits = {});

}  // namespace overcoat
