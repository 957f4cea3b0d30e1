#pragma once
// The painting app: one GLFW window with Dear ImGui panels over the rendered painting.
// The frame loop follows the Dear ImGui GLFW/OpenGL3 example (poll, new frame, UI, render,
// swap) inside this object; there are no globals. Real GLFW callbacks and scripted events
// (--play) call the same input handlers below.
//
// The document, its canvas, the worker and the task FIFO are the DocumentSession
// (document_session.h, GL-free); every change to the document goes through it. Its files
// (open, save, recent, autosave, recovery, the exports without GL) are DocumentFiles
// (document_files.h, GL-free too).

#include <set>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/app_options.h"
#include "app/document_files.h"
#include "app/document_session.h"
#include "app/frame_stats.h"
#include "app/input_event.h"
#include "app/message_log.h"
#include "app/navigation.h"
#include "app/script_player.h"
#include "app/stroke_capture.h"
#include "app/viewport_camera.h"
#include "paint/document.h"
#include "paint/document_canvas.h"
#include "render/painting_renderer.h"

struct GLFWwindow;

namespace overcoat::app {

class WindowGlContext;
class ViewTexture;
class TabletPressure;

// What a file-path dialog is asked for.
enum class PathPurpose { Open, SaveAs, ImportProxy, ReplaceProxy, ExportObj, ExportCurves, ExportVdb, ExportPng, ExportTurntable };

class App {
 public:
  // Opens the window (throws when there is no display or no OpenGL 3.3) and starts loading
  // options.file; a file that cannot be opened is a message, not an exception. `events`:
  // the --play events (event_script.h), played one per frame once the file has loaded.
  App(AppOptions options, std::vector<InputEvent> events);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // The frame loop. Returns the exit code: 0, or 1 when a scripted run could not write its
  // --screenshot or --save output.
  int run();

  // Input handlers. Positions in window pixels, origin top-left; mods: kMod* bits.
  void onCursorPos(const Vec2& pWindow);
  void onMouseButton(MouseButton button, bool pressed, int mods);
  void onScroll(const Vec2& pWindow, double steps, int mods);
  void onKey(int key, bool pressed, int mods);
  void onChar(unsigned int codepoint);
  void onToolChange(const ToolChange& change);
  void onBrushChange(const BrushChange& change);

  const MessageLog& messages() const { return messages_; }

 private:
  // --- frame loop (app.cpp)
  void initWindow();
  void initImGui();
  void frame();
  void dispatch(const InputEvent& event);
  void feedImGuiPointer();
  void renderView();
  // Renders the view and copies it into the view texture.
  void showView(const RenderOptions& options);
  void drawViewport();
  // A stroke in 2D on the viewport, as the brush will render it (pressure scales width and
  // opacity); a sculpt as a thin orange line.
  void drawStroke2d(const std::vector<Vec2>& pointsPixels, const std::vector<double>& pressures, const Brush& brush,
                    bool sculpt) const;
  bool overUi(const Vec2& pWindow) const;
  Vec2 toCameraPixels(const Vec2& pWindow) const;
  Camera viewCamera() const;
  // The level preview the view should show now (docs/app.md), or none.
  std::optional<LevelPreview> wantedLevelPreview() const;
  double inputTimeSeconds() const;
  void post(MessageLevel level, const std::string& text);

  // --- strokes to the session, documents into the view (app_document.cpp)
  void finishStroke();
  // The session's replaceDocument, then the view: the tool settings and the first camera.
  void setDocument(Document document, const std::string& origin);
  void frameAll();

  // --- files: what needs the window or GL (app_files.cpp); the rest is files_
  void save();  // Save, or Save As when the document has no file yet
  void exportTo(PathPurpose purpose, const std::string& path);
  void stepTurntable();
  void guardUnsaved(std::function<void()> then);

  // --- panels (app_panels.cpp)
  void drawUi();
  void drawMenuBar();
  void drawSidePanel();
  void drawToolSection();
  void drawBrushSection();
  void drawBrushTipChoice(Brush& brush);
  void drawProxySection();
  void drawCameraSection();
  void drawHistorySection();
  void drawStatsSection();
  void drawCacheSection();
  void drawMessagesSection();
  void drawPathDialog();
  void drawConfirmDialog();
  void drawRecoveryWindow();
  void drawToast();
  void openPathDialog(PathPurpose purpose, std::string initial);
  void rememberUiRect();

  AppOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<WindowGlContext> context_;
  std::unique_ptr<ViewTexture> viewTexture_;
  std::unique_ptr<TabletPressure> tablet_;
  bool imguiReady_ = false;

  // The model (messages_ first: the session posts to it) and the view of it.
  MessageLog messages_;
  DocumentSession session_;
  DocumentFiles files_;
  PaintSettings settings_;          // what the next stroke uses (committed with it)
  std::uint64_t sceneChanges_ = ~std::uint64_t(0);       // session_.changes() scene_ shows
  std::uint64_t renderedRevision_ = ~std::uint64_t(0);  // the document revision scene_ holds
  std::uint64_t shownRevision_ = 0;                      // what the view texture shows
  std::unique_ptr<RenderScene> scene_;
  std::unique_ptr<PaintingRenderer> renderer_;
  RenderOptions renderOptions_;
  FrameTimings lastFrame_;
  double lastRenderMs_ = 0.0;
  bool viewDirty_ = true;
  bool proxyPreviewFailed_ = false;            // this renderer could not load a proxy
  std::set<std::string> reportedTipErrors_;    // brush tip errors already shown
  bool showLevelPreview_ = true;               // the level set of the selected proxy, translucent
  std::optional<LevelPreview> renderedLevelPreview_;  // what the view texture shows

  // Input.
  Vec2 pointerWindow_ = Vec2::Zero();
  bool buttonDown_[3] = {false, false, false};
  bool pressedThisFrame_[3] = {false, false, false};
  Gesture gesture_ = Gesture::None;
  MouseButton gestureButton_ = MouseButton::Left;
  Vec2 gestureLastWindow_ = Vec2::Zero();
  NavigationStyle navigation_ = NavigationStyle::Blender;
  StrokeCapture capture_;
  Camera captureCamera_;            // the view the stroke in progress is painted in
  // Released strokes, drawn in 2D until the frame that shows them embedded (or until
  // they are refused), so the pen's mark never blinks out while the worker embeds.
  struct PendingStroke {
    std::uint64_t id = 0;            // this run's count of released strokes
    std::vector<Vec2> pointsPixels;  // camera pixels of `camera`
    std::vector<double> pressures;
    Brush brush;
    bool sculpt = false;
    Camera camera;
    bool embedded = false;
    std::uint64_t revision = 0;      // the document revision that holds it, once embedded
  };
  std::deque<PendingStroke> pendingStrokes_;
  std::uint64_t releasedStrokes_ = 0;
  std::vector<Vec2> erasePath_;     // camera pixels (the eraser's or the pin tool's path)
  bool unpinning_ = false;          // the pin tool unpins
  bool turntablePreview_ = false;
  ViewportCamera viewport_;
  Vec2 windowToCamera_ = Vec2::Ones();
  std::vector<std::array<float, 4>> uiRects_;      // x0, y0, x1, y1 of this frame's windows
  std::vector<std::array<float, 4>> lastUiRects_;  // those of the frame before, for hit tests
  bool uiWantsKeyboard_ = false;
  bool uiItemActive_ = false;
  bool popupOpen_ = false;
  std::string windowTitle_;

  // Scripted run.
  ScriptPlayer script_;
  int settleFrames_ = 0;
  long frameCount_ = 0;
  bool scriptStarted_ = false;
  bool scriptOutputsDone_ = false;
  bool finished_ = false;
  int exitCode_ = 0;

  // Dialogs and the exports that render.
  bool pathDialogOpen_ = false;
  PathPurpose pathPurpose_ = PathPurpose::Open;
  std::string pathInput_;
  std::function<void()> confirmThen_;
  bool confirmRequested_ = false;
  bool pathDialogRequested_ = false;
  struct Turntable {
    std::string folder;
    int frames = 72;
    int next = 0;
    Camera base;
  };
  std::optional<Turntable> turntable_;
  int turntableFrames_ = 72;
  int exportWidth_ = 0, exportHeight_ = 0;  // 0: the window's size

  // Panel state.
  char cameraName_[64] = "view";
  char presetName_[64] = "preset";
  char tipFile_[512] = "";                               // the brush panel's tip file field
  std::optional<std::vector<std::string>> bundledTips_;  // read when the brush panel first shows
  std::array<float, 3> proxyTranslate_ = {0, 0, 0};
  std::array<float, 3> proxyRotateDeg_ = {0, 0, 0};
  float proxyScale_ = 1.0f;
  std::string proxyTransformFor_;   // the proxy the fields above were read from

  FrameStats stats_;
  FrameStats::Clock::time_point startTime_ = FrameStats::Clock::now();
  bool openRecorded_ = false;
};

}  // namespace overcoat::app
