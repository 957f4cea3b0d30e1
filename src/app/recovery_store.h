#pragma once
// Autosave to recovery files, and recovery after a crash. Each running app owns
// recovery/<pid>/ in the state folder: autosave.json, with the two previous autosaves
// rotated to autosave.1.json and autosave.2.json (a save interrupted by the crash leaves an
// older one), and source.txt naming the document's own file. A clean exit removes the folder;
// a folder whose process is gone is a crashed session, offered on the next start.

#include <optional>
#include <string>
#include <vector>

#include "paint/painting.h"

namespace overcoat::app {

struct RecoveryCandidate {
  std::string folder;        // recovery/<pid>
  std::string autosavePath;  // the newest readable autosave in it
  std::string sourcePath;    // the document it was a copy of ("" for a new one)
  std::string savedAt;       // local time of the autosave, for the offer
};

class RecoveryStore {
 public:
  // Claims recovery/<pid>/ under stateDir. Throws IoError when it cannot be created.
  explicit RecoveryStore(const std::string& stateDir);
  // Removes this session's folder (a clean exit).
  ~RecoveryStore();
  RecoveryStore(const RecoveryStore&) = delete;
  RecoveryStore& operator=(const RecoveryStore&) = delete;

  // Rotates the previous autosaves and writes `painting` (atomically). Throws IoError.
  void autosave(const Painting& painting, const std::string& sourcePath);
  // Crashed sessions' autosaves, newest first.
  std::vector<RecoveryCandidate> crashedSessions() const;
  // Deletes a crashed session's folder (after recovering or declining it).
  static void discard(const RecoveryCandidate& candidate);

  const std::string& folder() const { return folder_; }

 private:
  std::string root_;    // <stateDir>/recovery
  std::string folder_;  // <root>/<pid>
};

}  // namespace overcoat::app
