#include "lab/grader/grade_report.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace skinlab::grader {

const char* status_name(QuestionStatus status) {
  switch (status) {
    case QuestionStatus::pass: return "pass";
    case QuestionStatus::fail: return "fail";
    case QuestionStatus::not_started: return "not_started";
    case QuestionStatus::crashed: return "crashed";
    case QuestionStatus::timeout: return "timeout";
  }
  return "fail";
}

int GradeReport::passed() const {
  return static_cast<int>(std::count_if(questions.begin(), questions.end(),
                                        [](const QuestionResult& q) { return q.status == QuestionStatus::pass; }));
}

namespace {

void put(std::string& out, const std::string& field) {
  const auto n = static_cast<std::uint32_t>(field.size());
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += field;
}

std::string take(std::string_view& in) {
  std::uint32_t n = 0;
  if (in.size() < sizeof n) return {};
  std::memcpy(&n, in.data(), sizeof n);
  in.remove_prefix(sizeof n);
  n = std::min<std::uint32_t>(n, static_cast<std::uint32_t>(in.size()));
  std::string field(in.substr(0, n));
  in.remove_prefix(n);
  return field;
}

}  // namespace

std::string serialize(const QuestionResult& r) {
  std::string out;
  for (const std::string* f :
       {&r.id, &r.checks, &r.case_name, &r.case_input, &r.at, &r.expected, &r.got, &r.mistake, &r.hint})
    put(out, *f);
  put(out, status_name(r.status));
  return out;
}

QuestionResult deserialize(std::string_view bytes) {
  QuestionResult r;
  for (std::string* f :
       {&r.id, &r.checks, &r.case_name, &r.case_input, &r.at, &r.expected, &r.got, &r.mistake, &r.hint})
    *f = take(bytes);
  const std::string status = take(bytes);
  for (const QuestionStatus s : {QuestionStatus::pass, QuestionStatus::fail, QuestionStatus::not_started,
                                 QuestionStatus::crashed, QuestionStatus::timeout})
    if (status == status_name(s)) r.status = s;
  return r;
}

}  // namespace skinlab::grader
