// The message of the InvalidInput a call throws, for tests that check error texts.
#pragma once

#include <string>

#include "core/util/errors.h"

namespace gc::test {

/// What f throws as InvalidInput; "<another exception>" or "<no exception>" otherwise.
template <class F>
std::string invalidInputMessage(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  } catch (...) {
    return "<another exception>";
  }
  return "<no exception>";
}

}  // namespace gc::test
