// The script output's lines (app/viewer/script_output.hpp) as its header gives
// them, read back from stdout.
#include <catch2/catch.hpp>

#include <string>

#include "app/viewer/script_output.hpp"
#include "tests/viewer/stdout_capture.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("script output: each line as script_output.hpp gives its format", "[app][script_output]") {
  glm::mat4 view(1.0f);
  view[3][2] = -50.5f;  // column 3, row 2: the 15th number printed
  view[0][1] = 0.25f;   // column 0, row 1: the 2nd
  test::StdoutCapture capture;
  report_selected_joint(1, "joint1");
  report_selected_vertex(812, {1.5f, -2.0f, 0.125f});
  report_selected_nothing();
  report_loading("models/a b.glb");
  report_cancelled_loading("x.fbx");
  report_loaded("x.fbx");
  report_opened("../shared/tp-cat");
  report_saved("skinlab-20261223-101500.png");
  report_centres_ready("cylinder");
  report_computing_weights("heat", "big tube/");
  report_weights_ready("geodesic", "cat");
  report_lesson_step(3, 17, "rigid-weights", "Weights");
  report_left_lesson();
  report_closed_popup();
  report_showed_help();
  report_closed_help();
  report_closed_open_window();
  report_text_field(true);
  report_text_field(false);
  report_view(view);
  report_frame(7, 12.5);
  report_first_frame(0.4567);
  report_allocations(40, 1234, 0, 20);
  CHECK(capture.text() ==
        "skinlab: selected joint 1 joint1\n"
        "skinlab: selected vertex 812 at 1.500000 -2.000000 0.125000\n"
        "skinlab: selected nothing\n"
        "skinlab: loading models/a b.glb\n"
        "skinlab: cancelled loading x.fbx\n"
        "skinlab: loaded x.fbx\n"
        "skinlab: opened ../shared/tp-cat\n"
        "skinlab: saved skinlab-20261223-101500.png\n"
        "skinlab: centres of rotation ready cylinder\n"
        "skinlab: computing weights heat big tube/\n"
        "skinlab: weights ready geodesic cat\n"
        "skinlab: lesson step 3 of 17 rigid-weights: Weights\n"
        "skinlab: left the lesson\n"
        "skinlab: closed the popup\n"
        "skinlab: showed the help\n"
        "skinlab: closed the help\n"
        "skinlab: closed the Open window\n"
        "skinlab: text field active\n"
        "skinlab: text field inactive\n"
        "skinlab: view 1 0.25 0 0 0 1 0 0 0 0 1 0 0 0 -50.5 1\n"
        "skinlab: frame 7 at 12.500000\n"
        "skinlab: first frame after 0.457 s\n"
        "skinlab: 40 frames; C++ heap allocations: 1234 since start, 0 in the last 20 frames\n");
}
