// Explicit instantiation point of the edit history (keeps the ui target a real library).
#include "ui/edit_history.h"

#include "core/geometry/cage.h"

namespace gc {
template class EditHistory<Cage2>;
template class EditHistory<Cage3>;
}  // namespace gc
