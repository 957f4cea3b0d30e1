#pragma once
// The painting document (DESIGN.md §5): the one model the app and the CLI change. It owns
// the proxies, cameras, every action's 2D input with what it embedded to, the brush
// presets and the tool settings. Every change goes through a DocumentCommand, so it can be
// undone and redone exactly: after N undos and N redos the saved painting is
// byte-identical to before.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "paint/painting.h"

namespace overcoat {

// One painting action: its 2D input and its result. Numbering (action index, seq) is not
// stored here; Document::painting() derives it from the order of the actions.
struct DocumentAction {
  ScriptAction input;
  std::vector<PaintingStroke> pieces;    // a stroke: its pieces, in stroke order
  std::vector<PaintingSculpt> sculpts;   // a sculpt: the kernel of each piece
};

struct DocumentState {
  std::string embedding = "exact";        // "exact" or "cached"
  std::uint64_t seed = 1;                 // the painting's seed (InputScript::seed)
  std::vector<ScriptProxy> proxies;
  std::vector<ScriptCamera> cameras;
  std::vector<DocumentAction> actions;    // paint order: later strokes cover earlier ones
  std::vector<NamedBrush> brushes;
  PaintSettings settings;

  ScriptProxy* findProxy(const std::string& name);
  const ScriptProxy* findProxy(const std::string& name) const;
  const ScriptCamera* findCamera(const std::string& name) const;
};

class DocumentCommand {
 public:
  virtual ~DocumentCommand() = default;
  // Shown in the undo history ("Paint stroke", "Move proxy 'body'").
  virtual std::string name() const = 0;
  // apply() is called once on execute and again on every redo; revert() on every undo,
  // always on the state apply() left. Throws ArgumentError (before changing anything)
  // when the command does not fit the state.
  virtual void apply(DocumentState& state) = 0;
  virtual void revert(DocumentState& state) = 0;
};

class Document {
 public:
  Document() = default;
  // The painting's content, grouped by action (strokes and sculpts go with their action).
  explicit Document(const Painting& painting);

  const DocumentState& state() const { return state_; }
  // The painting with derived numbering: action indices, seq in paint order.
  Painting painting() const;

  // Applies the command and puts it on the undo stack (clearing redo). Throws as apply().
  void execute(std::unique_ptr<DocumentCommand> command);
  // Applies the command and folds it into the last history entry, so that one undo takes
  // both back (a sculpt, then the strokes it carried, embedded once the sculpt was in the
  // field). Throws ArgumentError when the history is empty, or as apply().
  void amendLast(std::unique_ptr<DocumentCommand> command);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  // false when there was nothing to undo / redo.
  bool undo();
  bool redo();
  // Command names, oldest first.
  std::vector<std::string> undoNames() const;
  std::vector<std::string> redoNames() const;

  // Changes with every execute, undo and redo: views compare it to know when to refresh.
  std::uint64_t revision() const { return revision_; }
  // Whether the state differs from when markSaved() was last called (undoing back to the
  // saved state counts as unmodified).
  bool modified() const { return stateId() != savedId_; }
  void markSaved() { savedId_ = stateId(); }
  // Marks the state as not saved anywhere (a recovered autosave): modified until saved.
  void markUnsaved() { savedId_ = kNeverSaved; }

  // Where it was loaded from or last saved to ("" for a new document).
  const std::string& path() const { return path_; }
  void setPath(std::string path) { path_ = std::move(path); }

 private:
  struct Entry {
    std::unique_ptr<DocumentCommand> command;
    std::uint64_t id;
  };
  static constexpr std::uint64_t kNeverSaved = ~std::uint64_t{0};  // no history entry has this id
  std::uint64_t stateId() const { return undo_.empty() ? 0 : undo_.back().id; }

  DocumentState state_;
  std::vector<Entry> undo_, redo_;
  std::uint64_t nextId_ = 1;
  std::uint64_t revision_ = 0;
  std::uint64_t savedId_ = 0;
  std::string path_;
};

// The painting of a state, numbered: action indices, seq in paint order.
Painting paintingOf(const DocumentState& state);

// Loads a painting file into a document (path set, unmodified). Throws as loadPainting().
Document loadDocument(const std::string& path, Interrupter* interrupter = nullptr);
// Saves atomically and marks the document saved at that path. Throws IoError.
void saveDocument(Document& document, const std::string& path);

}  // namespace overcoat
