// One background computation at a time on its own thread, with progress and
// cooperative cancel, its outcome collected once by the UI thread: what the
// light optimiser (light_tool.h) and the view's strokes (strokes_job.h) share.
// The work never touches the AppState; it reports through its Outcome.
#pragma once
#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace photic::gui {

template <class Outcome>
class BackgroundJob {
 public:
  BackgroundJob() = default;
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;
  ~BackgroundJob() { stop(); }

  // Runs work() on the thread; the previous run must be over (polled or
  // stopped: a finished one whose outcome nobody collected is joined and
  // dropped here).
  void start(std::function<Outcome()> work) {
    if (worker_.joinable()) worker_.join();
    cancel_.store(false);
    progress_.store(0);
    {
      std::lock_guard lock(mutex_);
      outcome_.reset();
    }
    running_.store(true);
    worker_ = std::thread([this, work = std::move(work)] {
      Outcome out = work();
      {
        std::lock_guard lock(mutex_);
        outcome_ = std::move(out);
      }
      running_.store(false);
    });
  }
  bool running() const { return running_.load(); }
  // A run was started and its outcome has not been collected yet.
  bool pending() const { return worker_.joinable(); }
  double progress() const { return progress_.load(); }
  void setProgress(double f) { progress_.store(f); }
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }
  const std::atomic<bool>& cancelFlag() const { return cancel_; }
  // The outcome of a finished run, once (joins the thread). Empty while it runs.
  std::optional<Outcome> poll() {
    if (running_.load() || !worker_.joinable()) return std::nullopt;
    worker_.join();
    std::lock_guard lock(mutex_);
    auto out = std::move(outcome_);
    outcome_.reset();
    return out;
  }
  // Cancels and waits; the outcome is dropped. Returns whether a run was there.
  bool stop() {
    if (!worker_.joinable()) return false;
    cancel_.store(true);
    worker_.join();
    std::lock_guard lock(mutex_);
    outcome_.reset();
    return true;
  }

 private:
  std::thread worker_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<double> progress_{0};
  std::mutex mutex_;
  std::optional<Outcome> outcome_;
};

// Runs f on a worker; an exception becomes its message in `error` (the
// outcome's), so a failed run reports instead of ending the thread.
template <class F>
void catchInto(std::string& error, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unexpected internal error";
  }
}

// A background job whose runs are for a key (what the run computes from):
// the view's workers (strokes_job.h, style_job.h) start a run only for a key
// they are not already running, and drop its outcome once collected.
template <class Key, class Outcome>
class KeyedJob {
 public:
  KeyedJob() = default;
  KeyedJob(const KeyedJob&) = delete;
  KeyedJob& operator=(const KeyedJob&) = delete;
  ~KeyedJob() { stop(); }

  bool running() const { return job_.running(); }
  const std::optional<Key>& startedKey() const { return started_; }
  double progress() const { return job_.progress(); }
  void cancel() { job_.cancel(); }
  // The outcome of a finished run, once. Empty while it runs.
  std::optional<Outcome> poll() { return job_.poll(); }
  void stop() {
    if (job_.stop()) started_.reset();
  }

 protected:
  // Stops a run that runs and starts work() for `key`.
  void launch(Key key, std::function<Outcome()> work) {
    stop();
    started_ = std::move(key);
    job_.start(std::move(work));
  }
  BackgroundJob<Outcome> job_;

 private:
  std::optional<Key> started_;
};

}  // namespace photic::gui
