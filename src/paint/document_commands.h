#pragma once
// The commands that change a Document (paint, sculpt, delete, proxies, cameras, brushes,
// tool settings, re-embedding). Each remembers exactly what it replaced, so revert()
// restores the state bit for bit.

#include <memory>
#include <string>
#include <vector>

#include "paint/document.h"

namespace overcoat {

// A painted stroke or a sculpt, appended in paint order.
std::unique_ptr<DocumentCommand> addActionCommand(DocumentAction action);

// Deletes the actions at these indices (any order; duplicates ignored), strokes and
// sculpts alike. Throws ArgumentError on apply for an index out of range.
std::unique_ptr<DocumentCommand> removeActionsCommand(std::vector<std::size_t> indices);

// New pieces for stroke actions (strokes a sculpt carried: paint/sculpt_carry.h). Throws
// ArgumentError on apply for an index that is not a stroke.
struct StrokePieces {
  std::size_t action = 0;
  std::vector<PaintingStroke> pieces;
};
std::unique_ptr<DocumentCommand> replacePiecesCommand(std::vector<StrokePieces> pieces);

// Pins strokes (sculpts leave them where they are) or unpins them. Throws ArgumentError on
// apply for an index that is not a stroke.
std::unique_ptr<DocumentCommand> setPinnedCommand(std::vector<std::size_t> indices, bool pinned);

// Adds a proxy (ArgumentError: a name already used).
std::unique_ptr<DocumentCommand> addProxyCommand(ScriptProxy proxy);
// Removes a proxy with every action painted on it.
std::unique_ptr<DocumentCommand> removeProxyCommand(std::string name);
// Moves a proxy (its strokes stay where they are until re-embedded).
std::unique_ptr<DocumentCommand> setProxyTransformCommand(std::string name, Mat4 worldFromMesh);
std::unique_ptr<DocumentCommand> setProxyVisibleCommand(std::string name, bool visible);

// Adds a named view, or replaces the view of that name.
std::unique_ptr<DocumentCommand> setCameraCommand(ScriptCamera camera);
// Removes a named view (ArgumentError: strokes were painted from it, or it is the last).
std::unique_ptr<DocumentCommand> removeCameraCommand(std::string name);

std::unique_ptr<DocumentCommand> setSettingsCommand(PaintSettings settings);
std::unique_ptr<DocumentCommand> setBrushesCommand(std::vector<NamedBrush> brushes);

// Replaces proxies and actions together (a re-embed: a proxy replaced or moved, or its
// sculpts changed, and every action embedded again). `name` is shown in the history.
std::unique_ptr<DocumentCommand> replaceCanvasCommand(std::string name, std::vector<ScriptProxy> proxies,
                                                      std::vector<DocumentAction> actions);

}  // namespace overcoat
