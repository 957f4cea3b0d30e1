#pragma once
// The overcoat command run from a test as a user would, each run logged for the check that
// fails, and the painting most CLI tests start from.

#include <catch2/catch.hpp>
#include <string>

#include "run_command.h"
#include "temp_folder.h"
#include "test_meshes.h"

namespace overcoat::test {

// `overcoat ARGS` (quote arguments yourself), logged with its exit code and output.
inline CommandResult overcoatCli(const std::string& args) {
  const CommandResult r = runCommand(cli() + " " + args);
  UNSCOPED_INFO("$ overcoat " << args << " -> " << r.exitCode << "\n" << r.out << r.err);
  return r;
}

// The painting of data/scripts/sphere_tools.json, painted into `folder`; its path.
inline std::string paintSphereTools(const TempFolder& folder) {
  const std::string painting = folder.file("painting.json");
  REQUIRE(overcoatCli("paint " + dataPath("scripts/sphere_tools.json") + " -o " + painting + " --quiet").exitCode == 0);
  return painting;
}

}  // namespace overcoat::test
