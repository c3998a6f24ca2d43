// The parent's side of the isolated import (core/io/model_wire.hpp): whatever the
// child's pipe brings, deserialize_model answers with a model that passes
// validate(Model) or with a reason, never a crash or an allocation beyond the bytes.
#include <optional>

#include "core/io/model_wire.hpp"
#include "core/model/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  skinlab::Model model;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (skinlab::deserialize_model(bytes, model)) return 0;  // refused, with a reason
  // Accepted: a valid model, which travels again unchanged.
  if (skinlab::validate(model)) __builtin_trap();
  skinlab::Model again;
  if (skinlab::deserialize_model(skinlab::serialize_model(model), again)) __builtin_trap();
  if (skinlab::serialize_model(again) != skinlab::serialize_model(model)) __builtin_trap();
  return 0;
}
