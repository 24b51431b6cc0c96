#pragma once
// One piece of long work (building a skill, REPS, fitting a localization model, collecting grasps)
// on its own thread, so the UI never waits: the UI frame polls it, reads its progress and takes the
// result or the error message once it is done. A job can be asked to stop (its work function reads
// `cancel`); destroying a running job asks it to stop and waits for it. No GUI code.
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace tactus::app {

// What a job's work function reports and reads; shared with the UI thread.
class JobProgress {
 public:
  void set(double fraction, std::string stage) {
    fraction_.store(fraction);
    const std::lock_guard<std::mutex> lock(mutex_);
    stage_ = std::move(stage);
  }
  void set_fraction(double fraction) { fraction_.store(fraction); }
  [[nodiscard]] double fraction() const { return fraction_.load(); }  // 0 .. 1, as far as known
  [[nodiscard]] std::string stage() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
  }
  std::atomic<bool> cancel{false};

 private:
  std::atomic<double> fraction_{0.0};
  mutable std::mutex mutex_;
  std::string stage_;
};

template <class Result>
class BackgroundJob {
 public:
  using Work = std::function<Result(JobProgress&)>;

  BackgroundJob() = default;
  ~BackgroundJob() { join(true); }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Starts `work` on a new thread. Returns false (and does nothing) while one is running.
  bool start(Work work) {
    if (running()) return false;
    join(false);
    progress_ = std::make_unique<JobProgress>();
    done_.store(false);
    result_.reset();
    error_.clear();
    thread_ = std::thread([this, work = std::move(work), p = progress_.get()] {
      try {
        Result r = work(*p);
        const std::lock_guard<std::mutex> lock(mutex_);
        result_ = std::move(r);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        error_ = "unknown error";
      }
      done_.store(true);
    });
    return true;
  }

  [[nodiscard]] bool running() const { return thread_.joinable() && !done_.load(); }
  // A finished job's result, once (joins its thread); nullopt while running or after an error.
  std::optional<Result> take_result() {
    if (!thread_.joinable() || !done_.load()) return std::nullopt;
    join(false);
    const std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Result> r = std::move(result_);
    result_.reset();
    return r;
  }
  // The error of the last finished job ("" if none); stays until the next start.
  [[nodiscard]] std::string error() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  [[nodiscard]] bool finished() const { return thread_.joinable() && done_.load(); }
  void request_cancel() {
    if (progress_) progress_->cancel.store(true);
  }
  [[nodiscard]] const JobProgress* progress() const { return progress_.get(); }

 private:
  void join(bool cancel) {
    if (!thread_.joinable()) return;
    if (cancel) request_cancel();
    thread_.join();
  }

  std::thread thread_;
  std::unique_ptr<JobProgress> progress_;
  std::atomic<bool> done_{false};
  mutable std::mutex mutex_;
  std::optional<Result> result_;
  std::string error_;
};

}  // namespace tactus::app
