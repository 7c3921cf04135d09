// A cage generated in the background (3D: around the model; 2D: around the picture's shape), with
// its phase, progress and cancel, as a bind runs; the editor takes the result when it is done.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "core/geometry/cage.h"

namespace gc {

/// What a finished generation gives: a cage of the scene's dimension and a one-line summary.
struct GeneratedCage {
  int dim = 3;
  Cage2 cage2;
  Cage3 cage3;
  std::string summary;  ///< the generator's report ("152 vertices, 300 faces, ...")
};

class CageGenerationJob {
 public:
  /// The work: checks `cancel` (throwing Cancelled) and reports (phase, fraction).
  using Work = std::function<GeneratedCage(const std::atomic<bool>& cancel,
                                           const std::function<void(const std::string&, double)>& progress)>;
  /// Starts `work` on its own thread; `onDone` (optional) is called from it when it ends (e.g. to
  /// wake the window's event loop).
  explicit CageGenerationJob(Work work, std::function<void()> onDone = nullptr);
  /// Cancels a running generation and waits for it.
  ~CageGenerationJob();
  CageGenerationJob(const CageGenerationJob&) = delete;
  CageGenerationJob& operator=(const CageGenerationJob&) = delete;

  bool done() const { return done_.load(); }
  void cancel() { cancel_.store(true); }
  /// The phase running ("" before the first) and its fraction done.
  std::string phase() const;
  double progress() const { return progress_.load(); }
  /// After done(): the cage, or the work's exception again (Cancelled when it was cancelled).
  GeneratedCage take();

 private:
  std::atomic<bool> cancel_{false};
  std::atomic<bool> done_{false};
  std::atomic<double> progress_{0.0};
  mutable std::mutex mutex_;
  std::string phase_;
  GeneratedCage result_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace gc
