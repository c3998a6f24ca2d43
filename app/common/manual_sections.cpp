#include "app/common/manual_sections.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/font_file.hpp"
#include "core/io/importer_process.hpp"
#include "core/io/program_files.hpp"

namespace skinlab {

namespace {

struct Variable {
  const char* name;
  std::string meaning;
};

std::string helper_file() { return std::string("ROOT/") + helper_directory() + "/skinlab-import"; }

std::string lab_project() { return std::string("ROOT/") + data_directory() + "/lab/library"; }
std::string lab_build_root() {
  return "ROOT/lab in the build tree, $XDG_CACHE_HOME/skinlab/lab (or ~/.cache/skinlab/lab) once installed";
}

std::vector<Variable> variables() {
  return {
      {"SKINLAB_FONT",
       std::string("the TrueType file of the text drawn in pictures (default ") + kDefaultFontPath + ")"},
      {"SKINLAB_TP_CAT", "bench: the course's cat's directory (default: where the build found it)"},
      {"SKINLAB_IMPORTER", "the importer's helper program, in place of " + helper_file()},
      {"SKINLAB_IMPORT_MEMORY_MB",
       "the importer's memory limit in MB (default " + std::to_string(kImportMemoryLimitMb) + ")"},
      {"SKINLAB_IMPORT_CPU_SECONDS",
       "the importer's limit of processor time in seconds (default " + std::to_string(kImportCpuLimitS) + ")"},
      {"SKINLAB_TRACE_START", "1: print on stderr when each step of the start-up ended"},
      {"SKINLAB_LAB_PROJECT", "grade: the lab library's CMake project, in place of " + lab_project()},
      {"SKINLAB_LAB_BUILD_ROOT", "grade: where lab folders are built, in place of " + lab_build_root()},
      {"SKINLAB_LAB_CPU_SECONDS", "grade: each question's limit of processor time in seconds"},
  };
}

}  // namespace

void closing_sections(ManPage& page, std::initializer_list<std::string_view> names, std::string_view exit_status,
                      std::string_view see_also, bool lab_files) {
  page.heading("ENVIRONMENT");
  const std::vector<Variable> all = variables();
  for (const std::string_view name : names) {
    const Variable* v = nullptr;
    for (const Variable& candidate : all)
      if (name == candidate.name) v = &candidate;
    if (!v) throw std::logic_error("no such variable: " + std::string(name));
    page.item(v->name, v->meaning);
  }
  page.heading("EXIT STATUS");
  page.paragraph(exit_status);
  page.heading("FILES");
  page.paragraph(
      "ROOT is the folder above the program's own bin/: the prefix it was installed into (make install "
      "PREFIX=DIR), or the build tree.");
  page.item(std::string("ROOT/") + data_directory() + "/assets/cat/",
            "the project's own cat, the model called cat (in the course's formats)");
  page.item(helper_file(), "the isolated importer's helper, started for each file that assimp reads");
  if (lab_files) {
    page.item(std::string("ROOT/") + data_directory() + "/lab/",
              "grade's lab: lab.hpp (the functions' contracts), library/ (the CMake project that builds a lab "
              "folder with the system's cmake and compiler) and student/ (the stubs, the default --lab: copy it "
              "to work in)");
    page.item("ROOT/lab/NAME-HASH/",
              "where grade builds the lab folder NAME, incrementally, in the build tree; once installed, "
              "$XDG_CACHE_HOME/skinlab/lab/NAME-HASH/ (~/.cache/skinlab/lab/... without XDG_CACHE_HOME)");
  }
  page.heading("SEE ALSO");
  page.paragraph(see_also);
}

}  // namespace skinlab
