#pragma once
// A Model as bytes, for the imported model that the isolated importer's child
// process (assimp_import.cpp) sends its parent over a pipe. Both ends are the same
// binary on the same machine: numbers are in native byte order. The bytes start with
// a tag and a version; every count is checked against the bytes left before anything
// is allocated, every number must be finite, and the result must pass
// validate(Model): bytes cut short, garbage or a reply from another version give an
// error, never a crash or an allocation larger than the bytes received.
#include <optional>
#include <string>
#include <string_view>

#include "core/model/model.hpp"

namespace skinlab {

std::string serialize_model(const Model& model);

// Fills `out` and returns nothing, or returns why the bytes are not a model
// (`out` is then unspecified).
std::optional<std::string> deserialize_model(std::string_view bytes, Model& out);

}  // namespace skinlab
