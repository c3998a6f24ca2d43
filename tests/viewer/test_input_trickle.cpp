// The input queue that hands events out a frame at a time (input_trickle.hpp), on
// sequences written out by hand: which frame each event lands in follows from the
// rules in the header, worked out in the comments.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "app/viewer/input_trickle.hpp"

using namespace skinlab::viewer;

namespace {

using K = InputEvent::Kind;

InputEvent press(int key, int mods = 0) { return {.kind = K::key, .code = key, .action = GLFW_PRESS, .mods = mods}; }
InputEvent release(int key, int mods = 0) {
  return {.kind = K::key, .code = key, .action = GLFW_RELEASE, .mods = mods};
}
InputEvent repeat(int key) { return {.kind = K::key, .code = key, .action = GLFW_REPEAT}; }
InputEvent character(char c) { return {.kind = K::character, .code = c}; }
InputEvent button(int b, int action, float x = 0, float y = 0) {
  return {.kind = K::button, .code = b, .action = action, .position = {x, y}};
}
InputEvent move(float x, float y) { return {.kind = K::cursor, .position = {x, y}}; }
InputEvent wheel(float dy) { return {.kind = K::wheel, .wheel = {0.0f, dy}}; }

// An event as a short word, so that a frame reads as a list: "+257" a press of key
// 257, "-257" its release, "r257" a repeat, "'a'", "b+0" / "b-0" a button, "m(3,4)", "w1".
std::string word(const InputEvent& e) {
  char w[32];
  const char sign = e.action == GLFW_PRESS ? '+' : e.action == GLFW_RELEASE ? '-' : 'r';
  switch (e.kind) {
    case K::key: std::snprintf(w, sizeof w, "%c%d", sign, e.code); break;
    case K::character: std::snprintf(w, sizeof w, "'%c'", static_cast<char>(e.code)); break;
    case K::button: std::snprintf(w, sizeof w, "b%c%d", sign, e.code); break;
    case K::cursor:
      std::snprintf(w, sizeof w, "m(%d,%d)", static_cast<int>(e.position.x), static_cast<int>(e.position.y));
      break;
    case K::wheel: std::snprintf(w, sizeof w, "w%d", static_cast<int>(e.wheel.y)); break;
  }
  return w;
}

// The frames the queued events come out in, until the queue is empty.
std::vector<std::vector<std::string>> frames(InputTrickle& t, const std::vector<InputEvent>& events,
                                             bool text_field = false) {
  for (const InputEvent& e : events) REQUIRE(t.push(e));
  std::vector<std::vector<std::string>> out;
  while (t.waiting() > 0) {
    std::vector<std::string> frame;
    for (const InputEvent& e : t.next_frame(text_field)) frame.push_back(word(e));
    REQUIRE(!frame.empty());  // every frame takes one at least
    out.push_back(frame);
  }
  return out;
}

using Frames = std::vector<std::vector<std::string>>;

constexpr int kEnter = GLFW_KEY_ENTER;        // 257
constexpr int kA = GLFW_KEY_A;                // 65
constexpr int kB = GLFW_KEY_B;                // 66
constexpr int kSlash = GLFW_KEY_SLASH;        // 47
constexpr int kCtrl = GLFW_KEY_LEFT_CONTROL;  // 341
constexpr int kShift = GLFW_KEY_LEFT_SHIFT;   // 340

}  // namespace

TEST_CASE("trickle: a press and release in one frame: the press this frame, the release the next", "[input]") {
  InputTrickle t;
  CHECK(frames(t, {press(kEnter), release(kEnter)}) == Frames{{"+257"}, {"-257"}});
  CHECK(!t.key_down(kEnter));
  // Frame by frame, the key's state as ImGui is given it: down after the first, up after the second.
  REQUIRE(t.push(press(kEnter)));
  REQUIRE(t.push(release(kEnter)));
  t.next_frame(false);
  CHECK(t.key_down(kEnter));
  CHECK(t.waiting() == 1);
  t.next_frame(false);
  CHECK(!t.key_down(kEnter));
  CHECK(t.next_frame(false).empty());  // nothing queued: an empty frame
}

TEST_CASE("trickle: two taps of a key take four frames, two keys tapped together two", "[input]") {
  InputTrickle t;
  // Each change of A waits for the frame after A's last change.
  CHECK(frames(t, {press(kA), release(kA), press(kA), release(kA)}) == Frames{{"+65"}, {"-65"}, {"+65"}, {"-65"}});
  // A and B: each key changes once a frame, so both presses share a frame, then both releases.
  CHECK(frames(t, {press(kA), press(kB), release(kA), release(kB)}) == Frames{{"+65", "+66"}, {"-65", "-66"}});
  // Typed "ab" (a key's press, its character, its release): "b"'s press is another key's,
  // so it joins the frame of "a"'s release; its release waits.
  CHECK(frames(t, {press(kA), character('a'), release(kA), press(kB), character('b'), release(kB)}, true) ==
        Frames{{"+65", "'a'"}, {"-65", "+66", "'b'"}, {"-66"}});
}

TEST_CASE("trickle: repeats and presses of a held key change nothing and never wait", "[input]") {
  InputTrickle t;
  CHECK(frames(t, {press(GLFW_KEY_RIGHT), repeat(GLFW_KEY_RIGHT), repeat(GLFW_KEY_RIGHT), press(GLFW_KEY_RIGHT)}) ==
        Frames{{"+262", "r262", "r262", "+262"}});
  CHECK(t.key_down(GLFW_KEY_RIGHT));
  // An unknown key (GLFW_KEY_UNKNOWN) has no state: it never waits.
  CHECK(frames(t, {press(GLFW_KEY_UNKNOWN), release(GLFW_KEY_UNKNOWN)}) == Frames{{"+-1", "--1"}});
}

TEST_CASE("trickle: in a text field a character waits after a key that edits text, not after a typing key", "[input]") {
  InputTrickle t;
  // Return then "x": ImGui takes a frame's characters before its keys, so "x" would
  // land before the Return; it waits for the next frame.
  CHECK(frames(t, {press(kEnter), character('x')}, true) == Frames{{"+257"}, {"'x'"}});
  CHECK(frames(t, {release(kEnter)}, true) == Frames{{"-257"}});
  // Outside a text field the order of characters and keys does not matter: one frame.
  CHECK(frames(t, {press(kEnter), character('x'), release(GLFW_KEY_X)}, false) == Frames{{"+257", "'x'", "-88"}});
  CHECK(frames(t, {release(kEnter)}) == Frames{{"-257"}});
  // "x" then Return: characters first, as ImGui takes them: one frame.
  CHECK(frames(t, {character('x'), press(kEnter)}, true) == Frames{{"'x'", "+257"}});
  CHECK(frames(t, {release(kEnter)}) == Frames{{"-257"}});
}

TEST_CASE("trickle: Ctrl+A then a typed path: the selection first, the characters after Control's release", "[input]") {
  InputTrickle t;
  // Control down, A down with Control (it edits: select all), A up, Control up, "/" typed.
  // Frame 1: Control and A change; A's release is A's second change: it waits.
  // Frame 2: A up, Control up (a release edits nothing), then the press of / (a typing
  // key: the character may follow) and its character; its release is /'s second change.
  const std::vector<InputEvent> events = {press(kCtrl),
                                          press(kA, GLFW_MOD_CONTROL),
                                          release(kA, GLFW_MOD_CONTROL),
                                          release(kCtrl),
                                          press(kSlash),
                                          character('/'),
                                          release(kSlash)};
  REQUIRE(frames(t, events, true) == Frames{{"+341", "+65"}, {"-65", "-341", "+47", "'/'"}, {"-47"}});
  // The modifier's state frame by frame, as ImGui's io.KeyCtrl follows it.
  for (const InputEvent& e : events) REQUIRE(t.push(e));
  t.next_frame(true);
  CHECK(t.key_down(kCtrl));
  CHECK(t.key_down(kA));
  t.next_frame(true);
  CHECK(!t.key_down(kCtrl));
  t.next_frame(true);
  CHECK(t.waiting() == 0);
}

TEST_CASE("trickle: in a text field a modifier waits after a character (ImGui reads it once a frame)", "[input]") {
  InputTrickle t;
  // "x" typed, then Control pressed: with both in one frame ImGui would see Control
  // held for the "x" and drop it.
  CHECK(frames(t, {character('x'), press(kCtrl)}, true) == Frames{{"'x'"}, {"+341"}});
  CHECK(frames(t, {release(kCtrl)}) == Frames{{"-341"}});
  // Shift held for an upper-case letter: Shift's press before the character is no edit.
  CHECK(frames(t, {press(kShift), press(kA, GLFW_MOD_SHIFT), character('A'), release(kA), release(kShift)}, true) ==
        Frames{{"+340", "+65", "'A'"}, {"-65", "-340"}});
  // Outside a text field the modifier does not wait.
  CHECK(frames(t, {character('x'), press(kCtrl), release(kCtrl)}) == Frames{{"'x'", "+341"}, {"-341"}});
}

TEST_CASE("trickle: mouse buttons: a click is a press and, next frame, a release, with a move before it in the first",
          "[input]") {
  InputTrickle t;
  CHECK(frames(t, {button(0, GLFW_PRESS, 5, 5), button(0, GLFW_RELEASE, 5, 5)}) == Frames{{"b+0"}, {"b-0"}});
  CHECK(!t.button_down(0));
  // A quick move and click: the move, then the press at its end; the release next frame.
  CHECK(frames(t, {move(30, 40), button(0, GLFW_PRESS, 30, 40), button(0, GLFW_RELEASE, 30, 40)}) ==
        Frames{{"m(30,40)", "b+0"}, {"b-0"}});
  REQUIRE(t.cursor());
  CHECK(*t.cursor() == glm::vec2(30, 40));
  // A double click inside one frame: four frames, one change each.
  CHECK(frames(t, {button(0, GLFW_PRESS), button(0, GLFW_RELEASE), button(0, GLFW_PRESS), button(0, GLFW_RELEASE)}) ==
        Frames{{"b+0"}, {"b-0"}, {"b+0"}, {"b-0"}});
  // A press then a move (a drag begun in a frame): the press lands where the button
  // went down, the move the frame after.
  CHECK(frames(t, {button(0, GLFW_PRESS), move(31, 40), move(35, 40)}) == Frames{{"b+0"}, {"m(31,40)", "m(35,40)"}});
  CHECK(*t.cursor() == glm::vec2(35, 40));
  // A move to where the cursor is already is no move: it does not hold back the wheel.
  CHECK(frames(t, {button(0, GLFW_RELEASE), move(35, 40)}) == Frames{{"b-0", "m(35,40)"}});
  CHECK(frames(t, {move(35, 40), wheel(1), wheel(1)}) == Frames{{"m(35,40)", "w1", "w1"}});
  // A real move holds the wheel back, and the wheel a move or a button.
  CHECK(frames(t, {move(36, 40), wheel(1), move(37, 40), button(1, GLFW_PRESS)}) ==
        Frames{{"m(36,40)"}, {"w1"}, {"m(37,40)", "b+1"}});
  CHECK(t.button_down(1));
  CHECK(!t.button_down(0));
}

TEST_CASE("trickle: a click in a field, then typing: the keys and characters wait for the click's frame to pass",
          "[input]") {
  InputTrickle t;
  CHECK(frames(t, {button(0, GLFW_PRESS), press(GLFW_KEY_7), character('7')}, true) == Frames{{"b+0"}, {"+55", "'7'"}});
  // A key change, a character and a move: the move waits after either.
  CHECK(frames(t, {release(GLFW_KEY_7), move(1, 1)}) == Frames{{"-55"}, {"m(1,1)"}});
  CHECK(frames(t, {character('z'), move(2, 2)}) == Frames{{"'z'"}, {"m(2,2)"}});
  // A character waits after a button, a move or the wheel, in a text field or not.
  CHECK(frames(t, {button(0, GLFW_RELEASE), character('q')}) == Frames{{"b-0"}, {"'q'"}});
  CHECK(frames(t, {move(3, 3), character('r')}) == Frames{{"m(3,3)"}, {"'r'"}});
  CHECK(frames(t, {wheel(-1), character('s')}, true) == Frames{{"w-1"}, {"'s'"}});
}

TEST_CASE("trickle: a full queue drops the newest and counts them, and every frame takes at least one", "[input]") {
  InputTrickle t;
  // kCapacity taps' worth of one key's changes: each frame takes exactly one.
  for (std::size_t i = 0; i < InputTrickle::kCapacity; ++i) REQUIRE(t.push(i % 2 == 0 ? press(kA) : release(kA)));
  CHECK(!t.push(press(kB)));
  CHECK(t.dropped() == 1);
  for (std::size_t i = 0; i < InputTrickle::kCapacity; ++i) REQUIRE(t.next_frame(false).size() == 1);
  CHECK(t.waiting() == 0);
  CHECK(!t.key_down(kB));  // the dropped press never came
}
