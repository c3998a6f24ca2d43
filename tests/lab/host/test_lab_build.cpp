// Building a lab folder: the build folder's name, the lock, the first error of a
// build's output, and the folders that are no lab.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lab/host/lab_build.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;
using namespace skinlab::lab_host;

TEST_CASE("build: one build folder per lab folder, named after it", "[lab][build]") {
  LabBuildSettings s = default_lab_build_settings();
  s.build_root = "/somewhere/build/lab";
  const std::string a = lab_build_dir("/home/ana/tp/lab", s), b = lab_build_dir("/home/ben/tp/lab", s);
  CHECK(a.rfind("/somewhere/build/lab/lab-", 0) == 0);
  CHECK(a != b);
  CHECK(lab_build_dir("/home/ana/tp/lab/", s) == a);
  CHECK(lab_build_dir("/home/ana/tp/./lab", s) == a);
}

TEST_CASE("build: the build folder's lock keeps a second builder out", "[lab][build]") {
  const test::ScratchDir dir("lab-lock");
  const std::string build_dir = (dir.path() / "student-1234").string();
  int ready[2], done[2];
  REQUIRE(pipe(ready) == 0);
  REQUIRE(pipe(done) == 0);
  const pid_t holder = fork();
  REQUIRE(holder >= 0);
  if (holder == 0) {
    {
      const BuildFolderLock lock(build_dir, true);
      char c = 1;
      (void)!write(ready[1], &c, 1);
      (void)!read(done[0], &c, 1);  // held until the parent has tried
    }
    _exit(0);
  }
  char c = 0;
  REQUIRE(read(ready[0], &c, 1) == 1);
  const int fd = open((build_dir + ".lock").c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  CHECK(flock(fd, LOCK_EX | LOCK_NB) != 0);  // held by the child
  CHECK(flock(fd, LOCK_SH | LOCK_NB) != 0);  // a loader's shared lock waits too
  (void)!write(done[1], &c, 1);
  int status = 0;
  waitpid(holder, &status, 0);
  CHECK(flock(fd, LOCK_EX | LOCK_NB) == 0);  // released with the child's lock
  close(fd);
  for (const int f : {ready[0], ready[1], done[0], done[1]}) close(f);
}

TEST_CASE("build: the first error of a compiler's, a linker's, CMake's output", "[lab][build]") {
  const std::string cwd = std::filesystem::current_path().string();
  const std::string gcc = "[ 25%] Building CXX object CMakeFiles/lab.dir/skeleton.cpp.o\n" + cwd +
                          "/lab/student/skeleton.cpp: In function 'lab::skeleton_geometry lab::inversed(...)':\n" +
                          cwd + "/lab/student/skeleton.cpp:12:5: error: expected ';' before '}' token\n" + cwd +
                          "/lab/student/skeleton.cpp:20:1: error: a second error\n";
  CHECK(first_build_error(gcc) == "lab/student/skeleton.cpp:12:5: error: expected ';' before '}' token");
  const std::string clang = "/elsewhere/tp/cylinder.cpp:7:12: fatal error: 'glm/nope.hpp' file not found\n";
  CHECK(first_build_error(clang) == "/elsewhere/tp/cylinder.cpp:7:12: error: 'glm/nope.hpp' file not found");
  const std::string ld =
      "/usr/bin/ld: CMakeFiles/lab.dir/skinning.cpp.o: in function `lab::apply_skinning(...)':\n"
      "/tp/skinning.cpp:31: undefined reference to `lab::helper()'\n"
      "collect2: error: ld returned 1 exit status\n";
  CHECK(first_build_error(ld) == "/tp/skinning.cpp:31: error: undefined reference to `lab::helper()'");
  const std::string cmake = "CMake Error at CMakeLists.txt:14 (message):\n  LAB_DIR=/x is not a folder\n\n";
  CHECK(first_build_error(cmake) == "CMake Error at CMakeLists.txt:14 (message):: LAB_DIR=/x is not a folder");
  CHECK(first_build_error("[100%] Built target lab\n").empty());
}

TEST_CASE("build: a folder that is no lab is one line, before anything is built", "[lab][build]") {
  const test::ScratchDir dir("lab-not-a-lab");
  const LabBuildSettings s = default_lab_build_settings();
  CHECK_THROWS_WITH(build_lab((dir.path() / "missing").string(), s),
                    (dir.path() / "missing").string() + ": no such lab folder");
  std::ofstream(dir.path() / "notes.txt") << "no code here\n";
  CHECK_THROWS_WITH(build_lab(dir.path().string(), s), Catch::Contains("no .cpp file"));
}
