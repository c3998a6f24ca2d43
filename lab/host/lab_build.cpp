#include "lab/host/lab_build.hpp"

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/io/program_files.hpp"

#ifndef SKINLAB_CMAKE
#error "SKINLAB_CMAKE: the cmake program, given by lab/CMakeLists.txt"
#endif

namespace fs = std::filesystem;

namespace skinlab::lab_host {

namespace {

// FNV-1a, 32 bits: a short, stable name for a folder's path.
std::string path_hash(const std::string& text) {
  std::uint32_t h = 2166136261u;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619u;
  }
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", h);
  return buf;
}

// Runs argv with stdout and stderr on one pipe, each line to on_output; the
// whole output in `output`. Returns the exit status (-1 when it could not start).
int run_tool(const std::vector<std::string>& args, std::string& output,
             const std::function<void(std::string_view)>& on_output) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    output += std::string("cannot start ") + args[0] + ": " + std::strerror(errno) + "\n";
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (err != 0) {
    close(fds[0]);
    output += std::string("cannot start ") + args[0] + ": " + std::strerror(err) + "\n";
    return -1;
  }
  std::string line;
  char chunk[4096];
  for (;;) {
    const ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(chunk, static_cast<std::size_t>(n));
    for (ssize_t i = 0; i < n; ++i) {
      if (chunk[i] != '\n') {
        line += chunk[i];
        continue;
      }
      if (on_output) on_output(line);
      line.clear();
    }
  }
  if (!line.empty() && on_output) on_output(line);
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string relative_to_cwd(const std::string& path) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec) return path;
  const std::string prefix = cwd.string() + "/";
  return path.compare(0, prefix.size(), prefix) == 0 ? path.substr(prefix.size()) : path;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

LabBuildSettings default_lab_build_settings() {
  LabBuildSettings s;
  // Found as the programs find their files (core/io/program_files.hpp), so that an
  // installed grade reads no source tree; the build tree's link resolved, so that its
  // path (which names the configured build folders) is the source's own.
  std::error_code ec;
  const fs::path project = fs::path(program_file(data_directory())) / "lab" / "library";
  const fs::path resolved = fs::weakly_canonical(project, ec);
  s.lab_project = (ec ? project : resolved).string();
  if (const char* project = std::getenv("SKINLAB_LAB_PROJECT"); project && *project) s.lab_project = project;
  s.build_root = program_cache_file("lab");
  if (const char* root = std::getenv("SKINLAB_LAB_BUILD_ROOT"); root && *root) s.build_root = root;
  s.cmake = SKINLAB_CMAKE;
  s.cxx_compiler = SKINLAB_LAB_CXX_COMPILER;
  s.launcher = SKINLAB_LAB_CXX_LAUNCHER;
  s.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return s;
}

std::string default_lab_dir() {
  return (fs::path(default_lab_build_settings().lab_project).parent_path() / "student").string();
}

namespace {

// The folder's absolute path, the same however it was written ("lab/", "./lab", a link).
fs::path absolute_folder(const std::string& dir) {
  std::error_code ec;
  fs::path absolute = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) absolute = fs::absolute(dir);
  absolute = absolute.lexically_normal();
  if (!absolute.has_filename() && absolute.has_parent_path()) absolute = absolute.parent_path();
  return absolute;
}

}  // namespace

std::string lab_build_dir(const std::string& dir, const LabBuildSettings& settings) {
  const fs::path absolute = absolute_folder(dir);
  std::string name = absolute.filename().string();
  if (name.empty()) name = "lab";
  return (fs::path(settings.build_root) / (name + "-" + path_hash(absolute.string()))).string();
}

BuildFolderLock::BuildFolderLock(const std::string& build_dir, bool exclusive) {
  const std::string path = build_dir + ".lock";
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path + ": cannot lock the lab's build folder: " + std::strerror(errno));
  while (flock(fd_, exclusive ? LOCK_EX : LOCK_SH) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    close(fd_);
    throw Error(path + ": cannot lock the lab's build folder: " + std::strerror(err));
  }
}

BuildFolderLock::~BuildFolderLock() {
  if (fd_ >= 0) close(fd_);  // closing releases the lock
}

std::string first_build_error(std::string_view output) {
  static const std::regex compiler(R"(^(.+?):(\d+):(\d+): (?:fatal )?error: (.*)$)");
  static const std::regex linker(R"(^(.+?):(\d+): ((?:undefined reference to|multiple definition of) .*)$)");
  std::istringstream lines{std::string(output)};
  std::string line, cmake_error, any_error;
  std::smatch m;
  bool after_cmake_error = false;
  while (std::getline(lines, line)) {
    if (std::regex_match(line, m, compiler))
      return relative_to_cwd(m[1]) + ":" + m[2].str() + ":" + m[3].str() + ": error: " + m[4].str();
    if (std::regex_match(line, m, linker)) return relative_to_cwd(m[1]) + ":" + m[2].str() + ": error: " + m[3].str();
    if (after_cmake_error && cmake_error.find('\n') == std::string::npos &&
        line.find_first_not_of(' ') != std::string::npos) {
      cmake_error += ": " + line.substr(line.find_first_not_of(' '));
      after_cmake_error = false;
    }
    if (cmake_error.empty() && line.rfind("CMake Error", 0) == 0) {
      cmake_error = line;
      after_cmake_error = true;
    }
    if (any_error.empty() &&
        (line.find("error:") != std::string::npos || line.find("undefined reference to") != std::string::npos))
      any_error = line;
  }
  return !cmake_error.empty() ? cmake_error : any_error;
}

BuiltLab build_lab(const std::string& dir, const LabBuildSettings& settings,
                   const std::function<void(std::string_view)>& on_output) {
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": no such lab folder");
  bool has_source = false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    has_source = has_source || e.path().extension() == ".cpp";
  if (!has_source)
    throw Error(dir +
                ": no .cpp file: a lab folder holds cylinder.cpp, skeleton.cpp, interpolation.cpp, skinning.cpp "
                "(copy lab/student)");

  BuiltLab built;
  built.dir = absolute_folder(dir).string();
  built.build_dir = lab_build_dir(dir, settings);
  built.library = (fs::path(built.build_dir) / "liblab.so").string();
  const fs::path shader = fs::path(built.dir) / "skinning.vert";
  built.shader = fs::exists(shader, ec) ? shader.string() : std::string();

  const BuildFolderLock lock(built.build_dir, true);
  std::string output;
  const fs::path log_path = fs::path(built.build_dir) / "build.log";
  auto fail = [&](const std::string& fallback) {
    std::ofstream(log_path, std::ios::binary) << output;
    std::string first = first_build_error(output);
    throw LabBuildError(first.empty() ? fallback : first, output, log_path.string());
  };

  // Configured once; again when this build's settings changed (a stamp of the command).
  std::vector<std::string> configure = {settings.cmake,
                                        "-S",
                                        settings.lab_project,
                                        "-B",
                                        built.build_dir,
                                        "-DLAB_DIR=" + built.dir,
                                        "-DCMAKE_BUILD_TYPE=Debug"};
  if (!settings.cxx_compiler.empty()) configure.push_back("-DCMAKE_CXX_COMPILER=" + settings.cxx_compiler);
  if (!settings.launcher.empty()) configure.push_back("-DCMAKE_CXX_COMPILER_LAUNCHER=" + settings.launcher);
  std::string stamp;
  for (const std::string& a : configure) stamp += a + "\n";
  const fs::path stamp_path = fs::path(built.build_dir) / "skinlab-configure.txt";
  const bool cached = fs::exists(fs::path(built.build_dir) / "CMakeCache.txt", ec);
  if (!cached || read_text(stamp_path) != stamp) {
    fs::create_directories(built.build_dir, ec);
    std::vector<std::string> command = configure;
    if (cached) command.push_back("--fresh");
    if (run_tool(command, output, on_output) != 0) fail(dir + ": the lab's CMake project does not configure");
    std::ofstream(stamp_path, std::ios::binary) << stamp;
    built.configured = true;
  }
  const std::vector<std::string> build = {settings.cmake, "--build", built.build_dir, "-j",
                                          std::to_string(settings.jobs)};
  if (run_tool(build, output, on_output) != 0) fail(dir + ": the lab does not build");
  std::ofstream(log_path, std::ios::binary) << output;
  built.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return built;
}

}  // namespace skinlab::lab_host
