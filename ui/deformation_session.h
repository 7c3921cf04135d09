// The editor's deformations: one slot per registered method, its background bind, and its posed
// model for each frame (through MethodDeformation, the same pipeline as `greencage render`).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/bind_job.h"
#include "core/scene/scene.h"
#include "render/method_deformation.h"
#include "render/scene_renderer.h"
#include "ui/cancelled_jobs.h"
#include "ui/message_log.h"

namespace gc {

/// Versions of the parts of the document a binding depends on (the editor counts them up).
struct DocumentVersions {
  std::uint64_t model = 1, rest = 1, deformed = 1;
};

/// One registered method's state in the editor.
struct MethodSlot {
  std::string method;  ///< the registry's name
  std::unique_ptr<MethodDeformation> deformation;
  std::uint64_t boundModel = 0, boundRest = 0;  ///< versions the binding was made for
  bool boundGradients = false;
  std::uint64_t evaluatedDeform = ~0ull;  ///< the deformed-cage version evaluated
  std::unique_ptr<BindJob> job;
  std::uint64_t jobModel = 0, jobRest = 0;
  /// The interior mesh size the binding / the running bind was made with (methods with
  /// supportsMeshSize: a new size needs a new bind, as a new rest cage does).
  std::optional<double> boundMeshSize, jobMeshSize;
  double bindSeconds = 0;
  std::size_t outside = 0;  ///< model points outside the cage that the method misplaces
  std::string failure;      ///< the last bind's error, for the panel
  /// Versions whose bind the user cancelled: not restarted automatically (Bind now does).
  std::uint64_t cancelledModel = 0, cancelledRest = 0;

  /// The last evaluation's model (empty before one).
  const DeformedModel& model() const;
};

/// What a shown method's binding is doing, as the Deformer panel says it.
enum class BindStatus {
  NoCage,     ///< nothing to bind yet
  Current,    ///< bound for this model and rest cage, with the gradients the display needs
  Binding,    ///< its bind is running (MethodSlot::job has the progress)
  Starting,   ///< automatic binding starts it at the next update
  Paused,     ///< automatic binding starts it once the rest cage is let go (binds may not start)
  Failed,     ///< the last bind of this cage failed (MethodSlot::failure says why)
  Cancelled,  ///< the user cancelled its bind: it waits for Bind now (or a cage change)
  TooLarge,   ///< automatic binding is on, the estimate over kAutoBindSeconds: Bind now
  Manual,     ///< automatic binding is off: Bind now
  NotShown,   ///< not in the scene's view, and its binding (if any) is not current
};

/// A bind estimate as the panel shows it: "under 0.1 s", "about 1.4 s", "about 42 s",
/// "about 12 min" (a small model's estimate is a few milliseconds, never "about 0.0 s").
std::string bindEstimateText(double seconds);

/// Binds and poses the shown methods of a scene. Everything runs on the caller's thread except the
/// binds (BindJob); GL calls need the caller's current context.
class DeformationSession {
 public:
  /// One slot per registered method, in registry order; `log` gets the binds' messages.
  explicit DeformationSession(MessageLog& log);
  ~DeformationSession();

  int bindThreads = 1;   ///< worker threads of a bind
  bool autoBind = true;  ///< start binds estimated under kAutoBindSeconds by themselves
  DeformOn deformOn = DeformOn::Auto;
  std::string glRenderer;  ///< the GL_RENDERER string (Auto uses the GPU on hardware GL)
  /// Called from a bind's thread when it is done (a window's event loop waiting for input wakes
  /// to take the result).
  std::function<void()> wake;
  /// Called on the caller's thread just before a bind starts (the editor: wait for the GL work of
  /// the frames given so far, which a software renderer still runs on the bind's cores).
  std::function<void()> beforeBind;
  /// Binds estimated to take longer than this wait for the Bind button.
  static constexpr double kAutoBindSeconds = 1.5;
  /// Binds estimated to take at most this long are waited for before a frame draws.
  static constexpr double kShortBindWaitSeconds = 0.25;

  std::vector<MethodSlot>& slots() { return slots_; }
  const std::vector<MethodSlot>& slots() const { return slots_; }
  /// The slot of a registered method (InvalidInput for another name).
  MethodSlot& slot(const std::string& method);
  const MethodSlot& slot(const std::string& method) const;

  /// Whether the scene's view shows `method`.
  static bool shown(const Scene& scene, const std::string& method);
  /// Whether the display needs coordinate gradients (distortion colours or histogram).
  static bool wantsDistortion(const Scene& scene);
  /// The estimated seconds of binding the shown methods (the costliest): from the last bind of the
  /// method on this machine (its seconds per point-face pair and thread, with or without
  /// gradients), else from the registry's BindCost.
  double estimatedBindSeconds(const Scene& scene, bool gradients) const;
  /// The binding fits the model and rest cage (it can pose the model) ...
  bool usable(const MethodSlot& s, const DocumentVersions& v) const;
  /// ... and has the gradients that the shown distortion needs (nothing to bind).
  bool current(const MethodSlot& s, const Scene& scene, const DocumentVersions& v) const;
  /// Whether a bind is running.
  bool binding() const;
  /// What the slot's binding is doing for the scene; `mayStart` as update() is given it.
  BindStatus status(const MethodSlot& s, const Scene& scene, const DocumentVersions& v,
                    bool mayStart) const;

  /// Takes finished binds (logging each), then starts the binds the shown methods need: by
  /// themselves when `mayStart` and autoBind and the estimate is small, always with `force`.
  void update(const Scene& scene, const DocumentVersions& v, bool mayStart, bool force);
  /// Whether update() with these arguments would start a bind.
  bool wouldStart(const Scene& scene, const DocumentVersions& v, bool mayStart, bool force) const;
  /// Waits up to `limit` seconds for the running binds when they are estimated to take no longer:
  /// a short bind then has every core to itself instead of sharing them with a frame drawn beside
  /// it, and that frame shows its result (the window waits at most `limit`).
  void waitForShortBinds(const Scene& scene, double limit);
  /// Cancels the running binds (the previous bindings are kept). A cancelled bind that cannot stop
  /// at once finishes on its own thread and is dropped later, without waiting for it.
  void cancel();
  /// Cancelled binds still finishing (retiredBinds() of them).
  std::size_t retiredBinds() const { return retired_.size(); }
  /// Drops every binding and evaluation (a new document).
  void reset();
  /// The next evaluation is a full one (no partial update).
  void invalidateEvaluations();
  /// Poses the shown methods' models for the scene's deformed cage (only what changed); the
  /// renderer (null without GL: CPU only) takes the GPU path's positions.
  void evaluate(const Scene& scene, const DocumentVersions& v, SceneRenderer* renderer);
  /// Fills the frames of the shown methods; returns whether any positions are on the GPU.
  bool fill(FrameInput& in, const Scene& scene, bool withDistortion) const;

 private:
  /// Whether update() starts the slot's bind without being forced (it is not current then).
  bool startsAutomatically(const MethodSlot& s, const Scene& scene,
                           const DocumentVersions& v) const;
  /// Whether update() starts the slot's bind (a shown method whose binding is not current and
  /// whose right bind is not running; by itself, or with `force`).
  bool needsStart(const MethodSlot& s, const Scene& scene, const DocumentVersions& v,
                  bool force) const;
  void start(MethodSlot& s, const Scene& scene, const DocumentVersions& v);
  void take(MethodSlot& s, const Scene& scene, const DocumentVersions& v);

  MessageLog& log_;
  std::vector<MethodSlot> slots_;
  /// Measured seconds per point-face pair and thread, by method and gradients.
  std::map<std::pair<std::string, bool>, double> measured_;
  /// Learned kernel setups (seconds at the default mesh size), by method and dimension.
  std::map<std::pair<std::string, int>, double> measuredSetup_;
  /// Cancelled binds still running (a setup step that cannot be interrupted, Gmsh's volume mesh,
  /// may run on for seconds): dropped by a later update(), waited for when the session ends.
  CancelledJobs<BindJob> retired_;
};

}  // namespace gc
