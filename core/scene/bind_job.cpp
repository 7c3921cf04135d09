// Background binding on a thread of its own.
#include "core/scene/bind_job.h"

#include <chrono>
#include <exception>

#include "core/util/errors.h"

namespace gc {

BindJob::BindJob(const Scene& scene, const std::string& method, bool withDistortion, int threads,
                 Precision precision, std::function<void()> onDone)
    : method_(method), withDistortion_(withDistortion), onDone_(std::move(onDone)) {
  thread_ = std::thread(&BindJob::run, this, scene, threads, precision);
}

BindJob::~BindJob() {
  cancel();
  wait();
}

void BindJob::rethrowError() const {
  if (exception_) std::rethrow_exception(exception_);
}

void BindJob::wait() {
  if (thread_.joinable()) thread_.join();
}

bool BindJob::waitFor(double seconds) {
  std::unique_lock<std::mutex> lock(doneMutex_);
  doneSignal_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return done_.load(); });
  return done_.load();
}

std::string BindJob::phase() const {
  std::lock_guard<std::mutex> lock(phaseMutex_);
  return phase_;
}

std::unique_ptr<SceneDeformation> BindJob::take() {
  wait();
  return std::move(result_);
}

void BindJob::run(Scene scene, int threads, Precision precision) {
  const auto start = std::chrono::steady_clock::now();
  BindOptions options;
  options.threads = threads;
  options.precision = precision;
  options.cancel = &cancel_;
  options.progress = [this](double f) { progress_.store(f); };
  options.phase = [this](const std::string& p) {
    std::lock_guard<std::mutex> lock(phaseMutex_);
    phase_ = p;
  };
  try {
    result_ = std::make_unique<SceneDeformation>(scene, method_, withDistortion_, options);
    result_->deformer2() ? result_->deformer2()->setThreads(0)
                         : result_->deformer3()->setThreads(0);
    stats_ = result_->bindStats();
    if (warnsOutsideCage(scene, method_)) {
      // Counted by the bind when the method knows the winding number from its coordinates.
      const BindStats& stats = result_->bindStats();
      outside_ = stats.outsideCounted ? stats.pointsOutside
                                      : countModelPointsOutsideCage(scene, threads);
    }
  } catch (const Cancelled&) {
    cancelled_ = true;
    exception_ = std::current_exception();
  } catch (const std::bad_alloc&) {
    error_ = "out of memory while binding " + method_;
    exception_ = std::current_exception();
  } catch (const std::exception& e) {
    error_ = e.what();
    exception_ = std::current_exception();
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {
    std::lock_guard<std::mutex> lock(doneMutex_);
    done_.store(true);
  }
  doneSignal_.notify_all();
  if (onDone_) onDone_();
}

}  // namespace gc
