#pragma once
// The app's document side, GL-free (docs/app.md): the document with its undo history, the
// live canvas, one worker thread and the FIFO of tasks. The window, the panels, the files
// and the script player drive it; its tests drive it without a window.
//
// Threading: stroke embedding, re-embedding, file loading and the .vdb export run on the
// worker. Every change to the document goes through the FIFO; a task runs on the owner's
// thread, in pump(), only while the worker is idle, so the canvas the worker reads is never
// synced under it, and an undo asked for while a stroke embeds applies after that stroke.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/background_job.h"
#include "app/message_log.h"
#include "geometry/camera.h"
#include "geometry/aabb.h"
#include "paint/document.h"
#include "paint/document_canvas.h"

namespace overcoat::app {

class DocumentSession {
 public:
  // Messages go to `messages`, stamped with `clockSeconds()`.
  DocumentSession(MessageLog& messages, std::function<double()> clockSeconds);
  ~DocumentSession();  // waits for the worker
  DocumentSession(const DocumentSession&) = delete;
  DocumentSession& operator=(const DocumentSession&) = delete;

  const Document& document() const { return document_; }
  const DocumentCanvas& canvas() const { return *canvas_; }
  // Counts every change to the document or the canvas: a view compares it to refresh.
  std::uint64_t changes() const { return changes_; }
  // The proxy strokes go to ("" when the document has none).
  const std::string& selectedProxy() const { return selectedProxy_; }
  void selectProxy(const std::string& name) { selectedProxy_ = name; }
  // The last stroke's embedding time, milliseconds (0 before the first).
  double lastEmbedMs() const { return lastEmbedMs_; }

  // --- tasks and the worker
  // Queues `task` and runs what the FIFO allows now.
  void enqueue(std::function<void()> task);
  // From a task: runs `work` on the worker, then `done` in a later pump(). `label` says
  // what it is doing ("embedding the stroke").
  void startJob(std::string label, std::function<void()> work, std::function<void()> done);
  // The same for long work the artist may stop (the Cancel button, cancelJob()): `work`
  // passes the interrupter on and may throw; `done` hears how it ended.
  struct JobEnd {
    bool cancelled = false;  // it threw InterruptedError: Cancel stopped it
    std::string error;       // what it threw otherwise ("" when it finished)
  };
  void startCancellableJob(std::string label, std::function<void(Interrupter&)> work,
                           std::function<void(const JobEnd&)> done);
  // Whether the running job can be cancelled; asks it to stop; its progress 0..100 or -1.
  bool jobCancellable() const { return jobCancellable_ && !job_.idle(); }
  void cancelJob();
  int jobPercent() const { return job_.percent(); }
  // Takes a finished job's result, then runs queued tasks until one starts a job. Call it
  // every frame.
  void pump();
  bool busy() const;
  // pump() until nothing is queued or running (tests; the end of a scripted run).
  void finish();
  const std::string& jobLabel() const { return jobLabel_; }

  // --- changes; each is queued, so it applies after what was asked before it
  void undo();
  void redo();
  // Embeds `action` (a stroke or a sculpt; of the selected proxy when it names none; its
  // camera left empty) as
  // seen through `camera` with `settings` on the worker, then adds it with the settings and,
  // when the view is new, a camera. `done(true)` once it is in the document, `done(false)`
  // when it was refused (a message says why). A sculpt then moves the strokes it reaches,
  // in a second job that joins the same history entry.
  void paint(ScriptAction action, const Camera& camera, const PaintSettings& settings,
             std::function<void(bool added)> done = {});
  // Removes every stroke with a point within `radiusPixels` of the path (pixels of `camera`).
  void erase(std::vector<Vec2> pathPixels, double radiusPixels, const Camera& camera);
  // Pins (or unpins) every stroke with a point within `radiusPixels` of the path: sculpts
  // leave pinned strokes where they are.
  void pin(std::vector<Vec2> pathPixels, double radiusPixels, const Camera& camera, bool pinned);
  void setCanvasMode(FieldMode mode);
  // Adds the mesh file as a proxy and selects it; `imported(name)` after it was added.
  void importProxy(const std::string& path, std::function<void(const std::string& name)> imported = {});
  // Re-embeds every stroke on `proxies` on the worker, then replaces the canvas in one
  // undoable step named `name`.
  void reembedWithProxies(std::vector<ScriptProxy> proxies, const std::string& name);

  // --- immediate, from a task or the owner's thread while not busy
  void execute(std::unique_ptr<DocumentCommand> command);
  // Replaces the document (a new canvas with the same options); `origin` for the message.
  void replaceDocument(Document document, const std::string& origin);
  // Marks the document saved at `path` after writing it atomically. Throws IoError.
  void saveAs(const std::string& path);

  // Bounds of every proxy and stroke (world units); empty for an empty document.
  Aabb contentBounds() const;

  // A message to the session's log, stamped with its clock.
  void post(MessageLevel level, const std::string& text);

 private:
  void documentChanged();
  // After a sculpt was added: re-embeds the strokes it reaches on the worker and folds
  // them into the sculpt's history entry (paint/sculpt_carry.h).
  void carryStrokes();

  MessageLog& messages_;
  std::function<double()> clock_;
  Document document_;
  std::unique_ptr<DocumentCanvas> canvas_;
  std::uint64_t changes_ = 0;
  std::string selectedProxy_;
  std::vector<std::string> reportedProxyErrors_;  // "name: error" already shown
  double lastEmbedMs_ = 0.0;

  std::deque<std::function<void()>> tasks_;
  BackgroundJob job_;
  std::function<void()> jobDone_;
  std::string jobLabel_;
  bool jobCancellable_ = false;
};

}  // namespace overcoat::app
