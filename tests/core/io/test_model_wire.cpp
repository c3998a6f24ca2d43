// The importer child's reply (core/io/model_wire.hpp): a model survives the round
// trip byte for byte, and bytes cut short, flipped or made up give an error, never
// a crash or an allocation beyond the bytes received.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/io/assimp_import.hpp"
#include "core/io/model_wire.hpp"

using namespace skinlab;

namespace {

std::string models_dir() {
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  return env && *env ? env : "/usr/share/assimp/models";
}

Model sample() { return import_with_assimp_in_process(models_dir() + "/glTF2/simple_skin/simple_skin.gltf"); }

}  // namespace

TEST_CASE("a model survives the wire byte for byte", "[model_wire]") {
  const Model m = sample();
  const std::string bytes = serialize_model(m);
  Model back;
  const auto error = deserialize_model(bytes, back);
  REQUIRE_FALSE(error);
  CHECK(serialize_model(back) == bytes);
  CHECK(back.name == m.name);
  CHECK(back.mesh.positions == m.mesh.positions);
  CHECK(back.clips.size() == m.clips.size());
}

TEST_CASE("a reply cut short anywhere is an error", "[model_wire]") {
  const std::string bytes = serialize_model(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    Model out;
    const auto error = deserialize_model(std::string_view(bytes).substr(0, n), out);
    if (!error) FAIL("no error for the first " << n << " of " << bytes.size() << " bytes");
  }
  Model out;
  CHECK(deserialize_model(bytes + "x", out));  // bytes past the end
}

TEST_CASE("garbage and corrupted replies give an error, never a crash", "[model_wire]") {
  const std::string bytes = serialize_model(sample());
  Model out;
  CHECK(deserialize_model("", out));
  CHECK(deserialize_model("SKLW garbage", out));
  CHECK(*deserialize_model(std::string(4096, '\xff'), out) == "the reply is not a model");
  std::string other = bytes;
  other[4] = 9;  // another version
  CHECK(deserialize_model(other, out)->find("version") != std::string::npos);
  // Every byte flipped in turn: either still a valid model, or an error.
  std::size_t errors = 0;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0xa5);
    Model m;
    if (deserialize_model(bad, m)) ++errors;
  }
  CHECK(errors > 0);
  // A huge count right after the header: refused before allocating.
  std::string huge = bytes.substr(0, 8);
  const std::uint64_t n = std::uint64_t{1} << 62;
  huge.append(reinterpret_cast<const char*>(&n), sizeof n);
  huge.append(64, '\0');
  const auto error = deserialize_model(huge, out);
  REQUIRE(error);
  CHECK(error->find("announced") != std::string::npos);
}

TEST_CASE("non-finite numbers and bad indices are refused", "[model_wire]") {
  Model m = sample();
  REQUIRE(!m.mesh.positions.empty());
  Model out;
  Model nan = m;
  nan.mesh.positions[0].x = std::nanf("");
  CHECK(deserialize_model(serialize_model(nan), out)->find("not finite") != std::string::npos);
  Model index = m;
  index.mesh.indices[0] = static_cast<std::uint32_t>(m.mesh.positions.size());
  CHECK(deserialize_model(serialize_model(index), out)->find("refers to vertex") != std::string::npos);
}
