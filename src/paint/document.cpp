#include "paint/document.h"

#include "paint/compound_command.h"
#include "util/error.h"

namespace overcoat {

ScriptProxy* DocumentState::findProxy(const std::string& name) {
  for (ScriptProxy& p : proxies)
    if (p.name == name) return &p;
  return nullptr;
}

const ScriptProxy* DocumentState::findProxy(const std::string& name) const {
  return const_cast<DocumentState*>(this)->findProxy(name);
}

const ScriptCamera* DocumentState::findCamera(const std::string& name) const {
  for (const ScriptCamera& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

Document::Document(const Painting& painting) {
  state_.embedding = painting.embedding;
  state_.seed = painting.input.seed;
  state_.proxies = painting.input.proxies;
  state_.cameras = painting.input.cameras;
  state_.brushes = painting.brushes;
  state_.settings = painting.settings;
  state_.actions.resize(painting.input.actions.size());
  for (std::size_t i = 0; i < painting.input.actions.size(); ++i) state_.actions[i].input = painting.input.actions[i];
  // The loader checked every action index; pieces keep their file order within an action.
  for (const PaintingStroke& s : painting.strokes) state_.actions[s.action].pieces.push_back(s);
  for (const PaintingSculpt& s : painting.sculpts) state_.actions[s.action].sculpts.push_back(s);
  path_ = painting.input.file;
}

Painting Document::painting() const {
  Painting p = paintingOf(state_);
  p.input.file = path_;
  return p;
}

Painting paintingOf(const DocumentState& state) {
  Painting p;
  p.embedding = state.embedding;
  p.input.seed = state.seed;
  p.input.proxies = state.proxies;
  p.input.cameras = state.cameras;
  p.brushes = state.brushes;
  p.settings = state.settings;
  std::size_t seq = 0;
  for (std::size_t i = 0; i < state.actions.size(); ++i) {
    const DocumentAction& a = state.actions[i];
    p.input.actions.push_back(a.input);
    for (PaintingStroke s : a.pieces) {
      s.action = i;
      s.seq = ++seq;
      p.strokes.push_back(std::move(s));
    }
    for (PaintingSculpt s : a.sculpts) {
      s.action = i;
      p.sculpts.push_back(std::move(s));
    }
  }
  return p;
}

void Document::execute(std::unique_ptr<DocumentCommand> command) {
  command->apply(state_);
  undo_.push_back({std::move(command), nextId_++});
  redo_.clear();
  ++revision_;
}

void Document::amendLast(std::unique_ptr<DocumentCommand> command) {
  if (undo_.empty()) throw ArgumentError("history", "there is no command to amend");
  command->apply(state_);
  // Both are applied; the compound only undoes and redoes them together from here on.
  std::vector<std::unique_ptr<DocumentCommand>> parts;
  std::string name = undo_.back().command->name();
  parts.push_back(std::move(undo_.back().command));
  parts.push_back(std::move(command));
  undo_.back() = {compoundCommand(std::move(name), std::move(parts)), nextId_++};
  redo_.clear();
  ++revision_;
}

bool Document::undo() {
  if (undo_.empty()) return false;
  undo_.back().command->revert(state_);
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
  ++revision_;
  return true;
}

bool Document::redo() {
  if (redo_.empty()) return false;
  redo_.back().command->apply(state_);
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  ++revision_;
  return true;
}

std::vector<std::string> Document::undoNames() const {
  std::vector<std::string> names;
  for (const Entry& e : undo_) names.push_back(e.command->name());
  return names;
}

std::vector<std::string> Document::redoNames() const {
  std::vector<std::string> names;
  for (auto it = redo_.rbegin(); it != redo_.rend(); ++it) names.push_back(it->command->name());
  return names;
}

Document loadDocument(const std::string& path, Interrupter* interrupter) {
  Document document(loadPainting(path, interrupter));
  document.setPath(path);
  return document;
}

void saveDocument(Document& document, const std::string& path) {
  Painting painting = document.painting();
  savePainting(painting, path);
  document.setPath(path);
  document.markSaved();
}

}  // namespace overcoat
