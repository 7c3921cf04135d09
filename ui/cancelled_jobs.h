// Cancelled background jobs that may still be finishing a step they cannot interrupt (Gmsh's
// volume mesh, CGAL's wrap): kept, not waited for, until they are done.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace gc {

/// Job has cancel() and done(); its destructor waits for its thread.
template <typename Job>
class CancelledJobs {
 public:
  /// Cancels `job` (null: nothing) and keeps it while it still runs.
  void add(std::unique_ptr<Job> job) {
    if (!job) return;
    job->cancel();
    if (!job->done()) jobs_.push_back(std::move(job));
  }
  /// Drops the jobs that have finished.
  void dropFinished() {
    jobs_.erase(std::remove_if(jobs_.begin(), jobs_.end(),
                               [](const std::unique_ptr<Job>& j) { return j->done(); }),
                jobs_.end());
  }
  /// Jobs still running.
  std::size_t size() const { return jobs_.size(); }

 private:
  std::vector<std::unique_ptr<Job>> jobs_;
};

}  // namespace gc
