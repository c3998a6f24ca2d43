#pragma once
// The viewer's script output: one line on stdout, flushed at once, for each event
// a script (the end-to-end tests, `skinlab-cli bench startup`) waits for. Every line
// starts "skinlab: "; the formats below are a contract (tests/viewer/viewertest.py
// parses them). PATH is a MODEL or file as it was given, LABEL a model's name.
//
//   skinlab: selected joint INDEX NAME          a click (or Esc) changed the selection
//   skinlab: selected vertex INDEX at X Y Z     X Y Z: %.6f, the inspector's CPU position
//   skinlab: selected nothing                   by the method of the view it was picked in
//   skinlab: loading PATH                       a background load started
//   skinlab: cancelled loading PATH             ... was cancelled (Cancel, another model)
//   skinlab: loaded PATH                        ... ended with the model shown
//   skinlab: opened PATH                        File → Open, a recent file or a drop opened it
//   skinlab: saved PATH                         S: the screenshot's file is written (its
//                                               full path: pictures_folder.hpp)
//   skinlab: centres of rotation ready LABEL    cor can draw the current model
//   skinlab: computing weights METHOD PATH      METHOD's weights (heat, geodesic) for a view,
//                                               started on a worker (20k vertices and more)
//   skinlab: weights progress METHOD P% PHASE PATH
//                                               ... its fraction passed P% (25, 50, 75, 100:
//                                               each once, in order), in PHASE (surface,
//                                               visibility, factorization, solve, voxels,
//                                               distances, weighting, done) when seen
//   skinlab: weights ready METHOD PATH          a view can draw them (computed, at once or
//                                               on the worker, or found computed on load)
//   skinlab: lesson step N of M NAME: TITLE     a lesson step was set up (N 1-based, NAME
//                                               the step's name, as --lesson takes it)
//   skinlab: left the lesson                    Esc (with nothing else open) or the lesson
//                                               window's button left the lesson
//   skinlab: closed the popup                   Esc closed a popup (a combo's list, a menu)
//   skinlab: inspector X Y W H                  the inspector window's place and size as
//                                               drawn (%.0f, window units), when they change
//   skinlab: cut off WHAT                       a text did not fit where it is drawn, three
//                                               frames running (ui/text_fit.hpp); once per WHAT
//   skinlab: showed the help                    F1 or ? opened the help overlay
//   skinlab: closed the help                    ... it closed (F1, ?, Esc, its close button)
//   skinlab: closed the Open window             File → Open's window closed with nothing
//                                               opened (Esc, its close button)
//   skinlab: text field active                  a text field took the keyboard (a click in
//                                               one, Ctrl+click on a slider)
//   skinlab: text field inactive                ... it gave the keyboard back (Return, Esc,
//                                               a click elsewhere)
//   skinlab: view V0 ... V15                    --print-frames: the view matrix, column by
//                                               column (%.6g), whenever it changed
//   skinlab: frame N at T                       --print-frames: frame N (from 0) read its
//                                               input at T (%.6f s, CLOCK_MONOTONIC)
//   skinlab: first frame after S s              --frames: the first frame was shown S s
//                                               (%.3f) after the process started
//   skinlab: N frames; C++ heap allocations: A since start, B in the last K frames
//                                               --frames N: at the end (K = N / 2)
//   skinlab: lab built DIR in S s               --lab: DIR built (S: %.1f), its code now in use
//   skinlab: lab build failed: ERROR            ... did not build: the first error,
//                                               "FILE:LINE:COL: error: ..."; the last good code runs on
//   skinlab: lab fault FUNCTION: WHAT           a student function failed ("threw ... in F",
//                                               "crashed (signal 11) in F", "timed out after 2 s in F"):
//                                               the reference stands in for it until the next build
//   skinlab: lab worker WHAT                    the worker process itself ended (WHAT: "crashed
//                                               (signal 11)") and was started again
//   skinlab: lab error at key K alpha A: max E on N of V vertices  (K -1: the bind pose)
//                                               a pose answer: K and A (%.3f) the student's key and
//                                               alpha; E (%.6g) the largest distance between the
//                                               student's and the reference's CPU-skinned positions;
//                                               N the vertices farther apart than rounding
//                                               (LabSession::rounding())
//   skinlab: lab graded P of T[: Q MISTAKE, ...]
//                                               the lab panel's grade ended: P of T questions pass;
//                                               each other one with its named mistake, or its status
//                                               (fail, not_started, crashed, timeout) when none is named
//   skinlab: lab grade failed: WHY              ... it could not run (a build error: its first line)
//   skinlab: lab inspected joint J: yours T X Y Z Q X Y Z W S X Y Z X Y Z W reference T ... S ...
//                                               --lab with a joint selected: the inspector's two
//                                               pipelines' global G_j (T: translation, Q: rotation)
//                                               and skinning S_j (translation, rotation), %.6f,
//                                               when they change
//   skinlab: lab inspected vertex V: yours X Y Z reference X Y Z distance D
//                                               ... with a vertex selected: both pipelines' CPU-skinned
//                                               positions (%.6f) and their distance (%.6g)
//   skinlab: lab shader ready PATH              --lab: the student's skinning.vert compiled and
//                                               linked, the GPU path draws with it
//   skinlab: lab shader failed: ERROR           ... it did not ("PATH:LINE: error: ..."), or was
//                                               refused by the trial process: the last good program draws
//
// Not part of it: stderr, where errors go as "skinlab: MESSAGE" (a file's problem as
// "FILE:LINE: message") and SKINLAB_TRACE_START's lines (start_trace.hpp), for people.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "core/analysis/inspection.hpp"

namespace skinlab::viewer {

void report_selected_joint(int index, const std::string& name);
void report_selected_vertex(int index, const glm::vec3& at);
void report_selected_nothing();
void report_loading(const std::string& path);
void report_cancelled_loading(const std::string& path);
void report_loaded(const std::string& path);
void report_opened(const std::string& path);
void report_saved(const std::string& path);
void report_centres_ready(const std::string& label);
void report_computing_weights(const char* method, const std::string& path);
void report_weights_progress(const char* method, int percent, const char* phase, const std::string& path);
void report_weights_ready(const char* method, const std::string& path);
void report_lesson_step(int step, int count, const char* name, const char* title);  // step from 1
void report_left_lesson();
void report_closed_popup();
void report_inspector(const glm::vec2& at, const glm::vec2& size);
void report_cut_off(const char* what);
void report_showed_help();
void report_closed_help();
void report_closed_open_window();
void report_text_field(bool active);
void report_view(const glm::mat4& view);
void report_frame(int frame, double input_seconds);
void report_first_frame(double seconds_since_start);
void report_lab_built(const std::string& dir, double seconds);
void report_lab_build_failed(const std::string& first_error);
void report_lab_fault(const char* function, const std::string& what);
void report_lab_worker(const std::string& what);
void report_lab_error(int key, float alpha, double max_error, int above, int vertices);
void report_lab_graded(int passed, int total, const std::string& others);  // others: "Q18 wrong_order, ..."
void report_lab_grade_failed(const std::string& why);
void report_lab_inspected(const JointReport& compared);
void report_lab_inspected(const VertexReport& compared);
void report_lab_shader_ready(const std::string& path);
void report_lab_shader_failed(const std::string& error);
void report_allocations(int frames, std::uint64_t since_start, std::uint64_t last_frames_total, int last_frames);

}  // namespace skinlab::viewer
