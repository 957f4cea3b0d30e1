// Files of the app (app.h): new, open, save (atomic), save as, recent files, exports,
// turntables, autosave and crash recovery. Every failure is a message, never a crash.

#include <GLFW/glfw3.h>

#include <filesystem>

#include "app/app.h"
#include "app/document_loader.h"
#include "app/painting_exports.h"
#include "app/recent_files.h"
#include "paint/document_commands.h"
#include "render/png_writer.h"
#include "render/turntable.h"
#include "util/error.h"

namespace overcoat::app {
namespace fs = std::filesystem;

void App::guardUnsaved(std::function<void()> then) {
  if (!session_.document().modified() || options_.scripted()) {
    then();
    return;
  }
  confirmThen_ = std::move(then);
  confirmRequested_ = true;
}

void App::newDocument() {
  session_.enqueue([this] {
    setDocument(Document(), "");
    post(MessageLevel::Info, "new painting: import a proxy mesh to paint on (File > Import proxy)");
  });
}

void App::openFile(const std::string& path) {
  session_.enqueue([this, path] {
    auto loaded = std::make_shared<std::optional<LoadedDocument>>();
    auto error = std::make_shared<std::string>();
    const CanvasOptions options = session_.canvas().options();
    session_.startJob(
        "opening " + path,
        [path, loaded, error, options] {
          try {
            *loaded = loadAnyDocument(path, options);
          } catch (const std::exception& e) {
            *error = e.what();
          }
        },
        [this, path, loaded, error] {
          if (!loaded->has_value()) {
            // The document open before stays open.
            post(MessageLevel::Error, "cannot open " + path + ": " + *error);
            return;
          }
          const bool script = (*loaded)->fromInputScript;
          setDocument(std::move((*loaded)->document), path);
          if (script) post(MessageLevel::Info, "replayed the input script " + path + " into a new painting (Save As to keep it)");
          if (recent_ && !script) {
            try {
              recent_->add(path);
            } catch (const Error& e) {
              post(MessageLevel::Warning, std::string("recent files: ") + e.what());
            }
          }
        });
  });
}

void App::saveTo(const std::string& path) {
  // The tools in use are saved with the painting, so it reopens ready to go on.
  if (!(settings_ == session_.document().state().settings)) {
    session_.execute(setSettingsCommand(settings_));
  }
  session_.saveAs(path);  // atomic: temp file, then rename
  post(MessageLevel::Info, "saved " + path);
  if (recent_) {
    try {
      recent_->add(path);
    } catch (const Error& e) {
      post(MessageLevel::Warning, std::string("recent files: ") + e.what());
    }
  }
}

void App::save() {
  if (session_.document().path().empty()) {
    openPathDialog(PathPurpose::SaveAs, "painting.json");
    return;
  }
  const std::string path = session_.document().path();
  session_.enqueue([this, path] {
    try {
      saveTo(path);
    } catch (const Error& e) {
      post(MessageLevel::Error, std::string("save failed, the file was left as it was: ") + e.what());
    }
  });
}

void App::exportTo(PathPurpose purpose, const std::string& path) {
  session_.enqueue([this, purpose, path] {
    const std::string source = session_.document().path().empty() ? "untitled" : session_.document().path();
    try {
      switch (purpose) {
        case PathPurpose::ExportObj:
          exportCurvesObj(session_.document().painting(), source, path);
          break;
        case PathPurpose::ExportCurves:
          exportCurvesJson(session_.document().painting(), source, path);
          break;
        case PathPurpose::ExportPng: {
          if (!renderer_) throw ArgumentError("PNG export", "nothing to render");
          const Camera base = viewCamera();
          const Camera camera = exportWidth_ > 0 && exportHeight_ > 0 ? base.withSize(exportWidth_, exportHeight_) : base;
          RenderOptions options = renderOptions_;
          options.showProxies = false;  // the painting, as `overcoat render` draws it
          writePngAtomic(path, renderer_->render(camera, options));
          viewDirty_ = true;
          break;
        }
        case PathPurpose::ExportTurntable: {
          std::error_code ec;
          fs::create_directories(path, ec);
          if (!fs::is_directory(path)) throw IoError(path, "", "cannot create the turntable folder: " + ec.message());
          turntable_ = Turntable{path, std::max(turntableFrames_, 1), 0, viewCamera()};
          return;  // the frames are rendered one per UI frame (stepTurntable)
        }
        case PathPurpose::ExportVdb: {
          const std::string proxy = session_.selectedProxy();
          auto error = std::make_shared<std::string>();
          session_.startJob(
              "filling the band and writing " + path,
              [this, proxy, path, error] {
                try {
                  exportFieldVdb(session_.canvas(), proxy, path);
                } catch (const std::exception& e) {
                  *error = e.what();
                }
              },
              [this, path, error] {
                if (error->empty())
                  post(MessageLevel::Info, "exported the canvas surface to " + path);
                else
                  post(MessageLevel::Error, "field export failed: " + *error);
              });
          return;
        }
        default:
          return;
      }
      post(MessageLevel::Info, "exported " + path);
    } catch (const Error& e) {
      post(MessageLevel::Error, std::string("export failed: ") + e.what());
    }
  });
}

void App::stepTurntable() {
  if (!turntable_ || !renderer_ || !scene_) return;
  Turntable& t = *turntable_;
  try {
    TurntableSpec spec;
    spec.frames = t.frames;
    RenderOptions options = renderOptions_;
    options.showProxies = false;
    const Camera camera = turntableCamera(*scene_, t.base, spec, t.next);
    writePngAtomic((fs::path(t.folder) / turntableFrameName(t.next)).string(), renderer_->render(camera, options));
    viewDirty_ = true;
    if (++t.next >= t.frames) {
      post(MessageLevel::Info, "wrote " + std::to_string(t.frames) + " turntable frames to " + t.folder);
      turntable_.reset();
    }
  } catch (const Error& e) {
    post(MessageLevel::Error, std::string("turntable stopped: ") + e.what());
    turntable_.reset();
  }
}

void App::autosaveTick() {
  if (!recovery_ || session_.busy()) return;
  const double now = glfwGetTime();
  if (session_.document().revision() == autosavedRevision_ || !session_.document().modified()) return;
  if (now - lastAutosaveSeconds_ < autosaveIntervalSeconds_) return;
  lastAutosaveSeconds_ = now;
  autosavedRevision_ = session_.document().revision();
  try {
    recovery_->autosave(session_.document().painting(), session_.document().path());
  } catch (const Error& e) {
    post(MessageLevel::Error, std::string("autosave failed: ") + e.what());
  }
}

void App::offerRecovery() {
  if (recoveryOffers_.empty()) return;
  const RecoveryCandidate c = recoveryOffers_.front();
  recoveryOffers_.erase(recoveryOffers_.begin());
  session_.enqueue([this, c] {
    try {
      LoadedDocument loaded;
      loaded.document = loadDocument(c.autosavePath);
      loaded.document.setPath("");  // never overwrite the original without asking: Save As
      loaded.document.markUnsaved();  // quitting right after a recovery asks first
      setDocument(std::move(loaded.document), "");
      RecoveryStore::discard(c);
      post(MessageLevel::Info, "recovered the autosave of " + (c.sourcePath.empty() ? std::string("an unsaved painting") : c.sourcePath) +
                                   " from " + c.savedAt + "; save it to keep it");
    } catch (const Error& e) {
      post(MessageLevel::Error, std::string("cannot recover: ") + e.what());
    }
  });
}

}  // namespace overcoat::app
