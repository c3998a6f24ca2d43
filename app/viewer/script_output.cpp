#include "app/viewer/script_output.hpp"

#include <cstdarg>
#include <cstdio>
#include <string>

namespace skinlab::viewer {

namespace {

// One whole line, "skinlab: " and `format`, flushed so that a script reading the
// pipe sees it now, not when the buffer fills.
[[gnu::format(printf, 1, 2)]] void line(const char* format, ...) {
  std::fputs("skinlab: ", stdout);
  va_list args;
  va_start(args, format);
  std::vprintf(format, args);
  va_end(args);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

}  // namespace

void report_selected_joint(int index, const std::string& name) { line("selected joint %d %s", index, name.c_str()); }

void report_selected_vertex(int index, const glm::vec3& at) {
  line("selected vertex %d at %.6f %.6f %.6f", index, static_cast<double>(at.x), static_cast<double>(at.y),
       static_cast<double>(at.z));
}

void report_selected_nothing() { line("selected nothing"); }
void report_loading(const std::string& path) { line("loading %s", path.c_str()); }
void report_cancelled_loading(const std::string& path) { line("cancelled loading %s", path.c_str()); }
void report_loaded(const std::string& path) { line("loaded %s", path.c_str()); }
void report_opened(const std::string& path) { line("opened %s", path.c_str()); }
void report_saved(const std::string& path) { line("saved %s", path.c_str()); }
void report_centres_ready(const std::string& label) { line("centres of rotation ready %s", label.c_str()); }

void report_computing_weights(const char* method, const std::string& path) {
  line("computing weights %s %s", method, path.c_str());
}

void report_weights_progress(const char* method, int percent, const char* phase, const std::string& path) {
  line("weights progress %s %d%% %s %s", method, percent, phase, path.c_str());
}

void report_weights_ready(const char* method, const std::string& path) {
  line("weights ready %s %s", method, path.c_str());
}

void report_lesson_step(int step, int count, const char* name, const char* title) {
  line("lesson step %d of %d %s: %s", step, count, name, title);
}

void report_left_lesson() { line("left the lesson"); }
void report_closed_popup() { line("closed the popup"); }
void report_showed_help() { line("showed the help"); }
void report_closed_help() { line("closed the help"); }
void report_closed_open_window() { line("closed the Open window"); }
void report_text_field(bool active) { line(active ? "text field active" : "text field inactive"); }

void report_inspector(const glm::vec2& at, const glm::vec2& size) {
  line("inspector %.0f %.0f %.0f %.0f", static_cast<double>(at.x), static_cast<double>(at.y),
       static_cast<double>(size.x), static_cast<double>(size.y));
}

void report_cut_off(const char* what) { line("cut off %s", what); }

void report_view(const glm::mat4& view) {
  char numbers[16 * 16];  // " %.6g" is at most 14 characters a number
  int used = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      used += std::snprintf(numbers + used, sizeof numbers - static_cast<std::size_t>(used), " %.6g",
                            static_cast<double>(view[c][r]));
  line("view%s", numbers);
}

void report_frame(int frame, double input_seconds) { line("frame %d at %.6f", frame, input_seconds); }
void report_first_frame(double seconds_since_start) { line("first frame after %.3f s", seconds_since_start); }

void report_allocations(int frames, std::uint64_t since_start, std::uint64_t last_frames_total, int last_frames) {
  line("%d frames; C++ heap allocations: %llu since start, %llu in the last %d frames", frames,
       static_cast<unsigned long long>(since_start), static_cast<unsigned long long>(last_frames_total), last_frames);
}

void report_lab_built(const std::string& dir, double seconds) { line("lab built %s in %.1f s", dir.c_str(), seconds); }
void report_lab_build_failed(const std::string& first_error) { line("lab build failed: %s", first_error.c_str()); }
void report_lab_fault(const char* function, const std::string& what) {
  line("lab fault %s: %s", function, what.c_str());
}
void report_lab_worker(const std::string& what) { line("lab worker %s", what.c_str()); }
void report_lab_error(int key, float alpha, double max_error, int above, int vertices) {
  line("lab error at key %d alpha %.3f: max %.6g on %d of %d vertices", key, static_cast<double>(alpha), max_error,
       above, vertices);
}
void report_lab_graded(int passed, int total, const std::string& others) {
  line("lab graded %d of %d%s%s", passed, total, others.empty() ? "" : ": ", others.c_str());
}
void report_lab_grade_failed(const std::string& why) { line("lab grade failed: %s", why.c_str()); }
namespace {
// "T X Y Z Q X Y Z W S X Y Z X Y Z W": one side's G_j and S_j.
std::string frames_text(const FrameNumbers& global, const FrameNumbers& skinning) {
  char text[256];
  const glm::vec3& t = global.translation;
  const glm::quat& q = global.rotation;
  const glm::vec3& st = skinning.translation;
  const glm::quat& sq = skinning.rotation;
  std::snprintf(text, sizeof text, "T %.6f %.6f %.6f Q %.6f %.6f %.6f %.6f S %.6f %.6f %.6f %.6f %.6f %.6f %.6f",
                double(t.x), double(t.y), double(t.z), double(q.x), double(q.y), double(q.z), double(q.w), double(st.x),
                double(st.y), double(st.z), double(sq.x), double(sq.y), double(sq.z), double(sq.w));
  return text;
}
}  // namespace

void report_lab_inspected(const JointReport& r) {
  line("lab inspected joint %d: yours %s reference %s", r.joint,
       frames_text(r.compared_global[0], r.compared_skinning[0]).c_str(),
       frames_text(r.compared_global[1], r.compared_skinning[1]).c_str());
}

void report_lab_inspected(const VertexReport& r) {
  const glm::vec3& a = r.compared_positions[0];
  const glm::vec3& b = r.compared_positions[1];
  line("lab inspected vertex %zu: yours %.6f %.6f %.6f reference %.6f %.6f %.6f distance %.6g", r.vertex, double(a.x),
       double(a.y), double(a.z), double(b.x), double(b.y), double(b.z), double(r.compared_distance));
}

void report_lab_shader_ready(const std::string& path) { line("lab shader ready %s", path.c_str()); }
void report_lab_shader_failed(const std::string& error) { line("lab shader failed: %s", error.c_str()); }

}  // namespace skinlab::viewer
