// The app's side of the document (app.h): a finished pen gesture becomes a stroke, a sculpt
// or an erase for the session (document_session.h); an opened document sets up the view.

#include <GLFW/glfw3.h>

#include "app/app.h"

namespace overcoat::app {

void App::finishStroke() {
  if (picksStrokes(settings_.tool)) {
    const double radiusPixels = 0.5 * settings_.brush.widthPixels + 4.0;
    if (settings_.tool == PaintTool::Erase)
      session_.erase(erasePath_, radiusPixels, captureCamera_);
    else
      session_.pin(erasePath_, radiusPixels, captureCamera_, !unpinning_);
    erasePath_.clear();
    return;
  }
  ScriptAction action;
  capture_.end(action.sPixels, action.pressure);
  if (action.sPixels.size() < 2) {
    post(MessageLevel::Info, "a click paints nothing: drag to paint a stroke");
    return;
  }
  const std::uint64_t id = ++releasedStrokes_;
  stats_.strokeReleased(id, FrameStats::Clock::now(), action.sPixels.size());
  pendingStrokes_.push_back({id, action.sPixels, action.pressure, settings_.brush, settings_.tool == PaintTool::Sculpt,
                             captureCamera_, false, 0});
  if (settings_.tool == PaintTool::Sculpt) {
    action.type = ActionType::Sculpt;
    action.tool.level = settings_.level;
    action.heightWorld = settings_.sculptHeightWorld;
    action.radiusWorld = settings_.sculptRadiusWorld;
  } else {
    action.type = ActionType::Stroke;
    action.tool = settings_.toolSettings();
    action.hasJitter = settings_.jitter.amount > 0.0;
    action.brush = settings_.brush;
  }
  session_.paint(std::move(action), captureCamera_, settings_,
                 [this, id](bool added) {
                   stats_.strokeEmbedded(id, session_.document().revision(), added);
                   for (auto it = pendingStrokes_.begin(); it != pendingStrokes_.end(); ++it) {
                     if (it->id != id) continue;
                     if (!added) {
                       pendingStrokes_.erase(it);
                     } else {
                       it->embedded = true;
                       it->revision = session_.document().revision();
                     }
                     break;
                   }
                 });
}

void App::setDocument(Document document, const std::string& origin) {
  session_.replaceDocument(std::move(document), origin);
  pendingStrokes_.clear();  // the new document numbers its revisions afresh
  stats_.documentReplaced();
  settings_ = session_.document().state().settings;
  files_.documentReplaced();
  const DocumentState& state = session_.document().state();
  if (!state.cameras.empty())
    viewport_.setFrom(state.cameras.front().camera);
  else
    frameAll();
}

void App::frameAll() {
  const Aabb bounds = session_.contentBounds();
  if (bounds.empty()) return;
  viewport_.frame(bounds);
  viewDirty_ = true;
}

}  // namespace overcoat::app
