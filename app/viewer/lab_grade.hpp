#pragma once
// The lab panel's grade: `skinlab-cli grade --lab DIR --json` run as a child
// process on a thread of its own (the grader builds, then runs every question in
// processes of its own: nothing of it runs in the viewer), its report read back.
#include <atomic>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <spawn.h>

namespace skinlab::viewer {

struct GradedQuestion {
  std::string id;                                   // "Q18"
  std::string status;                               // pass | fail | not_started | crashed | timeout
  std::string mistake, hint;                        // the diagnosis, when the grader named one
  std::string case_name, input, at, expected, got;  // the smallest failing case
};

struct LabGradeReport {
  std::vector<GradedQuestion> questions;
  int passed = 0, total = 0;
};

class LabGrade {
 public:
  explicit LabGrade(std::string dir);  // starts grading
  ~LabGrade();                         // stops it (the grader killed) and waits
  LabGrade(const LabGrade&) = delete;
  LabGrade& operator=(const LabGrade&) = delete;

  bool finished() const { return finished_.load(); }
  // Once finished: the report, or why there is none ("Q...: ..." of a build error).
  const std::optional<LabGradeReport>& report() const { return report_; }
  const std::string& error() const { return error_; }

 private:
  void run();
  std::string dir_;
  std::optional<LabGradeReport> report_;
  std::string error_;
  std::atomic<bool> finished_{false};
  std::atomic<pid_t> child_{-1};  // the grader while it runs
  std::thread thread_;
};

// The report's JSON (skinlab-cli grade --json) as a LabGradeReport; throws Error.
LabGradeReport parse_grade_report(const std::string& json);

// posix_spawnp of argv[0] with `actions` and every signal unblocked (the viewer's
// threads may block some, and a child inherits the mask): 0, or the error number.
int spawn_unblocked(pid_t& pid, char* const argv[], const posix_spawn_file_actions_t& actions);

// The program `name` beside this one (the build's bin/), or `name` on the PATH;
// `env` names a variable that overrides it when set.
std::string program_beside_self(const char* name, const char* env);

}  // namespace skinlab::viewer
