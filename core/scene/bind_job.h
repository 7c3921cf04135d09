// Background binding: a SceneDeformation computed on worker threads while the editor keeps drawing,
// with progress and cancel; the editor swaps the result in when it is done.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/scene/scene.h"
#include "core/scene/scene_deformation.h"

namespace gc {

/// One bind of one method for a copy of a scene, on its own thread (the bind itself uses `threads`
/// worker threads). Destroying a running job cancels it and waits.
class BindJob {
 public:
  /// Starts binding the registered `method` for `scene` (copied), with gradients when
  /// `withDistortion`, storing the coordinates in `precision` (the editor: float32).
  BindJob(const Scene& scene, const std::string& method, bool withDistortion, int threads,
          Precision precision = Precision::Single, std::function<void()> onDone = nullptr);
  ~BindJob();
  BindJob(const BindJob&) = delete;
  BindJob& operator=(const BindJob&) = delete;

  const std::string& method() const { return method_; }
  bool withDistortion() const { return withDistortion_; }
  /// Fraction done in [0, 1].
  double progress() const { return progress_.load(); }
  /// The phase running: "" before the first, then the kernel's setup phases (harmonic:
  /// "meshing", "factorisation", "solves"), then "evaluation" (BindOptions::phase).
  std::string phase() const;
  /// Asks the bind to stop; done() turns true soon after, with cancelled() set.
  void cancel() { cancel_.store(true); }
  bool done() const { return done_.load(); }
  bool cancelled() const { return cancelled_; }
  /// The error message when the bind failed (after done()).
  const std::string& error() const { return error_; }
  /// Throws the bind's exception again when it failed (after done()); a cancelled bind throws
  /// Cancelled.
  void rethrowError() const;
  /// Wall seconds the bind took (after done()).
  double seconds() const { return seconds_; }
  /// The bind's statistics (kernel setup and its figures, the pass over the points), after a
  /// successful done().
  const BindStats& bindStats() const { return stats_; }
  /// The model points outside the rest cage when the method misplaces them (warnsOutsideCage:
  /// Green without exit faces, a method not defined outside), for a warning; 0 otherwise. After
  /// done().
  std::size_t outsidePoints() const { return outside_; }
  /// Takes the result (after done(), null when cancelled or failed).
  std::unique_ptr<SceneDeformation> take();
  /// Blocks until done().
  void wait();
  /// Blocks until done() or `seconds` have passed; returns done().
  bool waitFor(double seconds);

 private:
  void run(Scene scene, int threads, Precision precision);

  std::string method_;
  bool withDistortion_;
  std::function<void()> onDone_;  ///< called on the bind's thread when it is done (wakes a UI)
  std::atomic<double> progress_{0.0};
  mutable std::mutex phaseMutex_;
  std::string phase_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> done_{false};
  std::mutex doneMutex_;  ///< with doneSignal_: waitFor()
  std::condition_variable doneSignal_;
  bool cancelled_ = false;
  std::string error_;
  std::exception_ptr exception_;
  double seconds_ = 0.0;
  BindStats stats_;
  std::size_t outside_ = 0;
  std::unique_ptr<SceneDeformation> result_;
  std::thread thread_;
};

}  // namespace gc
