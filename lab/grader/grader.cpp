#include "lab/grader/grader.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace skinlab::grader {

namespace {

std::string uses_note(const Question& q) {
  return q.uses ? std::string(" (A call of your code to ") + q.uses + " is answered by the reference, so this is " +
                      q.functions + "'s own result.)"
                : std::string();
}

std::string not_started_hint(const Question& q) {
  return std::string("write ") + q.functions + " in " + q.file + " (its contract: docs/lab.md, " + q.id + ")";
}

std::string function_of(const ::lab::not_started& e) {
  std::string what = e.what();
  const auto at = what.find(" is not started");
  return at == std::string::npos ? what : what.substr(0, at);
}

QuestionResult failure(const Question& q, const Case& c, const Output& expected, const Output& got, int index) {
  QuestionResult r;
  r.status = QuestionStatus::fail;
  r.case_name = c.name;
  r.case_input = c.input;
  const auto i = static_cast<std::size_t>(index);
  if (i < expected.items.size()) {
    const Item& e = expected.items[i];
    r.at = e.label + (e.input.empty() ? "" : " (" + e.input + ")");
    r.expected = format_values(e.values, e.tolerance);
    r.got = i < got.items.size() && got.items[i].label == e.label ? format_values(got.items[i].values, e.tolerance)
                                                                  : std::string("nothing (the output is shorter)");
    if (e.tolerance > 0.0) r.expected += " (within " + format_values({e.tolerance}) + ")";
  } else {
    r.at = got.items[i].label;
    r.expected = "nothing (the output is longer)";
    r.got = format_values(got.items[i].values);
  }
  if (const Mistake* m = diagnose(q, c, expected, got)) {
    r.mistake = m->name;
    r.hint = std::string(m->hint) + uses_note(q);
  } else {
    r.hint = std::string(q.formula) + uses_note(q);
  }
  return r;
}

}  // namespace

const Mistake* diagnose(const Question& question, const Case& c, const Output& expected, const Output& got) {
  for (const Mistake& m : question.mistakes) {
    if (m.shows) {
      if (m.shows(expected, got)) return &m;
      continue;
    }
    LabFunctions table = lab_host::reference_functions();
    m.apply(table);
    if (same_output(c.run(table, Calls()), got)) return &m;
  }
  return nullptr;
}

QuestionResult grade_question(const Question& question, const GradeContext& context, lab_host::ChildChannel* channel) {
  QuestionResult r = question.grade ? question.grade(question, context, channel)
                                    : grade_cases(question, question.cases(context), context, channel);
  r.id = question.id;
  r.checks = question.checks;
  return r;
}

QuestionResult grade_cases(const Question& question, const std::vector<Case>& cases, const GradeContext& context,
                           lab_host::ChildChannel* channel) {
  const LabFunctions& reference = lab_host::reference_functions();
  const Calls student_calls(channel);
  QuestionResult result;
  bool answered = false, failed = false;
  for (const Case& c : cases) {
    if (channel) channel->step(c.name);
    const Output expected = c.run(reference, Calls());
    Output got;
    try {
      got = c.run(*context.student, student_calls);
    } catch (const ::lab::not_started& e) {
      if (!failed) {
        result.status = QuestionStatus::fail;
        result.case_name = c.name;
        result.case_input = c.input;
        result.got = function_of(e) + " is not started";
        result.hint = "write " + function_of(e) + " in " + question.file;
        failed = true;
      }
      continue;
    }
    answered = true;
    if (failed) break;  // a not-started function failed first; this one only says the question is begun
    const int d = first_difference(expected, got);
    if (d >= 0) {
      result = failure(question, c, expected, got, d);
      failed = true;
      break;
    }
  }
  if (!answered) {
    result = QuestionResult{};
    result.status = QuestionStatus::not_started;
    result.hint = not_started_hint(question);
  } else if (!failed) {
    result.status = QuestionStatus::pass;
  }
  return result;
}

GradeReport grade(const TableSource& student, const GradeOptions& options,
                  const std::function<void(const QuestionResult&)>& on_result) {
  std::vector<const Question*> chosen;
  for (const Question& q : questions())
    if (options.questions.empty() ||
        std::find(options.questions.begin(), options.questions.end(), q.id) != options.questions.end())
      chosen.push_back(&q);
  for (const std::string& id : options.questions)
    if (!find_question(id)) throw Error("no question " + id + " is graded");

  GradeReport report;
  GradeContext context;
  for (const Question* q : chosen) {
    const lab_host::ChildOutcome outcome = lab_host::run_in_child(
        [&](lab_host::ChildChannel& channel) {
          const LabFunctions table = student(channel);
          GradeContext c = context;
          c.student = &table;
          channel.reply(serialize(grade_question(*q, c, &channel)));
        },
        options.limits);
    QuestionResult r;
    switch (outcome.end) {
      case lab_host::ChildEnd::replied: r = deserialize(outcome.payload); break;
      case lab_host::ChildEnd::not_started:
        r.status = QuestionStatus::not_started;
        r.hint = not_started_hint(*q);
        break;
      case lab_host::ChildEnd::exception:
      case lab_host::ChildEnd::crashed:
      case lab_host::ChildEnd::timed_out:
        r.status = outcome.end == lab_host::ChildEnd::timed_out ? QuestionStatus::timeout : QuestionStatus::crashed;
        r.case_name = outcome.step;
        r.got = outcome.describe();
        r.hint =
            outcome.end == lab_host::ChildEnd::timed_out
                ? (outcome.function.empty() ? std::string("the check never ended")
                                            : outcome.function + " never returned: a loop whose end is never reached?")
            : outcome.end == lab_host::ChildEnd::exception
                ? "an exception left " + (outcome.function.empty() ? std::string("the code") : outcome.function) +
                      ": an index past the end of a vector (with .at())?"
                : (outcome.function.empty() ? std::string("the check stopped")
                                            : outcome.function + " stopped the program") +
                      ": an index outside a vector (a parent of -1, a joint past the last), a null or "
                      "dangling pointer, a division by zero?";
        break;
    }
    r.id = q->id;
    r.checks = q->checks;
    if (std::string(q->id) == "Q3" && r.status == QuestionStatus::pass) context.student_mesh_ok = true;
    if (on_result) on_result(r);
    report.questions.push_back(std::move(r));
  }
  return report;
}

std::vector<NamedMistake> all_mistakes() {
  std::vector<NamedMistake> list;
  for (const Question& q : questions())
    for (const Mistake& m : q.mistakes) list.push_back({&q, &m});
  return list;
}

const std::vector<Question>& questions() {
  static const std::vector<Question> list = [] {
    std::vector<Question> all;
    for (auto part :
         {cylinder_questions, skeleton_questions, interpolation_questions, skinning_questions, shader_questions}) {
      std::vector<Question> qs = part();
      all.insert(all.end(), std::make_move_iterator(qs.begin()), std::make_move_iterator(qs.end()));
    }
    std::sort(all.begin(), all.end(),
              [](const Question& a, const Question& b) { return std::stoi(a.id + 1) < std::stoi(b.id + 1); });
    return all;
  }();
  return list;
}

const Question* find_question(const std::string& id) {
  for (const Question& q : questions())
    if (id == q.id) return &q;
  return nullptr;
}

}  // namespace skinlab::grader
