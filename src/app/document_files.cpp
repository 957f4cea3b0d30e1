#include "app/document_files.h"

#include <optional>

#include "app/document_loader.h"
#include "app/painting_exports.h"
#include "paint/document_commands.h"
#include "util/error.h"

namespace overcoat::app {

DocumentFiles::DocumentFiles(DocumentSession& session, std::function<void(Document, const std::string&)> setDocument)
    : session_(session), setDocument_(std::move(setDocument)) {}

void DocumentFiles::useStateDir(const std::string& stateDir) {
  recent_ = std::make_unique<RecentFiles>(stateDir + "/recent.json");
  recovery_ = std::make_unique<RecoveryStore>(stateDir);
  recoveryOffers_ = recovery_->crashedSessions();
  for (const RecoveryCandidate& c : recoveryOffers_)
    session_.post(MessageLevel::Warning, "an earlier session ended without saving; its autosave " + c.autosavePath +
                                             " (" + c.savedAt + ") can be recovered");
}

void DocumentFiles::rememberRecent(const std::string& path) {
  if (!recent_) return;
  try {
    recent_->add(path);
  } catch (const Error& e) {
    session_.post(MessageLevel::Warning, std::string("recent files: ") + e.what());
  }
}

std::vector<std::string> DocumentFiles::recentPaths() const { return recent_ ? recent_->paths() : std::vector<std::string>{}; }

void DocumentFiles::newDocument() {
  session_.enqueue([this] {
    setDocument_(Document(), "");
    session_.post(MessageLevel::Info, "new painting: import a proxy mesh to paint on (File > Import proxy)");
  });
}

void DocumentFiles::open(const std::string& path) {
  session_.enqueue([this, path] {
    auto loaded = std::make_shared<std::optional<LoadedDocument>>();
    const CanvasOptions options = session_.canvas().options();
    session_.startCancellableJob(
        "opening " + path,
        [path, loaded, options](Interrupter& interrupter) { *loaded = loadAnyDocument(path, options, &interrupter); },
        [this, path, loaded](const DocumentSession::JobEnd& end) {
          if (end.cancelled) {
            session_.post(MessageLevel::Info, "opening " + path + " cancelled; the painting open before stays open");
            return;
          }
          if (!loaded->has_value()) {
            // The document open before stays open.
            session_.post(MessageLevel::Error, "cannot open " + path + ": " + end.error);
            return;
          }
          const bool script = (*loaded)->fromInputScript;
          setDocument_(std::move((*loaded)->document), path);
          if (script)
            session_.post(MessageLevel::Info,
                          "replayed the input script " + path + " into a new painting (Save As to keep it)");
          else
            rememberRecent(path);
        });
  });
}

void DocumentFiles::saveNow(const std::string& path, const PaintSettings& settings) {
  if (!(settings == session_.document().state().settings)) session_.execute(setSettingsCommand(settings));
  session_.saveAs(path);  // atomic: temp file, then rename
  session_.post(MessageLevel::Info, "saved " + path);
  rememberRecent(path);
}

void DocumentFiles::saveAs(const std::string& path, std::function<PaintSettings()> settings) {
  session_.enqueue([this, path, settings = std::move(settings)] {
    try {
      saveNow(path, settings());
    } catch (const Error& e) {
      session_.post(MessageLevel::Error, std::string("save failed, the file was left as it was: ") + e.what());
    }
  });
}

void DocumentFiles::exportTo(DocumentExport what, const std::string& path) {
  session_.enqueue([this, what, path] {
    const std::string source = session_.document().path().empty() ? "untitled" : session_.document().path();
    try {
      if (what == DocumentExport::CurvesObj) {
        exportCurvesObj(session_.document().painting(), source, path);
      } else if (what == DocumentExport::CurvesJson) {
        exportCurvesJson(session_.document().painting(), source, path);
      } else {
        // The band fill takes seconds on a big proxy: on the worker, which reads the canvas only.
        // It holds the session, not these files: the session outlives its worker, the files
        // may not (the app destroys them first).
        const std::string proxy = session_.selectedProxy();
        DocumentSession& session = session_;
        session_.startCancellableJob(
            "filling the band and writing " + path,
            [&session, proxy, path](Interrupter& interrupter) {
              exportFieldVdb(session.canvas(), proxy, path, &interrupter);
            },
            [this, path](const DocumentSession::JobEnd& end) {
              if (end.cancelled)
                session_.post(MessageLevel::Info, "field export cancelled; nothing was written to " + path);
              else if (end.error.empty())
                session_.post(MessageLevel::Info, "exported the canvas surface to " + path);
              else
                session_.post(MessageLevel::Error, "field export failed: " + end.error);
            });
        return;
      }
      session_.post(MessageLevel::Info, "exported " + path);
    } catch (const Error& e) {
      session_.post(MessageLevel::Error, std::string("export failed: ") + e.what());
    }
  });
}

void DocumentFiles::documentReplaced() { autosavedRevision_ = session_.document().revision(); }

void DocumentFiles::autosaveTick(double nowSeconds) {
  if (!recovery_ || session_.busy()) return;
  const Document& document = session_.document();
  if (document.revision() == autosavedRevision_ || !document.modified()) return;
  if (nowSeconds - lastAutosaveSeconds_ < autosaveIntervalSeconds_) return;
  lastAutosaveSeconds_ = nowSeconds;
  autosavedRevision_ = document.revision();
  try {
    recovery_->autosave(document.painting(), document.path());
  } catch (const Error& e) {
    session_.post(MessageLevel::Error, std::string("autosave failed: ") + e.what());
  }
}

void DocumentFiles::recoverFirstOffer() {
  if (recoveryOffers_.empty()) return;
  const RecoveryCandidate c = recoveryOffers_.front();
  recoveryOffers_.erase(recoveryOffers_.begin());
  session_.enqueue([this, c] {
    try {
      Document document = loadDocument(c.autosavePath);
      document.setPath("");     // never overwrite the original without asking: Save As
      document.markUnsaved();   // quitting right after a recovery asks first
      setDocument_(std::move(document), "");
      RecoveryStore::discard(c);
      session_.post(MessageLevel::Info, "recovered the autosave of " +
                                            (c.sourcePath.empty() ? std::string("an unsaved painting") : c.sourcePath) +
                                            " from " + c.savedAt + "; save it to keep it");
    } catch (const Error& e) {
      session_.post(MessageLevel::Error, std::string("cannot recover: ") + e.what());
    }
  });
}

void DocumentFiles::discardFirstOffer() {
  if (recoveryOffers_.empty()) return;
  RecoveryStore::discard(recoveryOffers_.front());
  recoveryOffers_.erase(recoveryOffers_.begin());
}

}  // namespace overcoat::app
