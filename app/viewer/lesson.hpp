#pragma once
// Lesson mode: the lab's steps in order, from the cylinder's mesh to the skinning
// methods side by side (LBS against DQS, DQS against CoR), with the weights computed
// instead of painted after the sheet's Q20. Each step picks the
// model, the pose and the display toggles, and carries a short explanation with
// the formula it shows. PageDown / PageUp (or the lesson window's buttons) move
// between steps.
//
// Each step has a name, a short slug that stays when steps are added before it
// ("rigid-weights"): --lesson and the tests find steps by it.
//
// "The cat" of the cat's steps: the first MODEL of the command line that loaded and
// is not the cylinder (so `skinlab ../shared/tp-cat` teaches on the course's
// cat), else the project's own cat, added to the model list when missing.
#include <string>
#include <string_view>
#include <vector>

#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

struct LessonStep {
  const char* name;  // "rigid-weights": lower case, digits and '-'
  const char* title;
  const char* questions;    // the lab sheet's questions it goes with
  const char* explanation;  // in the project's own words
  const char* formula;
};

int lesson_step_count();

// A formula is written as pieces with two or more spaces between them; each piece
// is a whole expression. `f(piece)` for each, in order, so the window puts one a
// line and a formula never breaks inside an expression.
template <class F>
void for_each_formula_piece(std::string_view formula, F&& f) {
  std::size_t begin = formula.find_first_not_of(' ');
  while (begin != std::string_view::npos) {
    const std::size_t gap = formula.find("  ", begin);
    const std::size_t end = gap == std::string_view::npos ? formula.size() : gap;
    f(formula.substr(begin, end - begin));
    begin = gap == std::string_view::npos ? gap : formula.find_first_not_of(' ', gap);
  }
}
const LessonStep& lesson_step(int index);  // 0 <= index < lesson_step_count()
// The index of the step called `name`, or -1.
int lesson_step_named(std::string_view name);
// --lesson NAME|N: the index of the step named, or numbered from 1; UsageError
// naming --lesson otherwise (a number outside the steps, or no step's name).
int parse_lesson_step(const std::string& text);
// The joints step `index` frames close up on `app`'s model instead of the whole
// model over its clip (the torn joint of rigid skinning, the DQS | CoR step's elbow,
// the blink's eyelids), or none.
std::vector<int> lesson_close_up_joints(const ViewerApp& app, int index);

// Sets up step `index` (clamped to the steps) and makes it app.lesson_step().
// Prints "skinlab: lesson step N of M NAME: TITLE" on stdout (for scripts).
// Throws Error when the step's model cannot be loaded.
void apply_lesson_step(ViewerApp& app, int index, float aspect);

// PageDown (+1) / PageUp (-1): outside the lesson, either returns to it at the
// step it was left at (app.lesson_left_at()), step 0 the first time.
// A step that cannot be set up is reported on stderr; the viewer goes on.
void move_lesson(ViewerApp& app, int direction, float aspect);

// The lesson window's "leave" button, or Esc with nothing else open: leaves the
// lesson, keeping its step for move_lesson, and prints "skinlab: left the lesson".
void leave_lesson(ViewerApp& app);

}  // namespace skinlab::viewer
