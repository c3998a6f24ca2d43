#include "lab/host/lab_functions.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::lab_host {

const LabFunctions& reference_functions() {
  static const LabFunctions table = [] {
    LabFunctions t;
#define SKINLAB_LAB_REFERENCE(name, question) t.name = &lab_reference::name;
    SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_REFERENCE)
#undef SKINLAB_LAB_REFERENCE
    return t;
  }();
  return table;
}

}  // namespace skinlab::lab_host
