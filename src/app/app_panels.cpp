// The app's panels (app.h): menu bar, the side panel's sections (tool, brush, proxies,
// cameras, history, statistics, cache and display, messages), the file-path and confirm
// dialogs, the recovery offer and the error toast.

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "app/app.h"
#include "app/tablet_pressure.h"
#include "field/sculpt_kernel.h"
#include "paint/document_commands.h"
#include "render/brush_tip_image.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

constexpr float kSidePanelWidth = 280.0f;  // window pixels; the viewport shows through to the right
constexpr double kToastSeconds = 6.0;

const char* purposeTitle(PathPurpose p) {
  switch (p) {
    case PathPurpose::Open: return "Open painting or input script";
    case PathPurpose::SaveAs: return "Save painting as";
    case PathPurpose::ImportProxy: return "Import proxy mesh (OBJ, FBX, PLY, STL, glTF, OFF)";
    case PathPurpose::ReplaceProxy: return "Replace proxy mesh (strokes are re-embedded)";
    case PathPurpose::ExportObj: return "Export stroke centerlines (OBJ)";
    case PathPurpose::ExportCurves: return "Export curves (JSON)";
    case PathPurpose::ExportVdb: return "Export canvas surface (.vdb level set)";
    case PathPurpose::ExportPng: return "Export still (PNG)";
    case PathPurpose::ExportTurntable: return "Export turntable (folder of PNG frames)";
  }
  return "";
}

Mat4 composeTransform(const std::array<float, 3>& t, const std::array<float, 3>& rDeg, float scale) {
  const auto rad = [](float d) { return double(d) * std::numbers::pi / 180.0; };
  Eigen::Affine3d a = Eigen::Translation3d(t[0], t[1], t[2]) * Eigen::AngleAxisd(rad(rDeg[2]), Vec3::UnitZ()) *
                      Eigen::AngleAxisd(rad(rDeg[1]), Vec3::UnitY()) * Eigen::AngleAxisd(rad(rDeg[0]), Vec3::UnitX()) *
                      Eigen::Scaling(double(scale));
  return a.matrix();
}

void decomposeTransform(const Mat4& m, std::array<float, 3>& t, std::array<float, 3>& rDeg, float& scale) {
  for (int i = 0; i < 3; ++i) t[i] = float(m(i, 3));
  const double s = m.block<3, 1>(0, 0).norm();
  scale = float(s > 0.0 ? s : 1.0);
  const Eigen::Matrix3d r = m.block<3, 3>(0, 0) / (s > 0.0 ? s : 1.0);
  const Vec3 e = r.eulerAngles(2, 1, 0);  // z, y, x as composed above
  rDeg = {float(e[2] * 180.0 / std::numbers::pi), float(e[1] * 180.0 / std::numbers::pi), float(e[0] * 180.0 / std::numbers::pi)};
  for (float& angle : rDeg)
    if (std::abs(angle) < 1e-4f) angle = 0.0f;  // no "-0.000" in the fields
}

// The brush tip images shipped in data/brushes (OVERCOAT_BRUSH_DIR overrides the folder),
// sorted by name.
std::vector<std::string> bundledBrushTips() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("OVERCOAT_BRUSH_DIR");
  const fs::path folder = env && *env ? fs::path(env) : fs::path(OVERCOAT_BRUSH_DIR);
  std::vector<std::string> tips;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".png") tips.push_back(fs::absolute(e.path()).lexically_normal().string());
  std::sort(tips.begin(), tips.end());
  return tips;
}

}  // namespace

void App::rememberUiRect() {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  uiRects_.push_back({p.x, p.y, p.x + s.x, p.y + s.y});
}

void App::openPathDialog(PathPurpose purpose, std::string initial) {
  pathPurpose_ = purpose;
  pathInput_ = std::move(initial);
  pathDialogRequested_ = true;
}

void App::drawUi() {
  drawMenuBar();
  drawSidePanel();
  drawRecoveryWindow();
  drawToast();
  drawPathDialog();
  drawConfirmDialog();
  uiWantsKeyboard_ = ImGui::GetIO().WantTextInput;
  uiItemActive_ = ImGui::IsAnyItemActive();
  popupOpen_ = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
  // The title says what is open and whether it has unsaved changes.
  const std::string title = "OverCoat - " + (session_.document().path().empty() ? std::string("untitled") : session_.document().path()) +
                            (session_.document().modified() ? " *" : "");
  if (title != windowTitle_) {
    glfwSetWindowTitle(window_, title.c_str());
    windowTitle_ = title;
  }
}

void App::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  rememberUiRect();
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) guardUnsaved([this] { files_.newDocument(); });
    if (ImGui::MenuItem("Open...", "Ctrl+O")) guardUnsaved([this] { openPathDialog(PathPurpose::Open, ""); });
    const std::vector<std::string> recent = files_.recentPaths();
    if (ImGui::BeginMenu("Open recent", !recent.empty())) {
      for (const std::string& p : recent)
        if (ImGui::MenuItem(p.c_str())) guardUnsaved([this, p] { files_.open(p); });
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) save();
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) openPathDialog(PathPurpose::SaveAs, session_.document().path());
    ImGui::Separator();
    if (ImGui::MenuItem("Import proxy...")) openPathDialog(PathPurpose::ImportProxy, "");
    if (ImGui::BeginMenu("Export")) {
      if (ImGui::MenuItem("Centerlines (OBJ)...")) openPathDialog(PathPurpose::ExportObj, "strokes.obj");
      if (ImGui::MenuItem("Curves (JSON)...")) openPathDialog(PathPurpose::ExportCurves, "curves.json");
      if (ImGui::MenuItem("Canvas surface (.vdb)...", nullptr, false, !session_.selectedProxy().empty()))
        openPathDialog(PathPurpose::ExportVdb, session_.selectedProxy() + ".vdb");
      if (ImGui::MenuItem("Still (PNG)...")) openPathDialog(PathPurpose::ExportPng, "still.png");
      if (ImGui::MenuItem("Turntable (PNG frames)...")) openPathDialog(PathPurpose::ExportTurntable, "turntable");
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) guardUnsaved([this] { finished_ = true; });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session_.document().canUndo())) session_.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, session_.document().canRedo())) session_.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame all", "Home")) frameAll();
    if (ImGui::MenuItem("Blender navigation", nullptr, navigation_ == NavigationStyle::Blender)) navigation_ = NavigationStyle::Blender;
    if (ImGui::MenuItem("Maya navigation", nullptr, navigation_ == NavigationStyle::Maya)) navigation_ = NavigationStyle::Maya;
    ImGui::EndMenu();
  }
  if (session_.busy()) {
    // Long jobs the artist may stop get their progress and a Cancel button at the right.
    const bool cancellable = session_.jobCancellable();
    ImGui::SameLine(ImGui::GetWindowWidth() - (cancellable ? 400.0f : 260.0f));
    ImGui::TextDisabled("%s...", session_.jobLabel().empty() ? "working" : session_.jobLabel().c_str());
    if (cancellable) {
      ImGui::SameLine(ImGui::GetWindowWidth() - 140.0f);
      const int percent = session_.jobPercent();
      if (percent >= 0)
        ImGui::TextDisabled("%3d%%", percent);
      ImGui::SameLine(ImGui::GetWindowWidth() - 80.0f);
      if (ImGui::SmallButton("Cancel")) session_.cancelJob();
    }
  }
  ImGui::EndMainMenuBar();
}

void App::drawSidePanel() {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, ImGui::GetIO().DisplaySize.y - top), ImGuiCond_Always);
  ImGui::Begin("Panels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                       ImGuiWindowFlags_NoTitleBar);
  rememberUiRect();
  if (ImGui::CollapsingHeader("Tool", ImGuiTreeNodeFlags_DefaultOpen)) drawToolSection();
  if (ImGui::CollapsingHeader("Brush", ImGuiTreeNodeFlags_DefaultOpen)) drawBrushSection();
  if (ImGui::CollapsingHeader("Proxies", ImGuiTreeNodeFlags_DefaultOpen)) drawProxySection();
  if (ImGui::CollapsingHeader("Cameras")) drawCameraSection();
  if (ImGui::CollapsingHeader("History")) drawHistorySection();
  if (ImGui::CollapsingHeader("Statistics")) drawStatsSection();
  if (ImGui::CollapsingHeader("Cache and display")) drawCacheSection();
  if (ImGui::CollapsingHeader("Messages")) drawMessagesSection();
  ImGui::End();
}

void App::drawToolSection() {
  int tool = static_cast<int>(settings_.tool);
  ImGui::RadioButton("Level set (L)", &tool, int(PaintTool::LevelSet));
  ImGui::SameLine();
  ImGui::RadioButton("Hair (H)", &tool, int(PaintTool::Hair));
  ImGui::RadioButton("Feather (F)", &tool, int(PaintTool::Feather));
  ImGui::SameLine();
  ImGui::RadioButton("Sculpt (S)", &tool, int(PaintTool::Sculpt));
  ImGui::RadioButton("Erase strokes (E)", &tool, int(PaintTool::Erase));
  ImGui::SameLine();
  ImGui::RadioButton("Pin strokes (P)", &tool, int(PaintTool::Pin));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Pinned strokes stay where they are when the canvas is sculpted under them");
  settings_.tool = static_cast<PaintTool>(tool);

  float level = float(settings_.level);
  if (ImGui::DragFloat(settings_.tool == PaintTool::Hair || settings_.tool == PaintTool::Feather ? "start level" : "level",
                       &level, 0.002f, -2.0f, 2.0f, "%.3f"))
    settings_.level = level;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Field units: 0 is the proxy surface, > 0 outside it");
  if (settings_.tool == PaintTool::Hair || settings_.tool == PaintTool::Feather) {
    float end = float(settings_.endLevel);
    if (ImGui::DragFloat("end level", &end, 0.002f, -2.0f, 2.0f, "%.3f")) settings_.endLevel = end;
  }
  if (settings_.tool == PaintTool::Pin) ImGui::Checkbox("unpin instead", &unpinning_);
  if (settings_.tool != PaintTool::Sculpt && !picksStrokes(settings_.tool)) {
    float jitter = float(settings_.jitter.amount);
    if (ImGui::DragFloat("jitter", &jitter, 0.001f, 0.0f, 1.0f, "%.3f")) settings_.jitter.amount = std::max(0.0f, jitter);
    int per = settings_.jitter.per == JitterPer::Point ? 1 : 0;
    ImGui::SameLine();
    if (ImGui::Combo("##per", &per, "per stroke\0per point\0")) settings_.jitter.per = per ? JitterPer::Point : JitterPer::Stroke;
  }
  if (settings_.tool == PaintTool::Sculpt) {
    float radius = float(settings_.sculptRadiusWorld);
    if (ImGui::DragFloat("radius", &radius, 0.002f, 0.001f, 100.0f, "%.3f")) settings_.sculptRadiusWorld = std::max(radius, 0.001f);
    float height = float(std::abs(settings_.sculptHeightWorld));
    bool inward = settings_.sculptHeightWorld < 0.0;
    if (ImGui::DragFloat("height", &height, 0.002f, 0.0f, 100.0f, "%.3f")) height = std::max(height, 0.0f);
    ImGui::Checkbox("inward", &inward);
    settings_.sculptHeightWorld = inward ? -double(height) : double(height);
    // One kernel's K is held so it cannot fold the field (field/sculpt_kernel.h).
    if (height >= radius)
      ImGui::TextDisabled("the height must be below the radius");
    else if (height > kMaxExactSculptHeightPerRadius * radius)
      ImGui::TextDisabled("one kernel lifts about %.3f at most", kMaxExactSculptHeightPerRadius * radius);
  }
}

void App::drawBrushTipChoice(Brush& b) {
  namespace fs = std::filesystem;
  if (!bundledTips_) bundledTips_ = bundledBrushTips();
  // A tip image replaces the shape.
  const std::string none = "none (the shape)";
  const std::string label = b.tip.empty() ? none : fs::path(b.tip).stem().string();
  if (ImGui::BeginCombo("tip", label.c_str())) {
    if (ImGui::Selectable(none.c_str(), b.tip.empty())) b.tip.clear();
    for (const std::string& path : *bundledTips_)
      if (ImGui::Selectable(fs::path(path).stem().string().c_str(), b.tip == path)) b.tip = path;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A brush tip image (grey or alpha PNG) stamped instead of the shape");
  ImGui::InputText("##tipfile", tipFile_, sizeof tipFile_);
  ImGui::SameLine();
  if (ImGui::Button("use tip file") && tipFile_[0]) {
    try {
      loadBrushTip(tipFile_, kBrushTipTexturePixels);  // refused now rather than when drawn
      b.tip = fs::absolute(tipFile_).lexically_normal().string();
    } catch (const Error& e) {
      post(MessageLevel::Error, std::string("brush tip not used: ") + e.what());
    }
  }
}

void App::drawBrushSection() {
  Brush& b = settings_.brush;
  float width = float(b.widthPixels);
  if (ImGui::SliderFloat("size (px)", &width, 1.0f, 100.0f, "%.1f")) b.widthPixels = width;
  float color[4] = {float(b.color[0]), float(b.color[1]), float(b.color[2]), float(b.color[3])};
  if (ImGui::ColorEdit4("colour", color, ImGuiColorEditFlags_AlphaBar))
    for (int i = 0; i < 4; ++i) b.color[i] = color[i];
  if (ImGui::BeginCombo("shape", b.shape.c_str())) {
    for (const char* s : brushShapes())
      if (ImGui::Selectable(s, b.shape == s)) b.shape = s;
    ImGui::EndCombo();
  }
  drawBrushTipChoice(b);
  float toWidth = float(b.pressureToWidth), toOpacity = float(b.pressureToOpacity);
  if (ImGui::SliderFloat("pressure > width", &toWidth, 0.0f, 1.0f, "%.2f")) b.pressureToWidth = std::clamp(double(toWidth), 0.0, 1.0);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: pressure leaves the width alone; 1: width proportional to pressure");
  if (ImGui::SliderFloat("pressure > opacity", &toOpacity, 0.0f, 1.0f, "%.2f"))
    b.pressureToOpacity = std::clamp(double(toOpacity), 0.0, 1.0);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: pressure leaves the opacity alone; 1: opacity proportional to pressure");
  int pressure = settings_.pressureFromSpeed ? 1 : 0;
  ImGui::RadioButton(tablet_->available() ? "tablet pen" : "constant", &pressure, 0);
  ImGui::SameLine();
  ImGui::RadioButton("from speed", &pressure, 1);
  settings_.pressureFromSpeed = pressure == 1;
  if (tablet_->available()) ImGui::TextDisabled("tablet: %s", tablet_->deviceName().c_str());

  const std::vector<NamedBrush>& presets = session_.document().state().brushes;
  for (std::size_t i = 0; i < presets.size(); ++i) {
    ImGui::PushID(int(i));
    if (ImGui::Selectable(presets[i].name.c_str(), presets[i].brush == b)) b = presets[i].brush;
    ImGui::PopID();
  }
  ImGui::InputText("##preset", presetName_, sizeof presetName_);
  ImGui::SameLine();
  if (ImGui::Button("save preset") && presetName_[0]) {
    const std::string name = presetName_;
    const Brush brush = b;
    session_.enqueue([this, name, brush] {
      std::vector<NamedBrush> list = session_.document().state().brushes;
      bool replaced = false;
      for (NamedBrush& nb : list)
        if (nb.name == name) {
          nb.brush = brush;
          replaced = true;
        }
      if (!replaced) list.push_back({name, brush});
      session_.execute(setBrushesCommand(std::move(list)));
    });
  }
}

void App::drawProxySection() {
  const DocumentState& state = session_.document().state();
  if (state.proxies.empty()) ImGui::TextWrapped("No proxy yet: File > Import proxy.");
  for (const ScriptProxy& p : state.proxies) {
    ImGui::PushID(p.name.c_str());
    bool visible = p.visible;
    if (ImGui::Checkbox("##visible", &visible)) {
      const std::string name = p.name;
      session_.enqueue([this, name, visible] { session_.execute(setProxyVisibleCommand(name, visible)); });
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show in the preview");
    ImGui::SameLine();
    const std::string error = session_.canvas().error(p.name);
    const std::string label = p.name + (error.empty() ? "" : " (no canvas)");
    if (ImGui::Selectable(label.c_str(), p.name == session_.selectedProxy())) session_.selectProxy(p.name);
    if (!error.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", error.c_str());
    ImGui::PopID();
  }
  const ScriptProxy* selected = state.findProxy(session_.selectedProxy());
  if (!selected) return;
  if (proxyTransformFor_ != selected->name) {
    decomposeTransform(selected->worldFromMesh, proxyTranslate_, proxyRotateDeg_, proxyScale_);
    proxyTransformFor_ = selected->name;
  }
  ImGui::DragFloat3("move", proxyTranslate_.data(), 0.01f);
  ImGui::DragFloat3("rotate", proxyRotateDeg_.data(), 0.5f);
  ImGui::DragFloat("scale", &proxyScale_, 0.01f, 0.001f, 1000.0f);
  const Mat4 transform = composeTransform(proxyTranslate_, proxyRotateDeg_, std::max(proxyScale_, 0.001f));
  const std::string name = selected->name;
  if (ImGui::Button("Apply")) session_.enqueue([this, name, transform] { session_.execute(setProxyTransformCommand(name, transform)); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("move the proxy; strokes stay where they are");
  ImGui::SameLine();
  if (ImGui::Button("Apply + re-embed")) {
    std::vector<ScriptProxy> proxies = state.proxies;
    for (ScriptProxy& p : proxies)
      if (p.name == name) p.worldFromMesh = transform;
    session_.reembedWithProxies(std::move(proxies), "Move proxy '" + name + "' and re-embed");
  }
  if (ImGui::Button("Replace mesh...")) openPathDialog(PathPurpose::ReplaceProxy, selected->path);
  ImGui::SameLine();
  if (ImGui::Button("Remove")) session_.enqueue([this, name] { session_.execute(removeProxyCommand(name)); });
}

void App::drawCameraSection() {
  for (const ScriptCamera& c : session_.document().state().cameras) {
    ImGui::PushID(c.name.c_str());
    if (ImGui::Button("go to")) {
      viewport_.setFrom(c.camera);
      viewDirty_ = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
      const std::string name = c.name;
      session_.enqueue([this, name] { session_.execute(removeCameraCommand(name)); });
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(c.name.c_str());
    ImGui::PopID();
  }
  ImGui::InputText("##camera", cameraName_, sizeof cameraName_);
  ImGui::SameLine();
  if (ImGui::Button("save view") && cameraName_[0]) {
    const ScriptCamera camera{cameraName_, viewCamera()};
    session_.enqueue([this, camera] { session_.execute(setCameraCommand(camera)); });
  }
  ImGui::Checkbox("turntable preview", &turntablePreview_);
  ImGui::SliderInt("turntable frames", &turntableFrames_, 1, 360);
  ImGui::TextDisabled("azimuth %.1f  elevation %.1f  distance %.3g", viewport_.azimuthDeg(), viewport_.elevationDeg(),
                      viewport_.distance());
  if (turntable_) {
    ImGui::ProgressBar(float(turntable_->next) / float(turntable_->frames));
    if (ImGui::Button("cancel turntable")) turntable_.reset();
  }
}

void App::drawHistorySection() {
  const std::vector<std::string> undo = session_.document().undoNames();
  const std::vector<std::string> redoList = session_.document().redoNames();
  // Clicking an entry undoes or redoes up to it.
  if (ImGui::Selectable("(opened)", undo.empty()))
    for (std::size_t k = 0; k < undo.size(); ++k) session_.undo();
  for (std::size_t i = 0; i < undo.size(); ++i) {
    ImGui::PushID(int(i));
    if (ImGui::Selectable(undo[i].c_str(), i + 1 == undo.size()))
      for (std::size_t k = i + 1; k < undo.size(); ++k) session_.undo();
    ImGui::PopID();
  }
  for (std::size_t j = redoList.size(); j > 0; --j) {
    ImGui::PushID(int(1000000 + j));
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (ImGui::Selectable(redoList[j - 1].c_str()))
      for (std::size_t k = j - 1; k < redoList.size(); ++k) session_.redo();
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
}

void App::drawStatsSection() {
  const DocumentState& state = session_.document().state();
  std::size_t strokes = 0, sculpts = 0;
  for (const DocumentAction& a : state.actions) {
    strokes += a.pieces.size();
    sculpts += a.sculpts.size();
  }
  ImGui::Text("strokes %zu (pieces), sculpts %zu", strokes, sculpts);
  ImGui::Text("splats %zu", lastFrame_.splats);
  ImGui::Text("%.1f fps, last view render %.1f ms", ImGui::GetIO().Framerate, lastRenderMs_);
  ImGui::Text("last embed %.1f ms", session_.lastEmbedMs());
  ImGui::Text("undo %zu, redo %zu", session_.document().undoNames().size(), session_.document().redoNames().size());
}

void App::drawCacheSection() {
  bool cached = session_.canvas().options().mode == FieldMode::Cached;
  if (ImGui::Checkbox("embed on the sparse cache", &cached)) session_.setCanvasMode(cached ? FieldMode::Cached : FieldMode::Exact);
  for (const ScriptProxy& p : session_.document().state().proxies) {
    const FieldCache* cache = session_.canvas().cache(p.name);
    if (!cache) continue;
    const FieldCacheStats s = cache->stats();
    ImGui::Text("%s: hit rate %.1f%%", p.name.c_str(), 100.0 * s.hitRate());
    ImGui::Text("  %.2f MB, %llu leaves", double(s.bytes) / (1024.0 * 1024.0), static_cast<unsigned long long>(s.leavesResident));
    ImGui::Text("  largest cached-vs-exact error %.3f voxels", s.maxErrorVoxels);
  }
  bool changed = ImGui::Checkbox("strokes", &renderOptions_.showStrokes);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("proxies", &renderOptions_.showProxies);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("centerlines", &renderOptions_.showCenterlines);
  // A view choice (the painting's settings.splat_order is what renders elsewhere).
  bool viewAxis = renderOptions_.splatOrder.value_or(session_.document().state().settings.splatOrder) == SplatOrder::ViewAxis;
  if (ImGui::Checkbox("view-axis splat order", &viewAxis)) {
    renderOptions_.splatOrder = viewAxis ? SplatOrder::ViewAxis : SplatOrder::PaintingRay;
    changed = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Shift later strokes forward along the view axis, not along their painting rays (eq. 10): "
                      "fewer pops while orbiting (docs/rendering.md)");
  changed |= ImGui::Checkbox("level preview", &showLevelPreview_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The tool's level set on the selected proxy, translucent, while the level is not 0");
  if (changed) viewDirty_ = true;
  float bg[3] = {float(renderOptions_.background[0]), float(renderOptions_.background[1]), float(renderOptions_.background[2])};
  if (ImGui::ColorEdit3("background", bg)) {
    renderOptions_.background = Vec4(bg[0], bg[1], bg[2], 1.0);
    viewDirty_ = true;
  }
}

void App::drawMessagesSection() {
  const std::vector<Message>& list = messages_.messages();
  for (std::size_t i = list.size(); i > 0; --i) {
    const Message& m = list[i - 1];
    const ImVec4 color = m.level == MessageLevel::Error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                         : m.level == MessageLevel::Warning ? ImVec4(1.0f, 0.8f, 0.3f, 1.0f) : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", m.text.c_str());
    ImGui::PopStyleColor();
  }
  if (!list.empty() && ImGui::Button("clear")) messages_.clear();
}

void App::drawToast() {
  // The newest warning or error, over the viewport's bottom edge for a few seconds.
  const std::vector<Message>& list = messages_.messages();
  if (list.empty()) return;
  const Message& m = list.back();
  if (m.level == MessageLevel::Info || glfwGetTime() - m.timeSeconds > kToastSeconds) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(kSidePanelWidth + 10.0f, display.y - 10.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(display.x - kSidePanelWidth - 20.0f, 100.0f), 200.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##toast", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  rememberUiRect();
  ImGui::PushStyleColor(ImGuiCol_Text, m.level == MessageLevel::Error ? ImVec4(1.0f, 0.5f, 0.45f, 1.0f) : ImVec4(1.0f, 0.85f, 0.35f, 1.0f));
  ImGui::PushTextWrapPos(std::max(display.x - kSidePanelWidth - 40.0f, 80.0f));
  ImGui::TextUnformatted(m.text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  ImGui::End();
}

void App::drawRecoveryWindow() {
  if (files_.recoveryOffers().empty()) return;
  const RecoveryCandidate& c = files_.recoveryOffers().front();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 10.0f, 30.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::Begin("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  rememberUiRect();
  ImGui::Text("A session ended without saving (autosave of %s).", c.savedAt.c_str());
  // Text first: the buttons may remove the offer `c` refers to.
  ImGui::Text("It was editing %s.", c.sourcePath.empty() ? "an untitled painting" : c.sourcePath.c_str());
  if (ImGui::Button("Recover")) guardUnsaved([this] { files_.recoverFirstOffer(); });
  ImGui::SameLine();
  if (ImGui::Button("Discard")) files_.discardFirstOffer();
  ImGui::SameLine();
  if (ImGui::Button("Later")) files_.postponeOffers();
  ImGui::End();
}

void App::drawPathDialog() {
  if (pathDialogRequested_) {
    ImGui::OpenPopup("File");
    pathDialogRequested_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  rememberUiRect();
  ImGui::TextUnformatted(purposeTitle(pathPurpose_));
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("path", &pathInput_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (pathPurpose_ == PathPurpose::Open)
    for (const std::string& p : files_.recentPaths())
      if (ImGui::Selectable(p.c_str())) pathInput_ = p;
  if (pathPurpose_ == PathPurpose::ExportPng) {
    ImGui::InputInt("width (0: window)", &exportWidth_);
    ImGui::InputInt("height (0: window)", &exportHeight_);
  }
  if (pathPurpose_ == PathPurpose::ExportTurntable) ImGui::SliderInt("frames", &turntableFrames_, 1, 360);
  const bool ok = ImGui::Button("OK") || enter;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  if (ok && !pathInput_.empty()) {
    const std::string path = pathInput_;
    switch (pathPurpose_) {
      case PathPurpose::Open: files_.open(path); break;
      case PathPurpose::SaveAs: files_.saveAs(path, [this] { return settings_; }); break;
      case PathPurpose::ImportProxy:
        session_.importProxy(path, [this](const std::string&) {
          if (session_.document().state().proxies.size() == 1) frameAll();
        });
        break;
      case PathPurpose::ReplaceProxy: {
        std::vector<ScriptProxy> proxies = session_.document().state().proxies;
        const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
        for (ScriptProxy& p : proxies)
          if (p.name == session_.selectedProxy()) {
            p.file = absolute;
            p.path = absolute;
            p.missing = false;
          }
        session_.reembedWithProxies(std::move(proxies), "Replace proxy '" + session_.selectedProxy() + "' and re-embed");
        break;
      }
      default: exportTo(pathPurpose_, path); break;
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void App::drawConfirmDialog() {
  if (confirmRequested_) {
    ImGui::OpenPopup("Unsaved changes");
    confirmRequested_ = false;
  }
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  rememberUiRect();
  ImGui::TextUnformatted("The painting has unsaved changes. Discard them?");
  if (ImGui::Button("Discard")) {
    ImGui::CloseCurrentPopup();
    std::function<void()> then = std::move(confirmThen_);
    confirmThen_ = nullptr;
    if (then) then();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    confirmThen_ = nullptr;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace overcoat::app
