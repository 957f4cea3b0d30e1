// The app's files that need the window or GL (app.h): the unsaved-changes guard, Save
// falling back to the Save As dialog, and the PNG and turntable exports. The rest is
// DocumentFiles (document_files.h). Every failure is a message, never a crash.

#include <GLFW/glfw3.h>

#include <filesystem>

#include "app/app.h"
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

void App::save() {
  if (session_.document().path().empty()) {
    openPathDialog(PathPurpose::SaveAs, "painting.json");
    return;
  }
  files_.saveAs(session_.document().path(), [this] { return settings_; });
}

void App::exportTo(PathPurpose purpose, const std::string& path) {
  switch (purpose) {
    case PathPurpose::ExportObj: files_.exportTo(DocumentExport::CurvesObj, path); return;
    case PathPurpose::ExportCurves: files_.exportTo(DocumentExport::CurvesJson, path); return;
    case PathPurpose::ExportVdb: files_.exportTo(DocumentExport::FieldVdb, path); return;
    case PathPurpose::ExportPng:
    case PathPurpose::ExportTurntable: break;
    default: return;
  }
  // The renders: as session tasks, so they see the document as the edits before them left it.
  session_.enqueue([this, purpose, path] {
    try {
      if (purpose == PathPurpose::ExportPng) {
        if (!renderer_) throw ArgumentError("PNG export", "nothing to render");
        const Camera base = viewCamera();
        const Camera camera = exportWidth_ > 0 && exportHeight_ > 0 ? base.withSize(exportWidth_, exportHeight_) : base;
        RenderOptions options = renderOptions_;
        options.showProxies = false;  // the painting, as `overcoat render` draws it
        writePngAtomic(path, renderer_->render(camera, options));
        viewDirty_ = true;
        post(MessageLevel::Info, "exported " + path);
        return;
      }
      std::error_code ec;
      fs::create_directories(path, ec);
      if (!fs::is_directory(path)) throw IoError(path, "", "cannot create the turntable folder: " + ec.message());
      turntable_ = Turntable{path, std::max(turntableFrames_, 1), 0, viewCamera()};  // one frame per UI frame (stepTurntable)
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

}  // namespace overcoat::app
