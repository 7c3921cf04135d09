// Atomic file writing (one-output transactions), and whole-file reading.
#include "core/io/atomic_file.h"

#include <sys/mman.h>

#include <cstdint>

#include "core/io/bounded_read.h"
#include "core/util/errors.h"
#include "core/io/output_files.h"

namespace gc {

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& writer) {
  OutputFiles outputs;
  writer(outputs.openFile(path));
  outputs.commit();
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string readFileBytes(const std::string& path) { return readCheckedFile(path, ReadChecks{}); }

void adviseHugePages(const void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kPage = 4096;
  if (bytes < (std::size_t{2} << 20)) return;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (e > b) (void)::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace gc
