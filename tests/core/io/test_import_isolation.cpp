// The isolated import (core/io/assimp_import.hpp): the child's model equals the
// in-process import, and each way a child can fail (SKINLAB_TEST_IMPORTER, test only)
// becomes one line naming the file.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/io/assimp_import.hpp"
#include "core/io/model_wire.hpp"

using namespace skinlab;

namespace {

std::string model_path(const std::string& rel) {
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  return std::string(env && *env ? env : "/usr/share/assimp/models") + "/" + rel;
}

struct Env {
  std::vector<std::string> names;
  void set(const char* name, const char* value) {
    setenv(name, value, 1);
    names.push_back(name);
  }
  ~Env() {
    for (const std::string& n : names) unsetenv(n.c_str());
  }
};

std::string failure(const std::string& path) {
  try {
    import_with_assimp(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the child's model equals the in-process import", "[assimp][isolation]") {
  for (const char* rel : {"X/BCN_Epileptic.X", "FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx", "X/anim_test.x",
                          "glTF2/simple_skin/simple_skin.gltf"}) {
    INFO(rel);
    CHECK(serialize_model(import_with_assimp(model_path(rel))) ==
          serialize_model(import_with_assimp_in_process(model_path(rel))));
  }
}

TEST_CASE("a child that dies or hits a limit becomes one line", "[assimp][isolation]") {
  const std::string path = model_path("glTF2/simple_skin/simple_skin.gltf");
  struct Case {
    const char* mode;
    std::string want;
  };
  const Case cases[] = {
      {"segv", path + ": the importer crashed (signal 11); the file is probably malformed"},
      {"abort", path + ": the importer crashed (signal 6); the file is probably malformed"},
      {"allocate", path + ": the importer went past its 256 MB memory limit"},
      {"spin", path + ": the importer gave up after 1 s"},
      {"garbage", path + ": the importer's reply is malformed (not a model)"},
  };
  for (const Case& c : cases) {
    INFO(c.mode);
    Env env;
    env.set("SKINLAB_TEST_IMPORTER", c.mode);
    env.set("SKINLAB_IMPORT_MEMORY_MB", "256");
    // Only "spin" needs the 1 s CPU limit: under ASan on a loaded machine, "allocate"
    // can spend more than 1 s of CPU before it reaches the memory limit.
    if (std::string_view(c.mode) == "spin") env.set("SKINLAB_IMPORT_CPU_SECONDS", "1");
    const auto start = std::chrono::steady_clock::now();
    CHECK(failure(path) == c.want);
    // Within seconds, as a hang would not be (30: a loaded machine under ASan took up
    // to 8.6 s in test_hostile_imports.py's same cases).
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(30));
  }
  CHECK(failure(path) == "no error");  // the environment restored
}

TEST_CASE("formats outside the allow-list are refused before assimp reads them", "[assimp][isolation]") {
  CHECK(failure(model_path("PLY/cube.ply")).find("the PLY format holds no skeleton") != std::string::npos);
  CHECK(failure(model_path("3DS/CameraRollAnim.3ds")).find("not a format Skinlab imports") != std::string::npos);
}

TEST_CASE("a child blocked without CPU is killed by the parent's wall-clock deadline", "[assimp][isolation]") {
  const std::string path = model_path("glTF2/simple_skin/simple_skin.gltf");
  Env env;
  env.set("SKINLAB_TEST_IMPORTER", "sleep");  // pause() for ever: the CPU limit never comes
  env.set("SKINLAB_IMPORT_CPU_SECONDS", "1");
  const auto start = std::chrono::steady_clock::now();
  CHECK(failure(path) == path + ": the importer gave up after 1 s");
  // The deadline is 2 x 1 + 5 s of wall-clock time: only it can have ended the child.
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::seconds(7));
}

TEST_CASE("the importer starts as a fresh program with stdio alone, its reply on the pipe", "[assimp][isolation]") {
  const std::string path = model_path("glTF2/simple_skin/simple_skin.gltf");
  // A descriptor left open across exec by this process (no O_CLOEXEC): not the child's.
  const int leaked = ::open("/dev/null", O_RDONLY);
  REQUIRE(leaked >= 0);
  Env env;
  env.set("SKINLAB_TEST_IMPORTER", "fds");
  CHECK(failure(path) == "open files: 0 /dev/null, 1 /dev/null, 2, 3 pipe");
  ::close(leaked);
}

TEST_CASE("a missing importer program is one line naming the file", "[assimp][isolation]") {
  const std::string path = model_path("glTF2/simple_skin/simple_skin.gltf");
  Env env;
  env.set("SKINLAB_IMPORTER", "/nonexistent/skinlab-import");
  CHECK(failure(path) == path + ": cannot start the importer: /nonexistent/skinlab-import: No such file or directory");
}
