// The window, the frame loop and the input path of the app (app.h). Panels are in
// app_panels.cpp, document tasks in app_document.cpp, files in app_files.cpp.

#include "app/app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "app/app_state_dir.h"
#include "app/tablet_pressure.h"
#include "app/view_texture.h"
#include "app/window_gl_context.h"
#include "render/gl_error.h"
#include "render/png_writer.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT &&
              kModSuper == GLFW_MOD_SUPER);

constexpr int kSettleFrames = 3;           // frames for ImGui windows to lay out before a capture
constexpr double kScriptFrameSeconds = 1.0 / 60.0;  // scripted time per frame (pressure from speed)
constexpr double kPixelsPerZoomStep = 40.0;          // a zoom drag of this many pixels is one wheel step

// A point in camera pixels in window pixels, as ImGui draws.
ImVec2 toWindowPoint(const Vec2& pCamera, const Vec2& windowToCamera) {
  return ImVec2(float(pCamera.x() / windowToCamera.x()), float(pCamera.y() / windowToCamera.y()));
}

App* appOf(GLFWwindow* window) { return static_cast<App*>(glfwGetWindowUserPointer(window)); }

int currentMods(GLFWwindow* w) {
  int mods = 0;
  if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS) mods |= kModShift;
  if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS) mods |= kModCtrl;
  if (glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS) mods |= kModAlt;
  return mods;
}

}  // namespace

App::App(AppOptions options, std::vector<InputEvent> events)
    : options_(std::move(options)),
      session_(messages_, [] { return glfwGetTime(); }),
      files_(session_, [this](Document document, const std::string& origin) { setDocument(std::move(document), origin); }),
      script_(std::move(events)) {
  if (const char* s = std::getenv("OVERCOAT_APP_AUTOSAVE_SECONDS"); s && *s) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end && *end == '\0' && v >= 0.0) files_.setAutosaveIntervalSeconds(v);
  }
  initWindow();
  initImGui();
  renderOptions_.showProxies = true;
  renderOptions_.background = Vec4(0.93, 0.93, 0.92, 1.0);
  try {
    files_.useStateDir(appStateDir());
  } catch (const Error& e) {
    post(MessageLevel::Warning, std::string("autosave and recent files are off: ") + e.what());
  }
  if (tablet_->available()) post(MessageLevel::Info, "tablet pressure from " + tablet_->deviceName());
  frameAll();
  if (!options_.file.empty()) files_.open(options_.file);
}

App::~App() {
  if (context_) context_->makeCurrent();
  renderer_.reset();
  scene_.reset();
  viewTexture_.reset();
  if (imguiReady_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  context_.reset();
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void App::initWindow() {
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "overcoat-app: GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) throw GlError("window", "GLFW cannot start (is there a display? run under xvfb-run for headless use)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
  window_ = glfwCreateWindow(options_.widthPixels, options_.heightPixels, "OverCoat", nullptr, nullptr);
  if (!window_) throw GlError("window", "cannot open a window with an OpenGL 3.3 core context");
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.scripted() ? 0 : 1);
  context_ = std::make_unique<WindowGlContext>(window_);
  viewTexture_ = std::make_unique<ViewTexture>(*context_);
  tablet_ = std::make_unique<TabletPressure>();

  // Every callback goes to the same handlers scripted events call.
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { appOf(w)->onCursorPos(Vec2(x, y)); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    if (button > GLFW_MOUSE_BUTTON_MIDDLE) return;
    const MouseButton b = button == GLFW_MOUSE_BUTTON_LEFT ? MouseButton::Left
                          : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right : MouseButton::Middle;
    appOf(w)->onMouseButton(b, action == GLFW_PRESS, mods);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    appOf(w)->onScroll(Vec2(x, y), dy, currentMods(w));
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    appOf(w)->onKey(key, action != GLFW_RELEASE, mods);
  });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned int c) { appOf(w)->onChar(c); });
}

void App::initImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // panels start where the app puts them; scripted runs stay reproducible
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  // Callbacks are ours (above); they forward to the backend's.
  ImGui_ImplGlfw_InitForOpenGL(window_, false);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imguiReady_ = true;
}

int App::run() {
  while (!finished_) {
    if (glfwWindowShouldClose(window_)) {
      if (options_.scripted() || !session_.document().modified()) break;
      glfwSetWindowShouldClose(window_, GLFW_FALSE);
      guardUnsaved([this] { finished_ = true; });
    }
    const bool animating = options_.scripted() || !options_.screenshotPath.empty() || session_.busy() ||
                           gesture_ != Gesture::None || turntablePreview_ || turntable_ || viewDirty_ || frameCount_ < 5;
    if (animating)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.25);  // wakes for autosave even when nothing happens
    frame();
  }
  if (!options_.statsPath.empty()) {
    try {
      stats_.write(options_.statsPath);
    } catch (const Error& e) {
      post(MessageLevel::Error, std::string("--stats: ") + e.what());
      exitCode_ = 1;
    }
  }
  return exitCode_;
}

void App::frame() {
  const auto frameStart = FrameStats::Clock::now();
  ++frameCount_;
  const bool playing = !options_.playPath.empty() || !options_.screenshotPath.empty() || options_.scripted();
  // Events start once the file has loaded and the panels have been laid out once.
  if (playing && !session_.busy() && frameCount_ > kSettleFrames) scriptStarted_ = true;
  if (scriptStarted_)
    if (const InputEvent* e = script_.next()) dispatch(*e);
  session_.pump();
  stepTurntable();
  files_.autosaveTick(glfwGetTime());
  if (turntablePreview_) {
    viewport_.orbit(-2.0, 0.0);
    viewDirty_ = true;
  }

  int fbW = 0, fbH = 0, winW = 0, winH = 0;
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  glfwGetWindowSize(window_, &winW, &winH);
  if (winW > 0 && winH > 0) windowToCamera_ = Vec2(double(fbW) / winW, double(fbH) / winH);
  if (fbW > 0 && fbH > 0 && (fbW != viewTexture_->width() || fbH != viewTexture_->height())) viewDirty_ = true;
  if (session_.changes() != sceneChanges_ || !renderer_) {
    // The scene is brought up to date in place; the renderer, its GL objects and the proxy
    // previews whose fields did not change are kept.
    proxyPreviewFailed_ = false;
    const auto updateStart = FrameStats::Clock::now();
    try {
      RenderScene next =
          renderSceneFromPainting(session_.document().painting(), session_.document().path(), true, scene_.get());
      for (const std::string& error : next.brushTipErrors)
        if (reportedTipErrors_.insert(error).second) post(MessageLevel::Error, "brush tip not drawn (its strokes use their shape): " + error);
      attachProxyFields(next, session_.canvas(), false);  // a proxy without a canvas: the session said why
      if (!scene_) scene_ = std::make_unique<RenderScene>();
      *scene_ = std::move(next);
      if (renderer_)
        renderer_->sceneChanged();
      else
        renderer_ = std::make_unique<PaintingRenderer>(*context_, *scene_);
      renderer_->setBackgroundProxyPreviews(true);  // a sculpt's re-meshing never stalls a frame
    } catch (const Error& e) {
      renderer_.reset();
      scene_.reset();
      post(MessageLevel::Error, std::string("cannot draw the painting: ") + e.what());
    }
    stats_.sceneUpdated(std::chrono::duration<double>(FrameStats::Clock::now() - updateStart).count());
    renderedRevision_ = session_.document().revision();
    sceneChanges_ = session_.changes();
    viewDirty_ = true;
  }
  // The level preview follows the tool's level (slider, keys, scripted tool events).
  if (wantedLevelPreview() != renderedLevelPreview_) viewDirty_ = true;
  // A background proxy preview is done: draw it (only polled while proxies are drawn).
  const bool drawsProxies = renderOptions_.showProxies && !proxyPreviewFailed_ && renderer_;
  if (drawsProxies && renderer_->proxyPreviewReady()) viewDirty_ = true;
  const bool rendering = viewDirty_ && fbW > 0 && fbH > 0;
  if (rendering) renderView();

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  feedImGuiPointer();
  ImGui::NewFrame();
  uiRects_.clear();
  drawViewport();
  drawUi();
  ImGui::Render();
  lastUiRects_ = uiRects_;

  const GlFunctions& gl = context_->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Viewport(0, 0, fbW, fbH);
  gl.ClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // Scripted outputs: after the last event, once every task has finished and the view shows it.
  if (scriptStarted_ && !scriptOutputsDone_ && script_.finished() && !session_.busy() && !turntable_ && !viewDirty_ &&
      !(drawsProxies && renderer_ && renderer_->proxyPreviewsPending())) {
    if (++settleFrames_ >= kSettleFrames) {
      scriptOutputsDone_ = true;
      if (!options_.screenshotPath.empty()) {
        try {
          writePngAtomic(options_.screenshotPath, readWindowFramebuffer(*context_));
          post(MessageLevel::Info, "wrote the screenshot " + options_.screenshotPath);
        } catch (const Error& e) {
          post(MessageLevel::Error, std::string("--screenshot: ") + e.what());
          exitCode_ = 1;
        }
      }
      if (!options_.savePath.empty()) {
        try {
          files_.saveNow(options_.savePath, settings_);
        } catch (const Error& e) {
          post(MessageLevel::Error, std::string("--save: ") + e.what());
          exitCode_ = 1;
        }
      }
      if (options_.quitAfterPlay || !options_.savePath.empty()) finished_ = true;
    }
  } else {
    settleFrames_ = 0;
  }
  context_->swapBuffers();

  const auto frameEnd = FrameStats::Clock::now();
  const bool loaded = frameCount_ > kSettleFrames && !session_.busy() && renderer_ && !viewDirty_;
  if (loaded && !openRecorded_) {
    openRecorded_ = true;
    stats_.opened(std::chrono::duration<double>(frameEnd - startTime_).count());
  }
  if (openRecorded_)
    stats_.frameEnded(frameEnd, std::chrono::duration<double>(frameEnd - frameStart).count(), shownRevision_,
                      rendering && renderer_ ? &lastFrame_ : nullptr);
}

void App::dispatch(const InputEvent& e) {
  switch (e.type) {
    case InputEvent::Type::Move:
      onCursorPos(e.pWindow);
      break;
    case InputEvent::Type::Down:
    case InputEvent::Type::Up:
      onCursorPos(e.pWindow);
      onMouseButton(e.button, e.type == InputEvent::Type::Down, e.mods);
      break;
    case InputEvent::Type::Key:
      onKey(e.key, true, e.mods);
      onKey(e.key, false, e.mods);
      break;
    case InputEvent::Type::Scroll:
      onCursorPos(e.pWindow);
      onScroll(e.pWindow, e.scrollSteps, e.mods);
      break;
    case InputEvent::Type::Tool:
      onToolChange(e.tool);
      break;
    case InputEvent::Type::Brush:
      onBrushChange(e.brush);
      break;
    case InputEvent::Type::Wait:  // the player holds the events after it
      break;
  }
}

double App::inputTimeSeconds() const {
  return options_.playPath.empty() ? glfwGetTime() : frameCount_ * kScriptFrameSeconds;
}

void App::feedImGuiPointer() {
  // ImGui's GLFW backend (1.86) polls the OS cursor; the app's pointer state is the truth,
  // for real and scripted input alike.
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(float(pointerWindow_.x()), float(pointerWindow_.y()));
  for (int i = 0; i < 3; ++i) {
    io.MouseDown[i] = buttonDown_[i] || pressedThisFrame_[i];
    pressedThisFrame_[i] = false;
  }
}

void App::onCursorPos(const Vec2& pWindow) {
  const Vec2 delta = pWindow - pointerWindow_;
  pointerWindow_ = pWindow;
  switch (gesture_) {
    case Gesture::Orbit:
      viewport_.orbit(delta.x(), delta.y());
      viewDirty_ = true;
      break;
    case Gesture::Pan: {
      int fbW = 0, fbH = 0;
      glfwGetFramebufferSize(window_, &fbW, &fbH);
      viewport_.pan(delta.x() * windowToCamera_.x(), delta.y() * windowToCamera_.y(), fbH);
      viewDirty_ = true;
      break;
    }
    case Gesture::Zoom:
      viewport_.zoom(-delta.y() / kPixelsPerZoomStep);
      viewDirty_ = true;
      break;
    case Gesture::Paint:
      if (picksStrokes(settings_.tool))
        erasePath_.push_back(toCameraPixels(pWindow));
      else
        capture_.add(toCameraPixels(pWindow), inputTimeSeconds(), tablet_->sample(), settings_.pressureFromSpeed);
      break;
    case Gesture::None:
      break;
  }
}

void App::onMouseButton(MouseButton button, bool pressed, int mods) {
  const int i = static_cast<int>(button);
  if (pressed) {
    buttonDown_[i] = true;
    pressedThisFrame_[i] = true;
    if (gesture_ != Gesture::None || overUi(pointerWindow_)) return;  // one gesture at a time; UI clicks are ImGui's
    const Gesture g = gestureFor(navigation_, button, mods);
    if (g == Gesture::Paint) {
      if (!session_.canvas().exactField(session_.selectedProxy())) {
        post(MessageLevel::Warning, session_.selectedProxy().empty() ? "nothing to paint on: import a proxy mesh first (File > Import proxy)"
                                                            : "proxy '" + session_.selectedProxy() + "' has no canvas: " + session_.canvas().error(session_.selectedProxy()));
        return;
      }
      captureCamera_ = viewCamera();
      if (picksStrokes(settings_.tool))
        erasePath_.assign(1, toCameraPixels(pointerWindow_));
      else
        capture_.begin(toCameraPixels(pointerWindow_), inputTimeSeconds());
    }
    if (g == Gesture::None) return;
    gesture_ = g;
    gestureButton_ = button;
  } else {
    buttonDown_[i] = false;
    if (gesture_ != Gesture::None && button == gestureButton_) {
      if (gesture_ == Gesture::Paint) finishStroke();
      gesture_ = Gesture::None;
    }
  }
}

void App::onScroll(const Vec2& pWindow, double steps, int) {
  if (overUi(pWindow)) {
    ImGui_ImplGlfw_ScrollCallback(window_, 0.0, steps);
    return;
  }
  viewport_.zoom(steps);
  viewDirty_ = true;
}

void App::onKey(int key, bool pressed, int mods) {
  ImGui_ImplGlfw_KeyCallback(window_, key, 0, pressed ? GLFW_PRESS : GLFW_RELEASE, mods);
  if (!pressed || uiWantsKeyboard_) return;
  const bool ctrl = (mods & kModCtrl) != 0, shift = (mods & kModShift) != 0;
  if (ctrl) {
    if (key == GLFW_KEY_Z && shift) session_.redo();
    else if (key == GLFW_KEY_Z) session_.undo();
    else if (key == GLFW_KEY_Y) session_.redo();
    else if (key == GLFW_KEY_S && shift) openPathDialog(PathPurpose::SaveAs, session_.document().path());
    else if (key == GLFW_KEY_S) save();
    else if (key == GLFW_KEY_O) guardUnsaved([this] { openPathDialog(PathPurpose::Open, ""); });
    else if (key == GLFW_KEY_N) guardUnsaved([this] { files_.newDocument(); });
    return;
  }
  if (mods != 0 && mods != kModShift) return;
  switch (key) {
    case GLFW_KEY_HOME: frameAll(); break;
    case GLFW_KEY_ESCAPE:
      capture_.cancel();
      erasePath_.clear();
      if (gesture_ == Gesture::Paint) gesture_ = Gesture::None;
      break;
    case GLFW_KEY_L: settings_.tool = PaintTool::LevelSet; break;
    case GLFW_KEY_H: settings_.tool = PaintTool::Hair; break;
    case GLFW_KEY_F: settings_.tool = PaintTool::Feather; break;
    case GLFW_KEY_S: settings_.tool = PaintTool::Sculpt; break;
    case GLFW_KEY_E: settings_.tool = PaintTool::Erase; break;
    case GLFW_KEY_P: settings_.tool = PaintTool::Pin; break;
    default: break;
  }
}

void App::onChar(unsigned int codepoint) { ImGui_ImplGlfw_CharCallback(window_, codepoint); }

void App::onToolChange(const ToolChange& c) {
  settings_.tool = c.tool;
  if (c.level) settings_.level = *c.level;
  if (c.endLevel) settings_.endLevel = *c.endLevel;
  if (c.heightWorld) settings_.sculptHeightWorld = *c.heightWorld;
  if (c.radiusWorld) settings_.sculptRadiusWorld = *c.radiusWorld;
  if (c.jitterAmount) settings_.jitter.amount = *c.jitterAmount;
}

void App::onBrushChange(const BrushChange& c) {
  if (c.color) settings_.brush.color = *c.color;
  if (c.widthPixels) settings_.brush.widthPixels = *c.widthPixels;
  if (c.shape) settings_.brush.shape = *c.shape;
  if (c.tip) settings_.brush.tip = *c.tip;
}

bool App::overUi(const Vec2& p) const {
  if (popupOpen_ || uiItemActive_) return true;
  for (const auto& r : lastUiRects_)
    if (p.x() >= r[0] && p.x() < r[2] && p.y() >= r[1] && p.y() < r[3]) return true;
  return false;
}

Vec2 App::toCameraPixels(const Vec2& pWindow) const { return pWindow.cwiseProduct(windowToCamera_); }

Camera App::viewCamera() const {
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  return viewport_.camera(std::max(fbW, 1), std::max(fbH, 1));
}

std::optional<LevelPreview> App::wantedLevelPreview() const {
  // Shown while a tool that embeds on the level is active and the level is not 0 (at 0 it
  // is the proxy preview itself), for the selected proxy.
  if (!showLevelPreview_ || proxyPreviewFailed_ || session_.selectedProxy().empty() || settings_.level == 0.0) return std::nullopt;
  if (picksStrokes(settings_.tool)) return std::nullopt;
  return LevelPreview{session_.selectedProxy(), settings_.level};
}

void App::renderView() {
  viewDirty_ = false;
  renderedLevelPreview_ = wantedLevelPreview();
  if (!renderer_) return;
  const auto t0 = std::chrono::steady_clock::now();
  RenderOptions options = renderOptions_;
  if (proxyPreviewFailed_) options.showProxies = false;
  options.levelPreview = renderedLevelPreview_;
  try {
    try {
      showView(options);
    } catch (const Error& e) {
      if (!options.showProxies && !options.levelPreview) throw;
      // A proxy whose file is gone: draw the strokes without the previews, say why once.
      proxyPreviewFailed_ = true;
      post(MessageLevel::Error, std::string("proxy preview off: ") + e.what());
      options.showProxies = false;
      options.levelPreview.reset();
      renderedLevelPreview_.reset();
      showView(options);
    }
  } catch (const Error& e) {
    post(MessageLevel::Error, std::string("cannot draw the view: ") + e.what());
  }
  lastRenderMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  context_->gl().BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void App::showView(const RenderOptions& options) {
  renderer_->renderToTarget(viewCamera(), options, &lastFrame_);
  viewTexture_->copyFrom(*renderer_->target());  // on the GPU: no readback, no upload
  shownRevision_ = renderedRevision_;
}

void App::drawViewport() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  if (viewTexture_->width() > 0)
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(viewTexture_->id())), ImVec2(0, 0), size);

  // The stroke in progress, and released ones until the view shows them embedded.
  while (!pendingStrokes_.empty() && pendingStrokes_.front().embedded && pendingStrokes_.front().revision <= shownRevision_)
    pendingStrokes_.pop_front();
  const Camera view = viewCamera();
  for (const PendingStroke& p : pendingStrokes_)
    if (sameView(p.camera, view)) drawStroke2d(p.pointsPixels, p.pressures, p.brush, p.sculpt);
  if (capture_.active() && !capture_.points().empty())
    drawStroke2d(capture_.points(), capture_.pressures(), settings_.brush, settings_.tool == PaintTool::Sculpt);
  for (std::size_t i = 1; i < erasePath_.size() && gesture_ == Gesture::Paint; ++i)
    draw->AddLine(toWindowPoint(erasePath_[i - 1], windowToCamera_), toWindowPoint(erasePath_[i], windowToCamera_),
                  IM_COL32(230, 40, 40, 120),
                  float(settings_.brush.widthPixels + 8.0));
}

void App::drawStroke2d(const std::vector<Vec2>& points, const std::vector<double>& pressures, const Brush& b,
                       bool sculpt) const {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Pressure scales width and opacity as the brush says (paint/brush.h), as it will render.
    const double p = std::clamp(i < pressures.size() ? pressures[i] : 1.0, 0.0, 1.0);
    const double widthScale = 1.0 + b.pressureToWidth * (p - 1.0), alphaScale = 1.0 + b.pressureToOpacity * (p - 1.0);
    const float w = sculpt ? 2.0f : float(b.widthPixels * widthScale / windowToCamera_.x());
    const ImU32 c = sculpt ? IM_COL32(255, 160, 40, 220)
                           : ImGui::ColorConvertFloat4ToU32(ImVec4(float(b.color[0]), float(b.color[1]), float(b.color[2]),
                                                                   float(b.color[3] * alphaScale)));
    if (i > 0) draw->AddLine(toWindowPoint(points[i - 1], windowToCamera_), toWindowPoint(points[i], windowToCamera_), c, w);
    if (!sculpt) draw->AddCircleFilled(toWindowPoint(points[i], windowToCamera_), 0.5f * w, c);
  }
}

void App::post(MessageLevel level, const std::string& text) { messages_.post(level, text, glfwGetTime()); }

}  // namespace overcoat::app
