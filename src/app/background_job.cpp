#include "app/background_job.h"

namespace overcoat::app {

BackgroundJob::BackgroundJob() : thread_([this] { loop(); }) {}

BackgroundJob::~BackgroundJob() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !running_; });
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

bool BackgroundJob::start(std::function<void(Interrupter&)> work) {
  {
    std::lock_guard lock(mutex_);
    if (running_ || done_) return false;
    interrupter_.reset();
    work_ = std::move(work);
    running_ = true;
  }
  changed_.notify_all();
  return true;
}

void BackgroundJob::cancel() {
  std::lock_guard lock(mutex_);
  if (running_) interrupter_.requestCancel();
}

bool BackgroundJob::finished() const {
  std::lock_guard lock(mutex_);
  return done_;
}

void BackgroundJob::take() {
  std::lock_guard lock(mutex_);
  done_ = false;
}

bool BackgroundJob::idle() const {
  std::lock_guard lock(mutex_);
  return !running_ && !done_;
}

void BackgroundJob::wait() const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !running_; });
}

void BackgroundJob::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || (running_ && work_); });
    if (stop_) return;
    std::function<void(Interrupter&)> work = std::move(work_);
    work_ = nullptr;
    lock.unlock();
    work(interrupter_);
    lock.lock();
    running_ = false;
    done_ = true;
    changed_.notify_all();
  }
}

}  // namespace overcoat::app
