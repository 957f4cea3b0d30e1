#pragma once
// Runs one job at a time on a worker thread (stroke embedding, re-embedding), so the
// window keeps drawing while it works. The UI thread starts a job, polls for its result
// each frame, and never touches what the job reads until the result has been taken. A job
// gets the worker's interrupter: cancel() asks it to stop at its next step.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "app/job_interrupter.h"

namespace overcoat::app {

class BackgroundJob {
 public:
  BackgroundJob();
  ~BackgroundJob();  // waits for a running job, then stops the thread
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Starts `work` on the worker; false (and nothing started) when a job is still running
  // or its result has not been taken. `work` must not throw (wrap it); it passes the
  // interrupter to what it runs and stops when asked (InterruptedError).
  bool start(std::function<void(Interrupter&)> work);
  // Asks the running job to stop (nothing when none runs). Its result still comes back:
  // the job says, by what it wrote, that it stopped.
  void cancel();
  // The running job's progress, 0..100, or -1 when it has not said.
  int percent() const { return interrupter_.percent(); }
  // True once the job has finished; the caller then reads what the job wrote and calls
  // take() to allow the next one.
  bool finished() const;
  void take();
  // Idle: no job running and no result waiting.
  bool idle() const;
  // Blocks until the running job (if any) has finished.
  void wait() const;

 private:
  void loop();
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::function<void(Interrupter&)> work_;
  JobInterrupter interrupter_;
  bool running_ = false, done_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace overcoat::app
