#pragma once
// The live canvas of a document: each proxy's exact field with the document's sculpts
// applied and, in cached mode, its sparse cache. Derived state, never saved: sync() brings
// it in line with the document after any command, undo or redo.
//
// Threading: embedAction() only reads the canvas and may run on a worker thread, as long
// as sync() does not run at the same time (the app waits for its worker first).

#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"
#include "field/canvas_scene.h"
#include "paint/document.h"
#include "paint/paint_report.h"

namespace overcoat {

enum class FieldMode { Exact, Cached };

struct CanvasOptions {
  FieldMode mode = FieldMode::Exact;
  FieldCacheOptions cache;
  StrokeEmbedderOptions embedder;   // lengthScaleWorld <= 0: each proxy mesh's largest half extent
  int polishIterations = 30;        // cached mode: exact-field iterations for a stroke over tolerance
  bool prefillBands = false;        // cached mode: fill each cache's bands ahead of need on an idle
                                    // core (FieldCache::startPrefill). The painting is the same
                                    // either way; off unless asked for, as it does not pay
                                    // measurably on two cores (docs/cache.md)
};

class DocumentCanvas {
 public:
  explicit DocumentCanvas(CanvasOptions options = {}) : options_(std::move(options)) {}

  // Loads proxies that are new or whose file or transform changed, drops removed ones,
  // and applies or takes back sculpts so each field has exactly the document's. A proxy
  // that cannot be loaded (missing or bad file) gets no field; error() says why.
  void sync(const DocumentState& state);
  // The same, when the only change since the last sync is actions appended to the state (a
  // replay's steps): their sculpts go into their proxies' fields and their levels into the
  // caches, without comparing every earlier sculpt. At 10,000 sculpts that comparison cost
  // about a millisecond per action. When no action was appended since: a full sync.
  void syncAppended(const DocumentState& state);

  // Cached mode: make sure the cache of `proxy` keeps bands at these levels too (sync adds
  // the levels the document's actions and settings use).
  void addLevels(const std::string& proxy, const std::vector<double>& levels);

  // The proxy's exact field, or nullptr when it has none (unknown, or failed to load).
  const ProxyField* exactField(const std::string& proxy) const;
  // The same, shared: a view that draws it (the proxy preview) keeps it alive while it
  // holds it, so a field replaced by a later sync is never mistaken for its successor.
  std::shared_ptr<const ProxyField> sharedExactField(const std::string& proxy) const;
  // The field strokes are embedded on: the cache in cached mode, else the exact field.
  const CanvasField* paintField(const std::string& proxy) const;
  const FieldCache* cache(const std::string& proxy) const;
  const MeshReport* meshReport(const std::string& proxy) const;
  // Why the proxy has no field ("" when it has one).
  std::string error(const std::string& proxy) const;
  // Throws the loader's own error (IoError, FormatError, ArgumentError) for a proxy that
  // failed to load; nothing for one that loaded or that the canvas does not hold.
  void rethrowError(const std::string& proxy) const;

  const CanvasOptions& options() const { return options_; }

 private:
  struct Entry {
    std::string path;
    Mat4 worldFromMesh;
    std::string error;
    std::exception_ptr failure;           // the loader's exception, when it failed
    std::vector<SculptStroke> sculpts;  // applied to the field, in order
    std::unique_ptr<FieldCache> cache;
  };
  // Puts the document's sculpt into the proxy's field, and remembers it in the entry.
  static void addSculpt(Entry& entry, ProxyField& field, const PaintingSculpt& sculpt);
  CanvasOptions options_;
  std::size_t syncedActions_ = 0;  // the state's actions when it was last synced
  CanvasScene scene_;
  std::map<std::string, Entry> entries_;
};

// The exact canvas of a painting: each proxy's field with the painting's sculpts (a proxy
// that cannot be loaded has none; error() and rethrowError() say why).
std::unique_ptr<DocumentCanvas> canvasOfPainting(const Painting& painting, CanvasOptions options = {});

// The levels `actions` paint `proxy` on, and 0 (where sculpts and previews live), sorted.
std::vector<double> actionLevels(const std::vector<ScriptAction>& actions, const std::string& proxy);

struct ActionEmbedding {
  DocumentAction action;
  std::vector<StrokeReport> reports;  // one per piece (index left 0: the caller numbers)
};

// Embeds one action of `state` (its proxy and camera must exist there) on the canvas:
// a stroke's pieces, or a sculpt's kernels (measured on the current field, not yet added:
// adding it is the document's job). Throws ArgumentError when the proxy has no field or
// the action cannot be embedded.
ActionEmbedding embedAction(const DocumentCanvas& canvas, const DocumentState& state, const ScriptAction& action);

}  // namespace overcoat
