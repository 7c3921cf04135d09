// Temporary output files beside their targets: unique names, removal on SIGINT/SIGTERM, and a
// sweep of the stale ones that a killed process left behind.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gc {

/// Splits `path` into its folder ("." when none, "/" for the root) and its last component.
void splitPath(const std::string& path, std::string& folder, std::string& base);

/// Creates a new temporary file `.BASE.tmpPID-N-T` in the folder of `path` (O_EXCL, mode 0666
/// less the umask) and returns its descriptor; sets `tmpPath`. Until forgetTemporary() or
/// removeTemporary(), it is removed if the process gets SIGINT, SIGTERM, SIGHUP or SIGPIPE (the
/// handler is put in place when a temporary is made, unless the signal is ignored; it then restores
/// the previous disposition and raises the signal again). Before the first temporary of a folder
/// is made, that folder's stale temporaries are swept (see sweepStaleTemporaries). Throws IoError
/// "path: cannot write: reason" when none can be created.
int createTemporaryBeside(const std::string& path, std::string& tmpPath);

/// Stops tracking `tmpPath` (after it was renamed over its target).
void forgetTemporary(const std::string& tmpPath);

/// Removes the file `tmpPath` and stops tracking it.
void removeTemporary(const std::string& tmpPath);

/// The process id in a temporary's name (`.NAME.tmpPID-...`), 0 when `name` is not one.
long temporaryOwner(std::string_view name);

/// Removes the temporaries (`.NAME.tmpPID-...`, regular files) in `folder` whose process no longer
/// runs (kill(PID, 0) fails with ESRCH), e.g. after a kill -9. Returns how many were removed;
/// errors (an unreadable folder) are ignored.
std::size_t sweepStaleTemporaries(const std::string& folder);

/// How many temporaries are tracked now (for tests).
std::size_t liveTemporaryCount();

}  // namespace gc
