// The editor's modal file browser (Dear ImGui): folder listing, typed-path rules and the window.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gc {

/// A file type choice in the browser, e.g. {"Models (*.obj *.gltf *.glb)", {".obj", ".gltf",
/// ".glb"}}; no extensions = all files. The leading '.' of an extension may be left out.
struct FileFilter {
  std::string label;
  std::vector<std::string> extensions;
};

/// A folder's entries as the browser shows them: sub-folders then files matching the filter
/// (extension compared case-insensitively), each sorted case-insensitively, names starting with
/// '.' left out; `error` says why a folder could not be read (entries empty then).
struct FolderListing {
  std::vector<std::string> folders, files;
  std::string error;
};

/// Lists `folder` (names only, no paths) for the browser; never throws, a failure fills `error`.
/// Symbolic links count as what they point to; broken links and special files are left out.
FolderListing listFolder(const std::string& folder, const FileFilter& filter);

/// Whether the file name `name` ends with one of the filter's extensions (case-insensitively);
/// true for every name when the filter has no extensions.
bool matchesFilter(const std::string& name, const FileFilter& filter);

/// What a typed path means from `folder`: relative paths resolve against it, "~" expands to $HOME,
/// the result is lexically normalised and absolute (no trailing '/' except for the root).
/// Leading and trailing spaces of `typed` are ignored; an empty `typed` means `folder` itself; a
/// relative `folder` is taken from the current working folder. Throws InvalidInput for "~" when
/// $HOME is not set.
std::string resolveTypedPath(const std::string& folder, const std::string& typed);

/// For saving: `path` with the filter's first extension appended when it has none of them
/// ("model." becomes "model.obj", not "model..obj"); `path` unchanged for a filter with no
/// extensions. Throws InvalidInput for an empty path or one ending in '/' (no file name).
std::string withDefaultExtension(const std::string& path, const FileFilter& filter);

enum class FileBrowserMode { Open, Save };

/// A modal file browser window: folders to click through, an Up button, a filter combo, the
/// entries, a typed path field, OK and Cancel. Needs a current ImGui context with io.KeyMap set
/// (Enter and Escape are read through it).
class FileBrowser {
 public:
  /// Opens it (the next draw() shows it, the path field focused with `defaultName` in it).
  /// `filters` may be empty (all files); a `startFolder` that is empty or cannot be read falls
  /// back to its nearest readable parent, then to the current working folder.
  void open(const std::string& title, FileBrowserMode mode, std::vector<FileFilter> filters,
            const std::string& startFolder, const std::string& defaultName = "");
  bool isOpen() const;
  /// Closes it without a result (the ImGui popup goes away on the next draw()).
  void close();
  /// Draws it when open (call between ImGui::NewFrame and ImGui::Render); returns the chosen
  /// absolute path once, when the user confirms. Rules: Enter in the path field or OK confirms the
  /// typed path (a typed folder is entered instead of confirming); a click on a folder enters it,
  /// on a file puts its name in the field, a double-click on a file confirms; Escape or Cancel
  /// closes. Open: a missing file shows an error line in the window and does not confirm. Save: a
  /// missing extension gets the filter's first; an existing file asks "Replace NAME?" (Yes / No,
  /// Enter = Yes, Escape = No) before confirming.
  std::optional<std::string> draw();
  /// The folder shown, absolute and normalised.
  const std::string& folder() const;

  /// The text in the path field.
  const std::string& typedPath() const { return typed_; }
  /// The error line shown in the window in red ("" when none): the last failed action, else why
  /// folder() could not be read.
  const std::string& errorLine() const;
  /// Whether the "Replace NAME?" question is showing; `replacePath()` is the file it asks about.
  bool askingReplace() const { return !replacePath_.empty(); }
  const std::string& replacePath() const { return replacePath_; }
  /// The entries of folder() as listed for the current filter.
  const FolderListing& listing() const { return listing_; }
  /// Screen position (pixels, ImGui display coordinates) of the middle of the row of the entry
  /// `name` (a folder or file name from listing()) in the last draw(), if that row was visible;
  /// for input scripts and tests that click entries.
  std::optional<std::pair<float, float>> entryPosition(const std::string& name) const;

 private:
  struct EntryRow {
    std::string name;
    float x, y;
  };

  void enterFolder(const std::string& path);
  void relist();
  const FileFilter& currentFilter() const;
  /// Applies the confirm rules to typed_; returns the path when it is chosen now.
  std::optional<std::string> confirmTyped();
  std::optional<std::string> drawReplaceQuestion();

  bool open_ = false;
  bool popupShown_ = false;     // the ImGui popup was begun and not closed yet
  bool focusField_ = false;     // put keyboard focus in the path field on the next draw
  bool placeWindow_ = false;    // size and centre the window on the next draw
  bool scrollToTop_ = false;    // scroll the entries to the top on the next draw
  bool openReplace_ = false;    // open the replace question on the next chance
  int replaceAskedFrame_ = -1;  // ImGui frame the replace question was asked on
  int openedFrame_ = -1;        // first ImGui frame drawn after open()
  int session_ = 0;             // counts open() calls; fresh widget ids (and state) each time
  std::string title_;
  FileBrowserMode mode_ = FileBrowserMode::Open;
  std::vector<FileFilter> filters_;
  std::size_t filterIndex_ = 0;
  std::string folder_;
  FolderListing listing_;
  std::string typed_;
  std::string selected_;  // the file last clicked in the list
  std::string error_;
  std::string replacePath_;
  std::vector<EntryRow> rows_;
};

}  // namespace gc
