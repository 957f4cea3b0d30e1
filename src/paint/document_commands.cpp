#include "paint/document_commands.h"

#include <algorithm>
#include <utility>

#include "util/error.h"

namespace overcoat {
namespace {

ScriptProxy& proxyNamed(DocumentState& state, const std::string& name) {
  ScriptProxy* p = state.findProxy(name);
  if (!p) throw ArgumentError("proxy '" + name + "'", "no proxy of this name");
  return *p;
}

class AddAction final : public DocumentCommand {
 public:
  explicit AddAction(DocumentAction action) : action_(std::move(action)) {}
  std::string name() const override {
    return action_.input.type == ActionType::Sculpt ? "Sculpt on '" + action_.input.proxy + "'"
                                                    : "Paint stroke on '" + action_.input.proxy + "'";
  }
  void apply(DocumentState& state) override {
    if (!state.findProxy(action_.input.proxy)) throw ArgumentError("stroke", "unknown proxy '" + action_.input.proxy + "'");
    if (!state.findCamera(action_.input.camera))
      throw ArgumentError("stroke", "unknown camera '" + action_.input.camera + "'");
    state.actions.push_back(action_);
  }
  void revert(DocumentState& state) override { state.actions.pop_back(); }

 private:
  DocumentAction action_;
};

class RemoveActions final : public DocumentCommand {
 public:
  explicit RemoveActions(std::vector<std::size_t> indices) : indices_(std::move(indices)) {
    std::sort(indices_.begin(), indices_.end());
    indices_.erase(std::unique(indices_.begin(), indices_.end()), indices_.end());
  }
  std::string name() const override {
    return indices_.size() == 1 ? "Delete stroke" : "Delete " + std::to_string(indices_.size()) + " strokes";
  }
  void apply(DocumentState& state) override {
    if (!indices_.empty() && indices_.back() >= state.actions.size())
      throw ArgumentError("delete", "no action " + std::to_string(indices_.back()) + " (the painting has " +
                                        std::to_string(state.actions.size()) + ")");
    removed_.clear();
    for (std::size_t i : indices_) removed_.push_back(state.actions[i]);
    for (auto it = indices_.rbegin(); it != indices_.rend(); ++it)
      state.actions.erase(state.actions.begin() + static_cast<std::ptrdiff_t>(*it));
  }
  void revert(DocumentState& state) override {
    // Ascending: each index is final once the earlier ones are back.
    for (std::size_t k = 0; k < indices_.size(); ++k)
      state.actions.insert(state.actions.begin() + static_cast<std::ptrdiff_t>(indices_[k]), removed_[k]);
  }

 private:
  std::vector<std::size_t> indices_;
  std::vector<DocumentAction> removed_;
};

class AddProxy final : public DocumentCommand {
 public:
  explicit AddProxy(ScriptProxy proxy) : proxy_(std::move(proxy)) {}
  std::string name() const override { return "Add proxy '" + proxy_.name + "'"; }
  void apply(DocumentState& state) override {
    if (proxy_.name.empty()) throw ArgumentError("proxy", "the name is empty");
    if (state.findProxy(proxy_.name)) throw ArgumentError("proxy '" + proxy_.name + "'", "the name is already used");
    state.proxies.push_back(proxy_);
  }
  void revert(DocumentState& state) override { state.proxies.pop_back(); }

 private:
  ScriptProxy proxy_;
};

class RemoveProxy final : public DocumentCommand {
 public:
  explicit RemoveProxy(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return "Remove proxy '" + name_ + "'"; }
  void apply(DocumentState& state) override {
    proxyNamed(state, name_);
    // The proxy and its actions, wherever they were; nothing else changes.
    proxiesBefore_ = state.proxies;
    actionsBefore_ = state.actions;
    std::erase_if(state.proxies, [&](const ScriptProxy& p) { return p.name == name_; });
    std::erase_if(state.actions, [&](const DocumentAction& a) { return a.input.proxy == name_; });
  }
  void revert(DocumentState& state) override {
    state.proxies = std::move(proxiesBefore_);
    state.actions = std::move(actionsBefore_);
  }

 private:
  std::string name_;
  std::vector<ScriptProxy> proxiesBefore_;
  std::vector<DocumentAction> actionsBefore_;
};

// Replaces one value of the state and puts the old one back on revert.
template <class T, class Access>
class SetValue final : public DocumentCommand {
 public:
  SetValue(std::string name, T value, Access access)
      : name_(std::move(name)), value_(std::move(value)), access_(std::move(access)) {}
  std::string name() const override { return name_; }
  void apply(DocumentState& state) override {
    T& target = access_(state);
    old_ = target;
    target = value_;
  }
  void revert(DocumentState& state) override { access_(state) = old_; }

 private:
  std::string name_;
  T value_, old_{};
  Access access_;
};

template <class T, class Access>
std::unique_ptr<DocumentCommand> setValue(std::string name, T value, Access access) {
  return std::make_unique<SetValue<T, Access>>(std::move(name), std::move(value), std::move(access));
}

class SetCamera final : public DocumentCommand {
 public:
  explicit SetCamera(ScriptCamera camera) : camera_(std::move(camera)) {}
  std::string name() const override { return "Save view '" + camera_.name + "'"; }
  void apply(DocumentState& state) override {
    if (camera_.name.empty()) throw ArgumentError("camera", "the name is empty");
    camera_.camera.validate("camera '" + camera_.name + "'");
    old_.reset();
    for (ScriptCamera& c : state.cameras)
      if (c.name == camera_.name) {
        old_ = c;
        c = camera_;
        return;
      }
    state.cameras.push_back(camera_);
  }
  void revert(DocumentState& state) override {
    if (!old_) {
      state.cameras.pop_back();
      return;
    }
    for (ScriptCamera& c : state.cameras)
      if (c.name == camera_.name) c = *old_;
  }

 private:
  ScriptCamera camera_;
  std::optional<ScriptCamera> old_;
};

class RemoveCamera final : public DocumentCommand {
 public:
  explicit RemoveCamera(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return "Remove view '" + name_ + "'"; }
  void apply(DocumentState& state) override {
    const auto it = std::find_if(state.cameras.begin(), state.cameras.end(),
                                 [&](const ScriptCamera& c) { return c.name == name_; });
    if (it == state.cameras.end()) throw ArgumentError("camera '" + name_ + "'", "no camera of this name");
    if (state.cameras.size() == 1) throw ArgumentError("camera '" + name_ + "'", "a painting keeps at least one view");
    for (const DocumentAction& a : state.actions)
      if (a.input.camera == name_)
        throw ArgumentError("camera '" + name_ + "'", "strokes were painted from this view; it stays for re-embedding");
    index_ = static_cast<std::size_t>(it - state.cameras.begin());
    old_ = *it;
    state.cameras.erase(it);
  }
  void revert(DocumentState& state) override {
    state.cameras.insert(state.cameras.begin() + static_cast<std::ptrdiff_t>(index_), old_);
  }

 private:
  std::string name_;
  std::size_t index_ = 0;
  ScriptCamera old_;
};

class ReplaceCanvas final : public DocumentCommand {
 public:
  ReplaceCanvas(std::string name, std::vector<ScriptProxy> proxies, std::vector<DocumentAction> actions)
      : name_(std::move(name)), proxies_(std::move(proxies)), actions_(std::move(actions)) {}
  std::string name() const override { return name_; }
  void apply(DocumentState& state) override {
    std::swap(state.proxies, proxies_);
    std::swap(state.actions, actions_);
  }
  void revert(DocumentState& state) override { apply(state); }  // swapping back

 private:
  std::string name_;
  std::vector<ScriptProxy> proxies_;
  std::vector<DocumentAction> actions_;
};

// Gives stroke actions new pieces (strokes a sculpt carried), keeping the old ones for undo.
class ReplacePieces final : public DocumentCommand {
 public:
  explicit ReplacePieces(std::vector<StrokePieces> pieces) : pieces_(std::move(pieces)) {}
  std::string name() const override {
    return pieces_.size() == 1 ? "Move stroke" : "Move " + std::to_string(pieces_.size()) + " strokes";
  }
  void apply(DocumentState& state) override {
    for (const StrokePieces& p : pieces_)
      if (p.action >= state.actions.size() || state.actions[p.action].input.type != ActionType::Stroke)
        throw ArgumentError("move strokes", "action " + std::to_string(p.action) + " is not a stroke of the painting");
    for (StrokePieces& p : pieces_) std::swap(state.actions[p.action].pieces, p.pieces);
  }
  void revert(DocumentState& state) override {
    for (StrokePieces& p : pieces_) std::swap(state.actions[p.action].pieces, p.pieces);  // swapping back
  }

 private:
  std::vector<StrokePieces> pieces_;
};

// Pins or unpins strokes: sculpts leave pinned ones where they are (paint/sculpt_carry.h).
class SetPinned final : public DocumentCommand {
 public:
  SetPinned(std::vector<std::size_t> indices, bool pinned) : indices_(std::move(indices)), pinned_(pinned) {
    std::sort(indices_.begin(), indices_.end());
    indices_.erase(std::unique(indices_.begin(), indices_.end()), indices_.end());
  }
  std::string name() const override {
    const std::string what = indices_.size() == 1 ? "stroke" : std::to_string(indices_.size()) + " strokes";
    return (pinned_ ? "Pin " : "Unpin ") + what;
  }
  void apply(DocumentState& state) override {
    for (std::size_t i : indices_)
      if (i >= state.actions.size() || state.actions[i].input.type != ActionType::Stroke)
        throw ArgumentError(pinned_ ? "pin" : "unpin", "action " + std::to_string(i) + " is not a stroke of the painting");
    old_.clear();
    for (std::size_t i : indices_) {
      old_.push_back(state.actions[i].input.pinned);
      state.actions[i].input.pinned = pinned_;
    }
  }
  void revert(DocumentState& state) override {
    for (std::size_t k = 0; k < indices_.size(); ++k) state.actions[indices_[k]].input.pinned = old_[k];
  }

 private:
  std::vector<std::size_t> indices_;
  bool pinned_;
  std::vector<bool> old_;
};

}  // namespace

std::unique_ptr<DocumentCommand> addActionCommand(DocumentAction action) {
  return std::make_unique<AddAction>(std::move(action));
}

std::unique_ptr<DocumentCommand> removeActionsCommand(std::vector<std::size_t> indices) {
  return std::make_unique<RemoveActions>(std::move(indices));
}

std::unique_ptr<DocumentCommand> addProxyCommand(ScriptProxy proxy) {
  return std::make_unique<AddProxy>(std::move(proxy));
}

std::unique_ptr<DocumentCommand> removeProxyCommand(std::string name) {
  return std::make_unique<RemoveProxy>(std::move(name));
}

std::unique_ptr<DocumentCommand> setProxyTransformCommand(std::string name, Mat4 worldFromMesh) {
  if (!worldFromMesh.allFinite()) throw ArgumentError("proxy '" + name + "'", "the transform is not finite");
  const std::string label = "Move proxy '" + name + "'";
  return setValue(label, worldFromMesh, [name](DocumentState& s) -> Mat4& { return proxyNamed(s, name).worldFromMesh; });
}

std::unique_ptr<DocumentCommand> setProxyVisibleCommand(std::string name, bool visible) {
  const std::string label = (visible ? "Show proxy '" : "Hide proxy '") + name + "'";
  return setValue(label, visible, [name](DocumentState& s) -> bool& { return proxyNamed(s, name).visible; });
}

std::unique_ptr<DocumentCommand> setCameraCommand(ScriptCamera camera) {
  return std::make_unique<SetCamera>(std::move(camera));
}

std::unique_ptr<DocumentCommand> removeCameraCommand(std::string name) {
  return std::make_unique<RemoveCamera>(std::move(name));
}

std::unique_ptr<DocumentCommand> setSettingsCommand(PaintSettings settings) {
  return setValue("Tool settings", std::move(settings), [](DocumentState& s) -> PaintSettings& { return s.settings; });
}

std::unique_ptr<DocumentCommand> setBrushesCommand(std::vector<NamedBrush> brushes) {
  return setValue("Brush presets", std::move(brushes),
                  [](DocumentState& s) -> std::vector<NamedBrush>& { return s.brushes; });
}

std::unique_ptr<DocumentCommand> replaceCanvasCommand(std::string name, std::vector<ScriptProxy> proxies,
                                                      std::vector<DocumentAction> actions) {
  return std::make_unique<ReplaceCanvas>(std::move(name), std::move(proxies), std::move(actions));
}

std::unique_ptr<DocumentCommand> replacePiecesCommand(std::vector<StrokePieces> pieces) {
  return std::make_unique<ReplacePieces>(std::move(pieces));
}

std::unique_ptr<DocumentCommand> setPinnedCommand(std::vector<std::size_t> indices, bool pinned) {
  return std::make_unique<SetPinned>(std::move(indices), pinned);
}

}  // namespace overcoat
