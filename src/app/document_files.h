#pragma once
// The app's files over its DocumentSession, GL-free (docs/app.md): new, open (a painting
// or an input script, read on the worker), save and save as (atomic), recent files, the
// curve and field exports, autosave and crash recovery. The window adds what needs GL
// (PNG and turntable exports) and the dialogs. Every failure is a message, never a crash.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/document_session.h"
#include "app/recent_files.h"
#include "app/recovery_store.h"
#include "paint/document.h"

namespace overcoat::app {

// The exports that need no GL.
enum class DocumentExport { CurvesObj, CurvesJson, FieldVdb };

class DocumentFiles {
 public:
  // setDocument puts an opened, new or recovered document into the session and the view
  // (the app's setDocument); it runs as a session task.
  DocumentFiles(DocumentSession& session, std::function<void(Document, const std::string& origin)> setDocument);

  // Recent files and autosaves in stateDir (recent.json, recovery/<pid>/); crashed
  // sessions found there become offers. Without this call there are neither. Throws Error
  // (IoError) when the folder cannot be used.
  void useStateDir(const std::string& stateDir);

  // Each queued as a session task; failures are messages.
  void newDocument();
  void open(const std::string& path);
  // Saves the document with the tools in use when the task runs (`settings()`, so it
  // reopens ready to go on; an open queued before it may have changed them).
  void saveAs(const std::string& path, std::function<PaintSettings()> settings);
  void exportTo(DocumentExport what, const std::string& path);

  // Immediate: saves, or throws Error (the file is left as it was).
  void saveNow(const std::string& path, const PaintSettings& settings);

  // Writes an autosave when the document changed since the last one (or since it was
  // opened) and intervalSeconds have passed since the last autosave; nothing while the
  // session is busy.
  void autosaveTick(double nowSeconds);
  // The document now in the session is the autosaved state (it was just opened or replaced).
  void documentReplaced();
  void setAutosaveIntervalSeconds(double seconds) { autosaveIntervalSeconds_ = seconds; }

  // Crashed sessions' autosaves not yet recovered, discarded or postponed, newest first.
  const std::vector<RecoveryCandidate>& recoveryOffers() const { return recoveryOffers_; }
  // The first offer: recover it (a task: an unsaved, untitled copy), discard its files,
  // or put every offer off until the next start.
  void recoverFirstOffer();
  void discardFirstOffer();
  void postponeOffers() { recoveryOffers_.clear(); }

  // Paths opened or saved, newest first (empty without a state folder).
  std::vector<std::string> recentPaths() const;

 private:
  void rememberRecent(const std::string& path);

  DocumentSession& session_;
  std::function<void(Document, const std::string&)> setDocument_;
  std::unique_ptr<RecentFiles> recent_;
  std::unique_ptr<RecoveryStore> recovery_;
  std::vector<RecoveryCandidate> recoveryOffers_;
  std::uint64_t autosavedRevision_ = 0;
  double lastAutosaveSeconds_ = 0.0;
  double autosaveIntervalSeconds_ = 30.0;
};

}  // namespace overcoat::app
