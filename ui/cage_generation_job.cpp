// The background cage generation: one thread per job, its result or exception kept for take().
#include "ui/cage_generation_job.h"

#include <utility>

namespace gc {

CageGenerationJob::CageGenerationJob(Work work, std::function<void()> onDone) {
  thread_ = std::thread([this, work = std::move(work), onDone = std::move(onDone)] {
    try {
      GeneratedCage cage = work(cancel_, [this](const std::string& phase, double fraction) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          phase_ = phase;
        }
        progress_.store(fraction);
      });
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(cage);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
    }
    done_.store(true);
    if (onDone) onDone();
  });
}

CageGenerationJob::~CageGenerationJob() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

std::string CageGenerationJob::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_;
}

GeneratedCage CageGenerationJob::take() {
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  return std::move(result_);
}

}  // namespace gc
