#pragma once
// What the panel calls a model: the file's (or folder's) own name, the full path
// kept for a tooltip, and a failed model's message without the path said twice.
#include <string>

#include "app/viewer/model_slots.hpp"

namespace skinlab::viewer {

// "cat" and "cylinder" as they are; a path by its last part: "/a/b/BCN_Epileptic.X"
// is "BCN_Epileptic.X", "../shared/tp-cat/" is "tp-cat".
std::string model_display_name(const std::string& model);

// Whether the slot's error already names the model (the loader's messages start
// with the file's path): then it is shown alone, else after "LABEL: ".
bool error_names_model(const ModelSlot& slot);
// The slot's error as one line that names the model once.
std::string slot_error_line(const ModelSlot& slot);

}  // namespace skinlab::viewer
