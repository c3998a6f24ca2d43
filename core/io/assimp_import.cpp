#include "core/io/assimp_import.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string_view>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/io/importer_process.hpp"
#include "core/io/load_control.hpp"
#include "core/io/model_wire.hpp"

namespace skinlab {

namespace {

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Formats that hold meshes (or heights) and never bones: named in their refusal.
const char* format_without_skeleton(const std::string& ext) {
  static const std::pair<const char*, const char*> kFormats[] = {
      {".off", "OFF"}, {".ply", "PLY"},    {".stl", "STL"},   {".nff", "NFF"},      {".enff", "NFF"},
      {".raw", "RAW"}, {".ac", "AC3D"},    {".acc", "AC3D"},  {".ac3d", "AC3D"},    {".dxf", "DXF"},
      {".ifc", "IFC"}, {".ifczip", "IFC"}, {".3mf", "3MF"},   {".amf", "AMF"},      {".xgl", "XGL"},
      {".zgl", "XGL"}, {".stp", "STEP"},   {".step", "STEP"}, {".ter", "Terragen"}, {".hmp", "HMP"}};
  for (const auto& [e, name] : kFormats)
    if (ext == e) return name;
  return nullptr;
}

// The formats handed to assimp: those that carry skinned meshes (each has a sample
// in Debian's assimp models). Anything else is refused before assimp reads it.
constexpr const char* kSkinnedFormats[] = {".gltf",    ".glb", ".fbx",  ".dae", ".x",
                                           ".md5mesh", ".smd", ".ms3d", ".b3d", ".iqm"};
bool skinned_format(const std::string& ext) {
  for (const char* e : kSkinnedFormats)
    if (ext == e) return true;
  return false;
}
constexpr const char* kFormatList =
    "glTF (.gltf, .glb), FBX, Collada (.dae), DirectX .x, .md5mesh, .smd, .ms3d, .b3d, .iqm";

}  // namespace

namespace {

std::string memory_limit_text() {
  const long mb = import_memory_limit_mb();
  return mb % 1024 == 0 ? std::to_string(mb / 1024) + " GB" : std::to_string(mb) + " MB";
}

// The allow-list, before a child is started.
void check_importable(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such file");
  const std::string ext = lowercase_extension(path);
  if (const char* format = format_without_skeleton(ext))
    throw Error(path + ": the " + format + " format holds no skeleton (a skinned model needs bones: " + kFormatList +
                ")");
  if (!skinned_format(ext)) throw Error(path + ": not a format Skinlab imports (" + kFormatList + ")");
}

struct ChildReply {
  std::string bytes;            // the progress frames, then the reply
  std::size_t reply_start = 0;  // past the progress frames read so far
  bool in_reply = false;        // a byte that is no progress frame has come
  bool timed_out = false;
  bool cancelled = false;  // by this thread's LoadControl (load_control.hpp)
  int status = 0;          // waitpid's
};

// The child's progress frames at the head of what it sent so far, to this
// thread's load control: assimp's read is the first 60% of a model's load.
void take_progress(ChildReply& r) {
  while (!r.in_reply && r.bytes.size() >= r.reply_start + 2 && r.bytes[r.reply_start] == 'P') {
    report_load_progress(6 * static_cast<unsigned char>(r.bytes[r.reply_start + 1]));
    r.reply_start += 2;
  }
  if (r.bytes.size() > r.reply_start && r.bytes[r.reply_start] != 'P') r.in_reply = true;
}

// Reads the child's pipe to EOF (the child exiting or dying closes its end), with a
// wall-clock bound for a child that stops without using CPU; then reaps it.
ChildReply await_child(pid_t pid, int fd) {
  ChildReply r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2 * import_cpu_limit_s() + 5);
  char buffer[1 << 16];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || load_cancelled()) {
      (left.count() <= 0 ? r.timed_out : r.cancelled) = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fd, POLLIN, 0};
    // A load someone may cancel looks at its control ten times a second.
    const long long wait_ms = this_thread_load_control() ? 100 : 1000;
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), wait_ms)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    r.bytes.append(buffer, static_cast<std::size_t>(n));
    take_progress(r);
  }
  close(fd);
  r.bytes.erase(0, r.reply_start);
  while (waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  return r;
}

// The child's fate as one line, or its model.
Model model_from_reply(const std::string& path, const ChildReply& r) {
  const std::string gave_up = path + ": the importer gave up after " + std::to_string(import_cpu_limit_s()) + " s";
  if (r.cancelled) throw Error(path + ": loading cancelled");
  if (r.timed_out) throw Error(gave_up);
  if (WIFSIGNALED(r.status)) {
    const int sig = WTERMSIG(r.status);
    if (sig == SIGXCPU || sig == SIGKILL) throw Error(gave_up);
    throw Error(path + ": the importer crashed (signal " + std::to_string(sig) + "); the file is probably malformed");
  }
  if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == kImportExitMemory)
    throw Error(path + ": the importer went past its " + memory_limit_text() + " memory limit");
  if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0 || r.bytes.empty())
    throw Error(path + ": the importer stopped without an answer (exit status " +
                std::to_string(WIFEXITED(r.status) ? WEXITSTATUS(r.status) : -1) + ")");
  if (r.bytes[0] == 'E') {  // the child's own Error, already naming the file: kept to one line
    std::string message = r.bytes.substr(1);
    for (char& c : message)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    throw Error(message);
  }
  Model model;
  if (r.bytes[0] != 'M') throw Error(path + ": the importer's reply is malformed (not a model)");
  if (auto error = deserialize_model(std::string_view(r.bytes).substr(1), model))
    throw Error(path + ": the importer's reply is malformed (" + *error + ")");
  return model;
}

}  // namespace

Model import_with_assimp(const std::string& path) {
  check_importable(path);
  int fd = -1;
  const pid_t pid = start_importer(path, fd);
  return model_from_reply(path, await_child(pid, fd));
}

const char* imported_format_list() { return kFormatList; }
std::span<const char* const> imported_extensions() { return kSkinnedFormats; }

}  // namespace skinlab
