#include "lab/host/lab_library.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <dlfcn.h>
#include <unistd.h>

#include "lab/host/inner_calls.hpp"

namespace fs = std::filesystem;

namespace skinlab::lab_host {

LabLibrary::LabLibrary(const BuiltLab& built) {
  const LabSymbols& symbols = lab_symbols();
  // A copy of its own for each load: dlopen of a path already loaded returns the
  // old code, and the copy outlives a rebuild of liblab.so.
  static std::atomic<int> loads{0};
  const fs::path copy =
      fs::path(built.build_dir) / ("liblab.loaded-" + std::to_string(getpid()) + "-" + std::to_string(loads++) + ".so");
  {
    const BuildFolderLock lock(built.build_dir, false);
    std::error_code ec;
    fs::copy_file(built.library, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) throw Error(built.library + ": cannot load the lab library: " + ec.message());
  }
  // RTLD_LOCAL: its lab:: calls resolve to this program's first (inner_calls.hpp).
  handle_ = dlopen(copy.c_str(), RTLD_NOW | RTLD_LOCAL);
  std::error_code ec;
  fs::remove(copy, ec);  // mapped already, or never to be
  if (!handle_) {
    const char* why = dlerror();
    throw Error(built.library + ": cannot load the lab library: " + (why ? why : "unknown reason"));
  }
#define SKINLAB_LAB_FIND(name, question) \
  functions_.name = reinterpret_cast<decltype(functions_.name)>(dlsym(handle_, symbols.name));
  SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_FIND)
#undef SKINLAB_LAB_FIND
  read_lab_shader(built.shader, functions_);
}

LabLibrary::~LabLibrary() {
  if (handle_) dlclose(handle_);
}

LabLibrary::LabLibrary(LabLibrary&& other) noexcept : handle_(other.handle_), functions_(std::move(other.functions_)) {
  other.handle_ = nullptr;
}

LabLibrary& LabLibrary::operator=(LabLibrary&& other) noexcept {
  if (this != &other) {
    if (handle_) dlclose(handle_);
    handle_ = other.handle_;
    functions_ = std::move(other.functions_);
    other.handle_ = nullptr;
  }
  return *this;
}

void read_lab_shader(const std::string& path, LabFunctions& functions) {
  functions.skinning_vert.clear();
  functions.skinning_vert_path.clear();
  if (path.empty()) return;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the vertex shader");
  std::ostringstream text;
  text << in.rdbuf();
  functions.skinning_vert = text.str();
  functions.skinning_vert_path = path;
}

}  // namespace skinlab::lab_host
