// The editor's life cycle, documents (open, save, export, autosave, recovery) and the frame.
#include "ui/editor.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "core/deform/deformation_method.h"
#include "core/io/atomic_file.h"
#include "core/geometry/box_cage.h"
#include "core/io/cage_io.h"
#include "core/scene/demo_scenes.h"
#include "core/util/errors.h"
#include "core/io/gltf_io.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/io/obj_io.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_from_files.h"
#include "render/gl_context.h"
#include "render/imgui_renderer.h"
#include "render/text_renderer.h"
#include "ui/imgui_input.h"

namespace gc {

namespace fs = std::filesystem;

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void applyStyle(float scale) {
  ImGuiStyle& style = ImGui::GetStyle();
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.FramePadding = ImVec2(6, 3);
  style.ItemSpacing = ImVec2(8, 5);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.96f, 0.96f, 0.97f, 1.0f);
  style.Colors[ImGuiCol_PopupBg] = ImVec4(0.98f, 0.98f, 0.99f, 1.0f);
  style.Colors[ImGuiCol_Header] = ImVec4(0.80f, 0.86f, 0.95f, 1.0f);
  // Dialogs do not darken the window behind them: the scene, the panels and the log stay readable
  // while a file name is typed (a dialog is modal all the same: clicks outside it do nothing).
  style.Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  style.ScaleAllSizes(scale);
}

}  // namespace

Editor::Editor(const EditorOptions& options) : options_(options) {
  if (isSoftwareRenderer(options_.glRenderer)) options_.finishEachPart = true;
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
  io.LogFilename = nullptr;
  const float scale = std::max(1.0f, options_.uiScale);
  std::error_code ec;
  if (fs::is_regular_file(TextRenderer::kDefaultFontPath, ec))
    io.Fonts->AddFontFromFileTTF(TextRenderer::kDefaultFontPath, std::round(15.0f * scale));
  else
    io.Fonts->AddFontDefault();
  applyStyle(scale);
  input_ = std::make_unique<ImGuiInput>();
  imguiRenderer_ = std::make_unique<ImGuiRenderer>();
  renderer_ = std::make_unique<SceneRenderer>();
  if (!renderer_->hasText()) log_.warning(renderer_->textWarning());
  log_.echoToStderr(options_.logToStderr);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Every core: while a bind runs the window draws only on input and twice a second.
  session_.bindThreads = int(hw);
  session_.wake = options_.wake;
  // A frame's drawing may still be running on the software renderer's threads (llvmpipe), on the
  // cores the bind is about to take: it is let finish first.
  session_.beforeBind = [] { waitForGl(); };
  session_.deformOn = options_.deformOn;
  session_.glRenderer = options_.glRenderer;
  recent_.load();
  doc_.findEarlierAutosave();
  if (doc_.recovery())
    log_.info("an autosave from " + doc_.recovery()->savedAt + " (" + doc_.recovery()->sceneName +
              ") can be recovered");
  lastFrame_ = std::chrono::steady_clock::now();
  buildActions();
  panels_ = makeSidePanels();
}

Editor::~Editor() {
  session_.reset();  // the GPU coordinates go while the context is current
  renderer_.reset();
  imguiRenderer_.reset();
  view_.reset();
  window_.reset();
  ImGui::DestroyContext(imgui_);
}

namespace {

/// The scene file that files open from, when they are one ("" for a demo or a model).
std::string sceneFileOf(const std::vector<std::string>& files) {
  const bool sceneFile = files.size() == 1 && fileRoleOf(files[0]) == FileRole::Scene &&
                         files[0].rfind("demo:", 0) != 0;
  return sceneFile ? files[0] : "";
}

}  // namespace

void Editor::openInitial(const std::vector<std::string>& files) {
  if (files.empty()) {
    setScene(makeDemoScene("l-checkerboard"), "");
    return;
  }
  try {
    OpenedFiles opened = sceneFromFilesKeepingModel(files);
    setScene(std::move(opened.scene), sceneFileOf(files));
    const bool cageFailed = !opened.cageError.empty();
    for (const auto& f : files)
      if (f.rfind("demo:", 0) != 0 && !(cageFailed && f == opened.cagePath)) rememberRecent(f);
    // Logged after the scene's own messages, so that the status bar shows it.
    if (cageFailed) {
      std::string why = opened.cageError;  // it usually starts with the cage's name already
      if (why.rfind(opened.cagePath + ":", 0) != 0) why = opened.cagePath + ": " + why;
      const std::string message = "could not load the cage " + why;
      log_.error(message + " (the model is opened without a cage)");
      startupError_ = {"Could not load the cage", message, "The model is open without a cage.",
                       log_.entries().size()};
    }
  } catch (const std::exception& e) {
    // Nothing of the files could be opened: the demo, with the error shown last.
    setScene(makeDemoScene("l-checkerboard"), "");
    const std::string message = reportError("could not open " + files[0], e);
    startupError_ = {"Could not open " + fs::path(files[0]).filename().string(), message,
                     "The demo scene is open instead.", log_.entries().size()};
  }
}

bool Editor::openNow(const std::vector<std::string>& files) {
  try {
    // Loaded in full before the document is replaced: a failure leaves it as it was.
    Scene scene = sceneFromFiles(files);
    setScene(std::move(scene), sceneFileOf(files));
    for (const auto& f : files)
      if (f.rfind("demo:", 0) != 0) rememberRecent(f);
    return true;
  } catch (const std::exception& e) {
    reportError("could not open " + files[0], e);
    return false;
  }
}

// ---- documents -------------------------------------------------------------------------------

void Editor::setScene(Scene scene, const std::string& path) {
  session_.reset();
  dismissStartupError();  // it was about the files the editor started with
  if (scene.view.size() > 1) compared_ = scene.view;
  for (const auto& w : scene.warnings) log_.warning(w);
  scene.warnings.clear();
  const std::string autosaveProblem = doc_.replace(std::move(scene), path);
  bindOnOpen_ = true;
  if (!autosaveProblem.empty()) log_.error(autosaveProblem);
  renderer_->invalidateModel();
  selection_.clear();
  loopPoints_.clear();
  transform_.reset();
  drag_ = Drag::None;
  mode_ = EditMode::Deform;
  tool_ = Tool::Select;
  log_.info("opened " + doc_.scene().name + " (" +
            std::to_string(doc_.scene().model.positions.size()) + " vertices, " +
            std::to_string(doc_.scene().dim) + "D)");
  warnIfCageIntersects(doc_.scene().cagePath.empty()
                           ? doc_.scene().name + "'s cage"
                           : fs::path(doc_.scene().cagePath).filename().string());
  if (!sceneHasCage(doc_.scene())) {
    if (doc_.scene().dim == 2) {
      tool_ = Tool::DrawLoop;
      log_.info(
          "click to place the cage's vertices around the picture; click the first vertex "
          "(or press Enter) to close the loop; or Cage > Generate cage");
    } else {
      log_.info("the model has no cage yet: Cage > Generate cage, Generate box cage, or File > Open cage");
    }
  }
}

void Editor::openPath(const std::string& path) {
  openFiles({path});
}

void Editor::openFiles(const std::vector<std::string>& files) {
  if (files.empty()) return;
  // A lone cage or a second file for the current model: a new cage for this scene.
  if (files.size() == 1 && fileRoleOf(files[0]) == FileRole::Cage2) {
    loadCageFile(files[0]);
    return;
  }
  guardUnsaved("open " + fs::path(files[0]).filename().string(), [this, files] { openNow(files); });
}

void Editor::newImageScene(const std::string& model) {
  guardUnsaved("start a new 2D scene", [this, model] {
    try {
      setScene(makeModelScene(model), "");
      if (model.rfind("checkerboard:", 0) != 0) rememberRecent(model);
    } catch (const std::exception& e) {
      reportError("could not start a 2D scene from " + model, e);
    }
  });
}

void Editor::newMeshScene(const std::string& path) {
  guardUnsaved("start a new 3D scene", [this, path] {
    try {
      setScene(makeModelScene(path, 3), "");
      rememberRecent(path);
    } catch (const std::exception& e) {
      reportError("could not start a 3D scene from " + path, e);
    }
  });
}

void Editor::loadCageFile(const std::string& path) {
  try {
    std::vector<std::string> warnings;
    Scene next = doc_.scene();
    next.model = SceneModel{};  // only the cage is taken; the picture follows it in commitEdit
    setSceneCage(next, path, warnings);
    for (const auto& w : warnings) log_.warning(w);
    cancelTransform();
    loopPoints_.clear();
    doc_.scene().restCage2 = next.restCage2;
    doc_.scene().deformedCage2 = next.deformedCage2;
    doc_.scene().restCage3 = next.restCage3;
    doc_.scene().deformedCage3 = next.deformedCage3;
    doc_.scene().exitFaces = next.exitFaces;
    doc_.scene().poses.clear();
    doc_.scene().cagePath = next.cagePath;
    doc_.scene().deformedCagePath.clear();
    selection_.clear();
    tool_ = Tool::Select;
    doc_.scene().camera.autoFrame = true;  // the new cage may reach beyond the model's view
    commitEdit("loaded the cage " + fs::path(path).filename().string());
    warnIfCageIntersects(fs::path(path).filename().string());
    rememberRecent(path);
  } catch (const std::exception& e) {
    reportError("could not load the cage " + path, e);
  }
}

bool Editor::saveTo(const std::string& path) {
  if (!sceneHasCage(doc_.scene())) {
    log_.error("nothing to save yet: the scene has no cage (build or load one first)");
    return false;
  }
  try {
    const std::string autosaveProblem = doc_.saveAs(path);
    rememberRecent(path);
    if (!autosaveProblem.empty()) log_.error(autosaveProblem);
    log_.info("saved " + path);
    return true;
  } catch (const std::exception& e) {
    reportError("could not save " + path, e);
    return false;
  }
}

void Editor::exportModel(const std::string& path) {
  try {
    // The first shown method's model.
    const Scene& scene = doc_.scene();
    MethodSlot& s = session_.slot(scene.view.front());
    std::vector<glm::dvec3> positions = s.model().positions.size() == scene.model.positions.size()
                                            ? s.model().positions
                                            : scene.model.positions;
    if (session_.usable(s, versions()) &&
        (s.deformation->evaluatedOnGpu() || s.evaluatedDeform != versions().deformed))
      // The shown positions live on the GPU, or are older than the cage: compute them now.
      positions = s.deformation->poseOnCpu(scene).positions;
    doc_.exportModel(path, positions);
    log_.info("exported the " + methodInfo(s.method).shortLabel + " deformed model to " + path);
  } catch (const std::exception& e) {
    reportError("could not export " + path, e);
  }
}

void Editor::exportCage(const std::string& path) {
  try {
    doc_.exportCage(path);
    log_.info("exported the deformed cage to " + path);
  } catch (const std::exception& e) {
    reportError("could not export the cage to " + path, e);
  }
}

void Editor::generateBoxCage(const std::array<int, 3>& n, double margin) {
  try {
    if (doc_.scene().dim != 3)
      throw InvalidInput("box cages are for 3D models (in 2D, click a polygon)");
    const Cage3 box = makeBoxCageAround(doc_.scene().model.positions, n, margin);
    cancelTransform();
    CageState state = doc_.captureCage();
    state.cage3.rest = state.cage3.deformed = box;
    state.cage3.exitFaces.clear();
    takeEditedCage(state);
    selection_.clear();
    doc_.scene().camera.autoFrame = true;
    commitEdit("generated a box cage of " + std::to_string(box.numVertices()) + " vertices and " +
               std::to_string(box.numFaces()) + " triangles");
  } catch (const std::exception& e) {
    reportError("could not generate a box cage", e);
  }
}

void Editor::autosaveIfDue() {
  try {
    switch (doc_.autosaveIfDue(options_.autosaveSeconds)) {
      case Document::Autosave::NotDue:
        break;
      case Document::Autosave::Written:
        log_.info("autosaved to " + recoveryScenePath());
        break;
      case Document::Autosave::Blocked:
        if (!autosaveBlockedNoted_)
          log_.warning(
              "not autosaving: an earlier autosave is waiting (File > Recover autosave or "
              "Discard autosave)");
        autosaveBlockedNoted_ = true;
        break;
    }
  } catch (const std::exception& e) {
    reportError("autosave failed", e);
  }
}

bool Editor::discardRecoveryFile() {
  try {
    doc_.discardAutosave();
  } catch (const std::exception& e) {
    // Still there: still offered (and still this session's when it wrote it).
    reportError("could not remove the autosave", e);
    return false;
  }
  return true;
}

void Editor::discardOwnRecovery() {
  const std::string problem = doc_.discardOwnAutosave();
  if (!problem.empty()) log_.error(problem);
}

void Editor::recoverFromAutosave() {
  if (!doc_.recovery()) return;
  const std::string savedAt = doc_.recovery()->savedAt;
  try {
    auto [scene, originalPath] = doc_.loadAutosave();
    setScene(std::move(scene), originalPath);
    doc_.adoptAutosave();
    log_.info("recovered the autosave from " + savedAt);
  } catch (const std::exception& e) {
    // The document, its unsaved state and the autosave stay as they were; the autosave is still
    // offered (and autosaving still waits), so that nothing writes over it.
    reportError("could not recover the autosave (it is kept: File > Discard autosave removes it)",
                e);
  }
}

void Editor::guardUnsaved(const std::string& what, std::function<void()> then) {
  if (!doc_.dirty()) {
    then();
    return;
  }
  prompt_ = Prompt::Unsaved;
  promptWhat_ = what;
  afterPrompt_ = std::move(then);
}

std::string Editor::windowTitle() const {
  return doc_.title();
}

void Editor::requestQuit() {
  guardUnsaved("quit", [this] {
    discardOwnRecovery();
    quit_ = true;
  });
}

std::string Editor::reportError(const std::string& what, const std::exception& e) {
  // "could not open X" with "X: reason": the path once ("could not open X: reason").
  std::string message = e.what();
  const std::size_t space = what.rfind(' ');
  const std::string subject = space == std::string::npos ? what : what.substr(space + 1);
  if (!subject.empty() && message.rfind(subject + ": ", 0) == 0)
    message = message.substr(subject.size() + 2);
  log_.error(what + ": " + message);
  return what + ": " + message;
}

void Editor::rememberRecent(const std::string& path) {
  try {
    std::error_code ec;
    const fs::path p = fs::absolute(path, ec);
    recent_.add(ec ? path : p.lexically_normal().string());
  } catch (const std::exception& e) {
    log_.warning(std::string("the recent-files list could not be saved: ") + e.what());
  }
}

// ---- events and the frame ---------------------------------------------------------------------

void Editor::handle(const InputEvent& e) {
  using T = InputEvent::Type;
  // Tab is the editor's (rest cage / deform) unless a text field is being typed into: given to
  // ImGui it would move the keyboard focus into the next field, where the shortcuts then type.
  const bool editorTab = (e.type == T::KeyDown || e.type == T::KeyUp) && e.key == Key::Tab &&
                         !ImGui::GetIO().WantTextInput;
  if (!editorTab) input_->apply(e);
  switch (e.type) {
    case T::Drop:
      if (!e.paths.empty()) openFiles(e.paths);
      return;
    case T::MouseMove:
      mouse_ = {e.x, e.y};
      if (drag_ != Drag::None || transform_ || !overUi(mouse_)) viewportMouseMove(mouse_);
      return;
    case T::MouseDown:
      if (transform_ || (!overUi(mouse_) && !ImGui::GetIO().WantCaptureMouse)) viewportMouseDown(e);
      return;
    case T::MouseUp:
      if (drag_ != Drag::None) viewportMouseUp(e);
      return;
    case T::Scroll:
      if (!overUi(mouse_)) viewportScroll(e);
      return;
    case T::KeyDown:
      if (modalOpen_ || prompt_ != Prompt::None || browser_.isOpen()) return;
      if (ImGui::GetIO().WantTextInput) return;  // typing into a field
      if (viewportKey(e, true)) return;
      if (shortcut(e)) return;
      viewportKey(e, false);
      return;
    case T::KeyUp:
      return;
    case T::Char:
      if (transform_ && e.codepoint < 128) {
        if (transform_->typeChar(char(e.codepoint))) updateTransform();
      }
      return;
  }
}

void Editor::frame(int width, int height) {
  const auto start = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(start - lastFrame_).count();
  lastFrame_ = start;
  if (!window_ || window_->width() != width || window_->height() != height) {
    window_ = std::make_unique<Framebuffer>(width, height);
    imguiRenderer_->forget();
  }

  // A finished generated cage, finished binds, new binds, autosave.
  pollCageGeneration();
  updateBinds(false);
  autosaveIfDue();

  // The UI.
  input_->beginFrame(width, height, dt);
  imguiRenderer_->newFrame();
  ImGui::NewFrame();
  // A menu, prompt or dialog drawn in this frame (one that closes now was still drawn).
  const bool popupAtStart =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  floatingRects_.clear();
  // The fixed panels have no borders: they end exactly where the view begins (imgui_renderer.h).
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  drawMenuBar();
  drawSidePanel();
  drawLogPanel();
  drawStatusBar();
  ImGui::PopStyleVar();
  drawDialogs();
  drawPrompts();
  drawStartupErrorBanner(drawRecoveryBanner());
  modalOpen_ = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);

  // The deformation for this frame.
  const auto deformStart = std::chrono::steady_clock::now();
  evaluate();
  const double deformMs = millisecondsSince(deformStart);

  // Layout of the view; the camera stays where it was framed.
  FrameInput in;
  in.scene = &doc_.scene();
  in.keepLegendPlace = true;  // turning distortion colours on or off moves no view
  const bool rest = mode_ == EditMode::Rest;
  if (rest) {
    std::swap(doc_.scene().deformedCage2, doc_.scene().restCage2);
    std::swap(doc_.scene().deformedCage3, doc_.scene().restCage3);
  }
  const bool distortion = !rest && wantsDistortion();
  in.gpuPositions = !rest && session_.fill(in, doc_.scene(), distortion);
  in.selectedVertices = selection_.indices();
  // The drawn cage's faces that intersect another (the rest cage while it is edited).
  if (showIntersections_ && doc_.scene().display.showCage && sceneHasCage(doc_.scene()))
    in.intersectingFaces = doc_.scene().dim == 2
                               ? intersections_.update(doc_.scene().deformedCage2)
                               : intersections_.update(doc_.scene().deformedCage3);
  const bool hadAutoFrame = doc_.scene().camera.autoFrame;
  const auto sceneStart = std::chrono::steady_clock::now();
  if (viewport_.width > 0 && viewport_.height > 0) {
    if (!view_ || view_->width() != viewport_.width || view_->height() != viewport_.height)
      view_ = std::make_unique<Framebuffer>(viewport_.width, viewport_.height);
    try {
      const FrameLayout layout = renderer_->frameLayout(in, viewport_.width, viewport_.height);
      views_ = layout.views;
      pickViews_.clear();
      for (auto& v : views_) {
        v.viewport.x += viewport_.x;
        v.viewport.y += viewport_.y;
        pickViews_.push_back({v.matrices, v.viewport});
      }
      if (hadAutoFrame && !views_.empty()) {
        doc_.scene().camera = views_[0].camera;
        doc_.scene().camera.autoFrame = false;
      }
      renderer_->render(in, *view_);
      // A picture larger than the GL texture limit is shown downscaled: say so once per picture.
      if (renderer_->textureWarning() != textureWarningShown_) {
        textureWarningShown_ = renderer_->textureWarning();
        if (!textureWarningShown_.empty()) log_.warning(textureWarningShown_);
      }
      if (options_.finishEachPart) waitForGl();
      drawFailed_ = false;
    } catch (const std::exception& e) {
      if (!drawFailed_) reportError("drawing the scene failed", e);
      drawFailed_ = true;
    }
  } else {
    views_.clear();
    pickViews_.clear();
  }
  if (rest) {
    std::swap(doc_.scene().deformedCage2, doc_.scene().restCage2);
    std::swap(doc_.scene().deformedCage3, doc_.scene().restCage3);
  }
  const double sceneMs = millisecondsSince(sceneStart);

  updateCursorValue();
  drawViewOverlays();
  ImGui::Render();
  // The panels' pixels stay from the last frame unless their drawing changed (imgui_renderer.h);
  // the view is blitted fresh every frame.
  ImDrawData* ui = ImGui::GetDrawData();
  const bool full = imguiRenderer_->fullRedrawNeeded(ui, width, height);
  if (full) {
    const glm::vec3 bg = palette::kBackgroundBottom;
    window_->clear(bg.x, bg.y, bg.z, 1.0f);
  }
  if (view_ && viewport_.width > 0)
    view_->blitTo(window_->handle(), viewport_.x, viewport_.y, height);
  const ImGuiRenderer::Rect live{float(viewport_.x), float(viewport_.y), float(viewport_.width),
                                 float(viewport_.height)};
  imguiRenderer_->render(ui, window_->handle(), width, height, full, live);
  if (options_.finishEachPart) waitForGl();
  startDeferredBinds();
  if (!pendingScreenshot_.empty() && !popupAtStart && !modalOpen_ && !browser_.isOpen() &&
      prompt_ == Prompt::None)
    writePendingScreenshot();
  last_.total = millisecondsSince(start);
  last_.deform = deformMs;
  last_.scene = sceneMs;
  last_.ui = last_.total - deformMs - sceneMs;
  if (options_.recordFrames) allFrames_.push_back(last_);
  frameHistory_.push_back(last_.total);
  if (frameHistory_.size() > 120) frameHistory_.erase(frameHistory_.begin());
}

void Editor::saveScreenshot(const std::string& path) const {
  if (!window_) throw InvalidInput("no frame has been drawn yet");
  createParentFolder(path);
  writePngFile(path, window_->read());
}

void Editor::writePendingScreenshot() {
  const std::string path = std::move(pendingScreenshot_);
  pendingScreenshot_.clear();
  try {
    saveScreenshot(path);
    log_.info("saved a screenshot to " + path);
  } catch (const std::exception& e) {
    reportError("could not save the screenshot " + path, e);
  }
}

}  // namespace gc
