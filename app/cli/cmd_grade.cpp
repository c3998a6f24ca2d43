// skinlab-cli grade [--lab DIR] [--question Q...] [--json]: builds a lab folder
// (lab/student by default; lab/solution, or any copy of either) and grades its
// functions question by question against the reference (lab/grader, docs/lab.md).
// Exit 0 when every question passes, 1 when any does not, 2 when the folder does
// not build (the compiler's first error) or the command line is wrong.
#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "app/cli/command.hpp"
#include "app/cli/json_writer.hpp"
#include "lab/grader/grader.hpp"
#include "lab/host/lab_build.hpp"
#include "lab/host/lab_library.hpp"

namespace skinlab::cli {

namespace {

using grader::QuestionResult;
using grader::QuestionStatus;

// "Q10", "q10" and "10" name question 10; a --question value may list several, "Q10,Q17".
std::vector<std::string> chosen_questions(const Options& o) {
  std::vector<std::string> values = o.positional;
  if (const auto it = o.repeated.find("--question"); it != o.repeated.end())
    values.insert(values.end(), it->second.begin(), it->second.end());
  std::vector<std::string> ids;
  for (const std::string& value : values) {
    std::size_t start = 0;
    while (start <= value.size()) {
      const std::size_t comma = std::min(value.find(',', start), value.size());
      std::string id = value.substr(start, comma - start);
      start = comma + 1;
      if (id.empty()) continue;
      if (id[0] == 'q' || id[0] == 'Q') id[0] = 'Q';
      else id = "Q" + id;
      if (!grader::find_question(id)) {
        std::string known;
        for (const grader::Question& q : grader::questions()) known += (known.empty() ? "" : ", ") + std::string(q.id);
        throw UsageError("grade: --question: no question " + value.substr(0, comma) +
                         " is graded (the graded ones: " + known + ")");
      }
      ids.push_back(id);
    }
  }
  return ids;
}

std::string shown_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path relative = std::filesystem::relative(path, std::filesystem::current_path(ec), ec);
  return !ec && !relative.empty() && relative.native().rfind("..", 0) != 0 ? relative.string() : path;
}

const char* status_text(QuestionStatus s) {
  switch (s) {
    case QuestionStatus::pass: return "\u2714";
    case QuestionStatus::fail: return "\u2718";
    case QuestionStatus::not_started: return "not started";
    case QuestionStatus::crashed: return "crashed";
    case QuestionStatus::timeout: return "timed out";
  }
  return "?";
}

// A line of the table's details, cut short where an input runs long.
void detail(const char* label, const std::string& text, std::size_t limit = 400) {
  if (text.empty()) return;
  const std::string shown = text.size() > limit ? text.substr(0, limit) + " ..." : text;
  std::printf("       %-10s %s\n", label, shown.c_str());
}

void print_row(const QuestionResult& r) {
  // The status column is 12 characters wide; a check mark is one of them.
  const std::string status = status_text(r.status);
  const int glyph_bytes = r.status == QuestionStatus::pass || r.status == QuestionStatus::fail ? 2 : 0;
  std::printf("%-5s%-*s %s\n", r.id.c_str(), 12 + glyph_bytes, status.c_str(), r.checks.c_str());
  if (r.status == QuestionStatus::pass) return;
  detail("case", r.case_name);
  detail("input", r.case_input);
  detail("at", r.at);
  detail("expected", r.expected);
  detail("got", r.got);
  detail("diagnosis", r.mistake);
  detail("hint", r.hint);
}

void print_json(const grader::GradeReport& report) {
  JsonWriter j;
  j.begin_object().key("questions").begin_array();
  for (const QuestionResult& r : report.questions) {
    j.begin_object().field("id", r.id).field("status", grader::status_name(r.status));
    j.key("case");
    if (r.has_case())
      j.begin_object().field("name", r.case_name).field("input", r.case_input).field("at", r.at).end_object();
    else j.null();
    for (const auto& [key, value] : {std::pair<const char*, const std::string*>{"expected", &r.expected},
                                     {"got", &r.got},
                                     {"mistake", &r.mistake}}) {
      j.key(key);
      if (value->empty()) j.null();
      else j.value(*value);
    }
    j.field("hint", r.hint).end_object();
  }
  j.end_array().field("passed", report.passed()).field("total", report.total()).end_object();
  std::printf("%s\n", j.str().c_str());
}

int run(const Options& o) {
  const std::string dir = o.has("--lab") ? o.get("--lab") : lab_host::default_lab_dir();
  grader::GradeOptions options;
  options.questions = chosen_questions(o);
  const bool json = o.has("--json");

  const lab_host::LabBuildSettings settings = lab_host::default_lab_build_settings();
  // A first build takes seconds: say so to a person watching (errors stay one line).
  if (isatty(2)) std::fprintf(stderr, "skinlab-cli: grade: building %s\n", shown_path(dir).c_str());
  lab_host::BuiltLab built;
  try {
    built = lab_host::build_lab(dir, settings);
  } catch (const lab_host::LabBuildError& e) {
    std::fprintf(stderr, "skinlab-cli: %s (nothing graded; the build's whole output: %s)\n", e.what(),
                 shown_path(e.log_path()).c_str());
    return 2;
  }
  if (!json)
    std::printf("%s: built in %.1f s (%s)\n\n", shown_path(built.dir).c_str(), built.seconds,
                shown_path(built.build_dir).c_str());

  // Each question's child loads the library itself: a crash there is that question's.
  const grader::TableSource student = [&built](lab_host::ChildChannel& channel) {
    channel.entering("loading liblab.so");
    const auto* library = new lab_host::LabLibrary(built);  // the child's to the end
    channel.left();
    return library->functions();
  };
  const grader::GradeReport report = grader::grade(student, options, [json](const QuestionResult& r) {
    if (!json) {
      print_row(r);
      std::fflush(stdout);
    }
  });
  if (json) print_json(report);
  else std::printf("\npassed %d of %d\n", report.passed(), report.total());
  return report.all_passed() ? 0 : 1;
}

}  // namespace

const Command& grade_command() {
  // Questions may also be named as plain words, "grade Q10 Q17" (not in the usage line,
  // which is issue 29's; --question's line says so).
  static const Command c{"grade",
                         "",
                         "a lab folder built, and its functions graded question by question against the reference, "
                         "the known mistake named where a check fails (docs/lab.md); exit 1 when a question does not "
                         "pass",
                         {"--lab", "--question...", "--json"},
                         16,
                         run,
                         {}};
  return c;
}

}  // namespace skinlab::cli
