// The editor: one document (a scene with its cage), its deformations bound in the background, the
// Dear ImGui menus and panels, the cage-editing tools and the view; fed by InputEvents, drawn into
// a window-sized framebuffer.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/scene/scene_deformation.h"
#include "render/framebuffer.h"
#include "render/method_deformation.h"
#include "render/scene_renderer.h"
#include "ui/cage_edits.h"
#include "ui/cancelled_jobs.h"
#include "ui/cage_generation_job.h"
#include "ui/cage_intersection_highlight.h"
#include "ui/deformation_session.h"
#include "ui/document.h"
#include "ui/edit_history.h"
#include "ui/file_browser.h"
#include "ui/input_event.h"
#include "ui/message_log.h"
#include "ui/panels/panel.h"
#include "ui/picking.h"
#include "ui/selection.h"
#include "ui/transform_tool.h"
#include "ui/user_files.h"

struct ImGuiContext;

namespace gc {

class ImGuiInput;
class ImGuiRenderer;

struct EditorOptions {
  double autosaveSeconds = 60.0;  ///< autosave period of unsaved changes (<= 0: off)
  DeformOn deformOn = DeformOn::Auto;
  std::string glRenderer;    ///< GL_RENDERER / GL_VERSION as loadGl returned it
  float uiScale = 1.0f;      ///< HiDPI content scale
  bool logToStderr = false;  ///< echo the log (scripted runs)
  /// Wait for the GL to finish each part of a frame, so the frame-time parts are honest (always
  /// on software GL, where nothing overlaps anyway).
  bool finishEachPart = false;
  /// Keep every frame's times for frameTimes() (benchmarks, --frame-report).
  bool recordFrames = false;
  /// Called from another thread when the editor wants a frame (a bind finished): wakes an event
  /// loop that waits for input.
  std::function<void()> wake;
};

/// What the mouse and keys edit: the deformed cage (posing the model) or the rest cage (the bind
/// pose; the model is shown undeformed and is bound again afterwards).
enum class EditMode { Deform, Rest };

/// The active tool in the view. Select: click / shift-click / box select / drag, and G R S.
enum class Tool { Select, DrawLoop, InsertVertex, ExitFaces };

/// A menu command: "File/Save scene as". `takesPath`: it asks for a file (the browser), unless a
/// script gives the path.
struct EditorAction {
  std::string item;
  std::string shortcut;  ///< e.g. "Ctrl+Shift+Z", "F12", "1" (key names as key_names.h)
  bool takesPath = false;
  FileBrowserMode browseMode = FileBrowserMode::Open;
  std::vector<FileFilter> filters;  ///< for the file browser
  bool separatorBefore = false;
  std::function<bool()> enabled;  ///< null: always
  std::function<bool()> checked;  ///< null: not a toggle
  std::function<void(const std::string& path)> run;
};

class Editor {
 public:
  /// Needs a current GL 3.3 context with GL loaded; owns the ImGui context it creates.
  explicit Editor(const EditorOptions& options);
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  /// Opens files by the FILE rules (core/scene_from_files.h), or demo:l-checkerboard when empty.
  /// A cage that cannot be used leaves the model open without one; when nothing can be opened the
  /// demo is. Either error is logged last (the status bar shows it).
  void openInitial(const std::vector<std::string>& files);
  /// Opens a scene made in code (benchmarks, tests); nothing is unsaved afterwards.
  void openScene(Scene scene) { setScene(std::move(scene), ""); }

  /// One input event (mouse in window pixels from the top-left).
  void handle(const InputEvent& event);

  /// Builds the UI, deforms, and draws one width x height frame into windowFramebuffer().
  void frame(int width, int height);
  const Framebuffer& windowFramebuffer() const { return *window_; }

  /// "NAME - GreenCage", with a '*' before it while there are unsaved changes.
  std::string windowTitle() const;
  /// The window's close button: quits at once when nothing is unsaved, else asks.
  void requestQuit();
  /// Whether the editor should close now.
  bool shouldQuit() const { return quit_; }
  /// Leaving without asking (a script's `quit`): the autosave recovery, if any, stays.
  void quitNow() { quit_ = true; }

  // ---- for scripts and tests -----------------------------------------------------------------
  /// Runs a menu command as the menu does (`path` given: used instead of asking). "File/Recent/N"
  /// opens the Recent menu's N-th file (1: the newest). InvalidInput for an unknown or disabled
  /// item.
  void runMenuItem(const std::string& item, const std::string& path);
  /// Where cage vertex `vertex` is drawn in the window (the first view), or nullopt with the reason
  /// when it is not visible (no such vertex, outside the view, hidden, or under a panel).
  std::optional<glm::dvec2> cageVertexPixel(int vertex, std::string* why) const;
  /// Whether a bind is running.
  bool binding() const;
  /// Whether binds wait for the end of the frame being drawn to start: a bind too long to wait
  /// for starts only once the frame's drawing (shaders, uploads, rasterisation on a software
  /// renderer) has finished, so that it has the cores to itself. Holds during a frame only.
  bool bindPending() const { return bindsDeferred_; }
  /// Writes the last frame as a PNG (atomically). File > Save screenshot instead writes the next
  /// frame drawn without a menu, prompt or dialog (the browser that asked for the file included).
  void saveScreenshot(const std::string& path) const;
  const std::vector<EditorAction>& actions() const { return actions_; }
  const Scene& scene() const { return doc_.scene(); }
  /// The views drawn by the last frame: their matrices and their pixels in the window.
  const std::vector<PickView>& views() const { return pickViews_; }
  const MessageLog& log() const { return log_; }
  const Selection& selection() const { return selection_; }
  bool dirty() const { return doc_.dirty(); }
  /// Frame time parts of the last frame, in milliseconds.
  struct FrameTimes {
    double total = 0, deform = 0, scene = 0, ui = 0;
  };
  const FrameTimes& lastFrameTimes() const { return last_; }
  /// Every frame's times since the start (with EditorOptions::recordFrames).
  const std::vector<FrameTimes>& frameTimes() const { return allFrames_; }

  // ---- for the panels (ui/panels/) -----------------------------------------------------------
  Document& document() { return doc_; }
  DeformationSession& session() { return session_; }
  const EditorOptions& options() const { return options_; }
  const DocumentVersions& versions() const { return doc_.versions(); }
  bool wantsDistortion() const { return DeformationSession::wantsDistortion(doc_.scene()); }
  /// Binds the shown methods now (the Bind now button), however long the estimate.
  void bindNow() { updateBinds(true); }
  /// Starts the binds that wait for the end of the frame (bindPending()), after the frame's GL
  /// work has finished; frame() calls it last.
  void startDeferredBinds();
  /// Whether binds may start now (not while the rest cage is being dragged or transformed).
  bool bindsMayStart() const;
  /// Shows `methods` (1-4 registered names); one method also becomes the scene's method.
  void showMethods(const std::vector<std::string>& methods);
  /// Whether the registered method is defined for the scene's dimension.
  bool methodFitsScene(const std::string& method) const;
  /// The methods "Side by side" shows: the scene's view when it shows several, else the last
  /// compared set (at first the registry's first two), those defined for the scene, in registry
  /// order.
  std::vector<std::string> comparedMethods() const;
  bool inComparedSet(const std::string& method) const;
  /// Adds the method to the compared set or takes it out (2 to 4 stay); the view follows when it
  /// shows the compared set.
  void toggleCompared(const std::string& method);
  /// Records the cage as it is as one undo step, logged as `description` (nothing when unchanged);
  /// a picture follows a changed rest cage (pictureFollowsCage).
  void commitEdit(const std::string& description);
  /// Clips the picture to the rest cage again (or shows it whole), as the scene asks; the model
  /// is then bound anew.
  void pictureFollowsCage();
  EditMode mode() const { return mode_; }
  void setMode(EditMode mode);
  Tool tool() const { return tool_; }
  void setTool(Tool tool) { tool_ = tool; }
  /// The points of the 2D loop being clicked.
  std::size_t loopPointCount() const { return loopPoints_.size(); }
  void closeLoop();
  void resetCage();
  void openBoxCageDialog() { boxCageDialog_ = true; }
  /// Cage > Generate cage...: the dialog (vertex budget and offset), then a background job.
  void openCageGenerationDialog() { cageDialog_ = true; }
  /// Starts generating a cage around the model (3D) or the picture's shape (2D) with about
  /// `vertices` vertices, `offset` from it (3D: a fraction of the model's diagonal; 2D: pixels;
  /// 0: automatic). The result replaces the cage as one undoable edit when it is done. Throws
  /// InvalidInput for a budget out of range, a negative offset, no model, or a generation running.
  void startCageGeneration(int vertices, double offset);
  /// Whether a generated cage is on its way, and that job (null when none).
  bool generatingCage() const { return cageJob_ != nullptr; }
  const CageGenerationJob* cageGenerationJob() const { return cageJob_.get(); }
  void cancelCageGeneration();
  bool transforming() const { return transform_.has_value(); }
  std::vector<glm::dvec3> editedCageVertices() const;  ///< the cage being edited, as 3D points
  void setEditedVertices(const std::vector<int>& indices, const std::vector<glm::dvec3>& pos);
  int editedVertexCount() const;
  /// The distortion under the mouse ("" when none), for the Distortion panel.
  const std::string& cursorValue() const { return cursorValue_; }

 private:
  enum class Drag { None, Pending, Move, Box, Orbit, Pan };
  enum class Prompt { None, Unsaved, Recovery };

  // documents (editor.cpp)
  /// Replaces the document by `scene`, loaded in full (nothing unsaved afterwards; the replaced
  /// document's own autosave is removed).
  void setScene(Scene scene, const std::string& path);
  void openPath(const std::string& path);
  /// The Recent menu's `index`-th file (0: the newest), opened as File > Open opens it.
  void openRecent(std::size_t index);
  void openFiles(const std::vector<std::string>& files);
  /// Opens the files as a new scene at once (no unsaved-changes question); false, with the error
  /// logged, when they cannot be opened.
  bool openNow(const std::vector<std::string>& files);
  void newImageScene(const std::string& model);
  void newMeshScene(const std::string& path);
  void loadCageFile(const std::string& path);
  bool saveTo(const std::string& path);
  void exportModel(const std::string& path);
  void exportCage(const std::string& path);
  void generateBoxCage(const std::array<int, 3>& n, double margin);
  // generated cages (editor_cage_generation.cpp)
  /// Takes a finished generation's cage into the document (each frame).
  void pollCageGeneration();
  void drawCageGenerationDialog();
  void autosaveIfDue();
  /// Removes the autosave (an earlier session's or this one's); false, logged, when it cannot be
  /// removed (it is then still offered).
  bool discardRecoveryFile();
  /// Removes the autosave when this session wrote (or recovered) it; an earlier session's stays.
  void discardOwnRecovery();
  void recoverFromAutosave();
  /// Runs `then` now when nothing is unsaved, else after the user saved or chose Don't save. Don't
  /// save changes nothing by itself: `then` replacing the document (setScene) drops the changes
  /// and their autosave, and a `then` that fails leaves them as they were.
  void guardUnsaved(const std::string& what, std::function<void()> then);
  /// Logs "what: reason" as an error and returns it.
  std::string reportError(const std::string& what, const std::exception& e);
  /// Adds a file to the recent list; a list that cannot be written is a warning, not a failure.
  void rememberRecent(const std::string& path);

  // cage state and history (editor_cage.cpp)
  void undo();
  void redo();
  void stepHistory(bool forward);  ///< undo (false) or redo (true)
  void flipCageVertically();
  /// Scales and moves the cage (its poses too) onto the picture where it lies, aspect ratio kept.
  void fitCageToPicture();
  /// The reverse: places the picture under the cage (scaled uniformly, centred, as fitCageToPicture
  /// would fit the cage on it), the cage's coordinates kept.
  void fitPictureToCage();
  /// The model was made again by the document (a picture placed anew by undo or redo): drawn and
  /// selected afresh.
  void modelReplaced();
  void deleteSelected();
  /// Takes the cage of `state` of the scene's dimension (rest, deformed, exit faces) as an edit of
  /// the cage's topology: the cage's file paths and the poses are dropped.
  void takeEditedCage(const CageState& state);
  /// 2D: the cage edge (as the edited cage is drawn) near `mouse` in `view`.
  EdgePick cageEdgeAt(const PickView& view, glm::dvec2 mouse) const;
  void toggleExitFaceAt(glm::dvec2 mouse);
  void insertVertexAt(glm::dvec2 mouse);
  // 3D topology edits of the selection (editor_cage_3d_edits.cpp)
  enum class Cage3Op { SplitEdge, SplitFace, CollapseEdge, DeleteVertex, FlipEdge };
  /// Runs `op` on the selected vertices (two joined by an edge, the three of a face, or one) of
  /// the rest cage, the deformed cage following, as one undo step; the coordinates are bound
  /// again as after any rest-cage edit. A selection that does not fit, or an edit refused by
  /// core/geometry/cage_3d_edits.h, is logged with the reason and changes nothing.
  void editCage3(Cage3Op op);
  /// Warns in the log when the rest cage intersects or touches itself (the first pair and the
  /// count; its faces are highlighted in the view), and says so when only the deformed cage does.
  /// `source` names the cage.
  void warnIfCageIntersects(const std::string& source);

  // deformation (editor_deform.cpp; the work is DeformationSession's)
  /// Takes finished binds and starts the needed ones (none while the rest cage is dragged): short
  /// ones at once (and waits for them), longer ones at the end of the frame (startDeferredBinds).
  void updateBinds(bool force);
  void cancelBinds() { session_.cancel(); }
  void evaluate();

  // view and tools (editor_view.cpp)
  const PickView* viewAt(glm::dvec2 mouse) const;  ///< the view under the mouse (or null)
  /// Whether a cage vertex at a window pixel and depth is seen, not hidden by the drawn model.
  SeenTest seenTest() const;
  /// The cage vertex a click at `mouse` would take with the Select tool (-1: none).
  int hoveredVertexAt(glm::dvec2 mouse) const;
  bool overUi(glm::dvec2 mouse) const;
  void viewportMouseDown(const InputEvent& e);
  void viewportMouseMove(glm::dvec2 mouse);
  void viewportMouseUp(const InputEvent& e);
  void viewportScroll(const InputEvent& e);
  /// Keys of the view: `modalOnly` handles only those of a running transform or a loop being
  /// clicked (they come before the menu shortcuts). Returns whether the key was used.
  bool viewportKey(const InputEvent& e, bool modalOnly);
  void beginTransform(TransformMode mode, glm::dvec2 mouse);
  void updateTransform();
  void confirmTransform();
  void cancelTransform();
  void frameModel();
  void updateCursorValue();
  void drawViewOverlays();

  // menus, panels and dialogs (editor_panels.cpp, editor_actions.cpp)
  void buildActions();
  const EditorAction* findAction(const std::string& item) const;
  void runAction(const EditorAction& action, const std::string& path);
  bool shortcut(const InputEvent& e);
  void drawMenuBar();
  void drawSidePanel();
  void drawStatsPanel();
  void drawLogPanel();
  void drawStatusBar();
  void drawPrompts();
  void drawDialogs();
  /// Returns the banner's top edge (window pixels), the view's bottom when there is none.
  float drawRecoveryBanner();
  /// The command line's error over the view, above the recovery banner (whose top is `above`).
  void drawStartupErrorBanner(float above);
  void dismissStartupError() { startupError_ = {}; }
  void askForPath(const std::string& title, FileBrowserMode mode, std::vector<FileFilter> filters,
                  const std::string& defaultName, std::function<void(const std::string&)> then);
  /// Writes pendingScreenshot_ from this frame (called at the end of a frame without popups).
  void writePendingScreenshot();
  std::string toolName() const;

  EditorOptions options_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<ImGuiInput> input_;
  std::unique_ptr<ImGuiRenderer> imguiRenderer_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<Framebuffer> window_, view_;
  MessageLog log_;
  RecentFiles recent_;
  FileBrowser browser_;
  std::function<void(const std::string&)> browserThen_;
  std::vector<EditorAction> actions_;
  std::vector<std::unique_ptr<Panel>> panels_;  ///< the side column (ui/panels/)

  Document doc_;                       ///< the scene, its file, unsaved state, history and autosave
  DeformationSession session_{log_};   ///< one slot per registered method
  std::vector<std::string> compared_;  ///< the compared set of the last side-by-side view
  /// A document just opened: its binds start whatever their estimate (its saved pose shows as
  /// soon as they are done).
  bool bindOnOpen_ = false;
  bool bindsDeferred_ = false;  ///< see bindPending()
  bool forceDeferred_ = false;  ///< the deferred binds start whatever their estimate

  EditMode mode_ = EditMode::Deform;
  Tool tool_ = Tool::Select;
  Selection selection_;
  std::vector<glm::dvec2> loopPoints_;  ///< the 2D loop being clicked
  std::optional<TransformTool> transform_;
  std::vector<int> transformIndices_;
  CageState transformStart_;
  /// The drawn cage's intersecting faces, found again when it changed (once a frame at most).
  CageIntersectionHighlight intersections_;
  bool showIntersections_ = true;  ///< View > Cage intersections

  Drag drag_ = Drag::None;
  MouseButton dragButton_ = MouseButton::Left;
  glm::dvec2 mouse_{-1.0}, dragStart_{0.0};
  unsigned dragModifiers_ = 0;
  int pressedVertex_ = -1;
  int hoveredVertex_ = -1;  ///< under the mouse as it last moved (the hover ring)
  bool pressedWasSelected_ = false;
  Camera dragCamera_;

  // layout of the last frame (window pixels)
  Viewport viewport_;
  std::vector<ViewLayout> views_;
  std::vector<PickView> pickViews_;                  ///< views_ for picking
  std::vector<std::array<float, 4>> floatingRects_;  ///< ImGui windows over the view (x, y, w, h)
  bool modalOpen_ = false;
  /// File > Save screenshot's file, written at the end of the next frame without popups.
  std::string pendingScreenshot_;
  bool drawFailed_ = false;  ///< reported once, not every frame
  bool showLog_ = true;
  bool showHelp_ = false;
  bool boxCageDialog_ = false;
  std::array<int, 3> boxCells_{2, 2, 2};
  float boxMargin_ = 0.05f;
  bool cageDialog_ = false;
  int cageVertices_ = 150;     ///< the dialog's vertex budget in 3D
  int cageVertices2d_ = 24;    ///< and in 2D
  float cageOffset_ = 0.0f;    ///< the dialog's offset (0: automatic)
  std::unique_ptr<CageGenerationJob> cageJob_;
  /// Cancelled generations still finishing their current step (the wrap cannot be interrupted):
  /// kept until done, so that Cancel does not wait for them.
  CancelledJobs<CageGenerationJob> cancelledCageJobs_;
  std::uint64_t cageJobModel_ = 0;  ///< the model version the running generation is for
  int cageJobDim_ = 3;
  bool checkerDialog_ = false;
  std::array<int, 2> checkerSquares_{8, 8};

  /// The files of the command line could not be opened (or their cage not loaded): shown in a
  /// banner on the view, and in the status bar instead of the log's routine lines after it (a
  /// later warning or error shows), until dismissed (its close button or Escape) or another
  /// document opens.
  struct StartupError {
    std::string title;    ///< the banner's title ("" when there is no error)
    std::string message;  ///< what was logged
    std::string note;     ///< what the editor did instead
    std::size_t logged = 0;  ///< the log's size once it was logged
  } startupError_;

  Prompt prompt_ = Prompt::None;
  std::string promptWhat_;
  std::function<void()> afterPrompt_;
  bool autosaveBlockedNoted_ = false;
  bool quit_ = false;

  std::string cursorValue_;
  std::string textureWarningShown_;  ///< the renderer's texture warning last put in the log
  glm::dvec2 cursorValueMouse_{-1.0};
  std::uint64_t cursorValueDeform_ = 0;
  std::vector<double> frameHistory_;  ///< recent total frame times (ms)
  FrameTimes last_;
  /// What the Stats panel shows, refreshed twice a second (a panel that changes every frame would
  /// be redrawn every frame).
  struct ShownStats {
    FrameTimes frame;
    double median = 0, worst = 0;
    std::chrono::steady_clock::time_point at;
  } shown_;
  std::vector<FrameTimes> allFrames_;
  std::chrono::steady_clock::time_point lastFrame_;
};

}  // namespace gc
