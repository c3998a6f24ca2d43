// The course's formats on small files written here: what a good set loads to, and
// for each kind of bad input, an error that names the file and the line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include "core/error.hpp"
#include "core/io/course_skeleton.hpp"
#include "core/io/line_reader.hpp"
#include "core/io/course_model.hpp"
#include "core/io/model_loader.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;
namespace fs = std::filesystem;

namespace {

// Two joints: the root, and joint 1 one unit above it (written translation first:
// identity rotation, so B_1 = (1, (0, 1, 0))). Four vertices, two triangles.
const std::map<std::string, std::string> kGood = {
    {"m.obj",
     "# two triangles\n"                         // 1
     "v 0 0 0\n"                                 // 2
     "v 1 0 0\n"                                 // 3
     "v 0 1 0\n"                                 // 4
     "v 1 1 0\n"                                 // 5
     "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"          // 6-9
     "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"  // 10-13
     "sk 0 1 0 0 0 0 0 0 0 0 0 0\n"              // 14
     "sk 0 0.5 1 0.5 0 0 0 0 0 0 0 0\n"          // 15
     "sk 1 1 0 0 0 0 0 0 0 0 0 0\n"              // 16
     "sk 1 2 0 0 0 0 0 0 0 0 0 0\n"              // 17: sums to 2
     "f 1/1/1 2/2/2 3/3/3\n"                     // 18
     "f 2/2/2 4/4/4 3/3/3\n"},                   // 19
    {"m.skeleton",
     "# bind pose\n"
     "-1 0 0 0 0 0 0 1\n"
     "0 0 1 0 0 0 0 2\n"},  // unnormalized identity
    {"m.animations",
     "# frame 0\n"                  // 1
     "0 0 0 0 0 0 1\n"              // 2
     "0 1 0 0 0 0 1\n"              // 3
     "# frame 1\n"                  // 4
     "0 0 0 0 0 0 1\n"              // 5
     "0 1 0 0 0 0.7071 0.7071\n"},  // 6
    {"m.names", "root\ntip\n"},
};

struct TempDir {
  test::ScratchDir scratch{"course"};
  const fs::path& path = scratch.path();
  std::string file(const std::string& name) const { return (path / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
  }
};

// The good set with `replaced` files swapped in (an empty map: the good set).
void write_set(const TempDir& dir, const std::map<std::string, std::string>& replaced = {}) {
  for (const auto& [name, text] : kGood) dir.write(name, replaced.count(name) ? replaced.at(name) : text);
}

Model load_dir(const TempDir& dir) {
  ModelRequest r;
  r.model = dir.path.string();
  return load_model(r);
}

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::string out;
  int n = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    ++n;
    const std::string l = text.substr(start, end - start);
    if (n != line) out += l + "\n";
    else if (!with.empty()) out += with + "\n";
    start = end + 1;
  }
  return out;
}

// Loading the set with `file` replaced by `text` fails with "DIR/file:LINE: ..."
// and a message holding `says`.
void require_error(const std::string& file, const std::string& text, long line, const std::string& says) {
  TempDir dir;
  write_set(dir, {{file, text}});
  const std::string where = dir.file(file) + ":" + std::to_string(line) + ": ";
  try {
    load_dir(dir);
    FAIL("loaded without error; expected " << where << "... " << says);
  } catch (const Error& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.rfind(where, 0) == 0);
    CHECK(message.find(says) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

const std::string& good(const char* name) { return kGood.at(name); }

}  // namespace

TEST_CASE("a good set of the course's files loads as written", "[course][format]") {
  TempDir dir;
  write_set(dir);
  const Model m = load_dir(dir);
  REQUIRE(m.mesh.vertex_count() == 4);
  REQUIRE(m.mesh.indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2});
  CHECK(m.mesh.positions[3] == glm::vec3(1, 1, 0));
  CHECK(m.mesh.uvs[1] == glm::vec2(1, 0));
  CHECK(m.mesh.normals[2] == glm::vec3(0, 0, 1));
  CHECK(m.skeleton.parents == std::vector<int>{-1, 0});
  CHECK(m.skeleton.names == std::vector<std::string>{"root", "tip"});
  // Translation first, then the (normalized) identity rotation: joint 1 at (0, 1, 0).
  CHECK(glm::length(m.bind_global[1].translation - glm::vec3(0, 1, 0)) < 1e-6f);
  CHECK(glm::length(m.bind_global[1].rotation) == Approx(1.0f));
  // Weights: rows normalized, the sums as written kept (1 and 2).
  CHECK(m.weights.weights[3 * 6] == Approx(1.0f));
  CHECK(m.weights.weights[1 * 6 + 1] == Approx(0.5f));
  CHECK(m.loaded_weight_sum_min == Approx(1.0f));
  CHECK(m.loaded_weight_sum_max == Approx(2.0f));
  REQUIRE(m.clips.size() == 1);
  CHECK(m.clips[0].name == "m");
  CHECK(m.clips[0].key_count() == 2);
  CHECK(m.clips[0].fps == 30.0f);
  // 0.7071 0.7071 normalized: 90 degrees about z.
  CHECK(rotation_angle_degrees(m.clips[0].key(1)[1].rotation) == Approx(90.0f).margin(1e-3));
  CHECK(m.texture_path.empty());
}

TEST_CASE("without a names file the joints are numbered", "[course][format]") {
  TempDir dir;
  write_set(dir);
  fs::remove(dir.path / "m.names");
  CHECK(load_dir(dir).skeleton.names == std::vector<std::string>{"joint0", "joint1"});
}

TEST_CASE("plain decimals are told finite without parsing them", "[course][format]") {
  for (const char* yes : {"1", "-3e-06", "+0.25", "1.", ".5", "9e37", "-0", "5.00025e-07", "1e-999"}) {
    INFO(yes);
    CHECK(is_plain_finite_number(yes));
  }
  float x = 1.0f;
  CHECK(parse_float("1e-999", x));
  CHECK(x == 0.0f);
  CHECK(parse_float("-2.5e+1", x));
  CHECK(x == -25.0f);
  // Anything else goes to the parser: not numbers, or perhaps not finite.
  for (const char* no : {"", "nan", "inf", "1e39", "1e38", "e5", "1e", ".", "+-1", "0x1", "1,5", "1e+1000"}) {
    INFO(no);
    CHECK_FALSE(is_plain_finite_number(no));
  }
}

TEST_CASE("a rotation written translation first is applied after it", "[course][format]") {
  // 90 degrees about z with t = (1, 0, 0): B x = q (x + t), so the joint sits at q t = (0, 1, 0).
  CourseSkeletonLine line;
  line.xyz = {1, 0, 0};
  line.rotation = axis_angle({0, 0, 1}, 90.0f);
  const RigidFrame b = course_bind_frame(line);
  CHECK(glm::length(b.translation - glm::vec3(0, 1, 0)) < 1e-6f);
  CHECK(glm::length(transform_point(b, {1, 0, 0}) - glm::vec3(0, 2, 0)) < 1e-6f);
  // And the inverse bind frame's translation is -t.
  CHECK(glm::length(inverse(b).translation - glm::vec3(-1, 0, 0)) < 1e-6f);
}

TEST_CASE("OBJ corners: quads become two triangles, equal values under other indices are one v", "[course][format]") {
  TempDir dir;
  std::string obj = replace_line(good("m.obj"), 19, "");
  obj = replace_line(obj, 18, "vt 0 0\nf 1/5/1 2/2/2 4/4/4 3/3/3");  // vt 5 has vt 1's value
  write_set(dir, {{"m.obj", obj}});
  const Model m = load_dir(dir);
  CHECK(m.mesh.indices == std::vector<std::uint32_t>{0, 1, 3, 0, 3, 2});
  CHECK(m.mesh.uvs[0] == glm::vec2(0, 0));
}

TEST_CASE("OBJ lines for objects, groups and materials are no obstacle", "[course][format]") {
  TempDir dir;
  std::string obj = replace_line(good("m.obj"), 1, "mtllib m.mtl\no cat\ng body\ns 1\nusemtl fur");
  write_set(dir, {{"m.obj", obj}});
  const Model m = load_dir(dir);
  CHECK(m.mesh.triangle_count() == 2);
}

TEST_CASE("OBJ corners may be relative, and may leave out vt", "[course][format]") {
  TempDir dir;
  std::string obj = replace_line(good("m.obj"), 19, "f -3//-3 -1//-1 -2//-2");  // v 2, 4, 3 and their vn
  write_set(dir, {{"m.obj", obj}});
  const Model m = load_dir(dir);
  CHECK(m.mesh.indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2});
  CHECK(m.mesh.uvs[3] == glm::vec2(0, 0));  // no corner gives v 4 a uv
  CHECK(m.mesh.uvs[1] == glm::vec2(1, 0));  // v 2's from the first face
}

TEST_CASE("OBJ corners without normals get the triangles' normals", "[course][format]") {
  TempDir dir;
  std::string obj = good("m.obj");
  for (int line = 13; line >= 10; --line) obj = replace_line(obj, line, "");  // no vn
  obj = replace_line(obj, 14, "f 1/1 2/2 3/3");                               // the two faces, now lines 14 and 15
  obj = replace_line(obj, 15, "f 2/2 4/4 3/3");
  write_set(dir, {{"m.obj", obj}});
  const Model m = load_dir(dir);
  for (const glm::vec3& n : m.mesh.normals) CHECK(glm::length(n - glm::vec3(0, 0, 1)) < 1e-6f);
}

TEST_CASE("bad OBJ files are reported at their line", "[course][format][errors]") {
  const std::string& obj = good("m.obj");
  SECTION("an sk joint beyond the skeleton") {
    require_error("m.obj", replace_line(obj, 16, "sk 2 1 0 0 0 0 0 0 0 0 0 0"), 16, "beyond the skeleton's 2 joints");
  }
  SECTION("a negative sk joint") {
    require_error("m.obj", replace_line(obj, 16, "sk -1 1 0 0 0 0 0 0 0 0 0 0"), 16, "beyond");
  }
  SECTION("fewer sk than v") { require_error("m.obj", replace_line(obj, 17, ""), 16, "3 sk lines for 4 v lines"); }
  SECTION("more sk than v") {
    require_error("m.obj", replace_line(obj, 17, "sk 1 1 0 0 0 0 0 0 0 0 0 0\nsk 1 1 0 0 0 0 0 0 0 0 0 0"), 18,
                  "5 sk lines for 4 v lines");
  }
  SECTION("an sk line short of a pair") {
    require_error("m.obj", replace_line(obj, 14, "sk 0 1 0 0 0 0 0 0 0 0 0"), 14, "missing sk weight");
  }
  SECTION("an sk line with a seventh pair") {
    require_error("m.obj", replace_line(obj, 14, "sk 0 1 0 0 0 0 0 0 0 0 0 0 0 0"), 14, "six joint/weight pairs");
  }
  SECTION("a negative weight") {
    require_error("m.obj", replace_line(obj, 14, "sk 0 1 1 -0.5 0 0 0 0 0 0 0 0"), 14, "negative");
  }
  SECTION("weights summing to 0") {
    require_error("m.obj", replace_line(obj, 14, "sk 0 0 0 0 0 0 0 0 0 0 0 0"), 14, "sum to 0");
  }
  SECTION("a non-number in v") {
    require_error("m.obj", replace_line(obj, 3, "v 1 abc 0"), 3, "'abc' is not a number");
  }
  SECTION("a number with trailing junk") {
    require_error("m.obj", replace_line(obj, 3, "v 1 0x 0"), 3, "not a number");
  }
  SECTION("NaN in v") { require_error("m.obj", replace_line(obj, 4, "v 0 nan 0"), 4, "not a finite number"); }
  SECTION("infinity in vn") { require_error("m.obj", replace_line(obj, 11, "vn 0 0 inf"), 11, "not a finite number"); }
  SECTION("beyond float's range") {
    require_error("m.obj", replace_line(obj, 2, "v 1e39 0 0"), 2, "not a finite number");
  }
  SECTION("NaN in an sk weight") {
    require_error("m.obj", replace_line(obj, 15, "sk 0 nan 1 0.5 0 0 0 0 0 0 0 0"), 15, "not a finite number");
  }
  SECTION("a v with two numbers") { require_error("m.obj", replace_line(obj, 2, "v 0 0"), 2, "too few numbers"); }
  SECTION("a face beyond the vertices") {
    require_error("m.obj", replace_line(obj, 19, "f 2/2/2 5/4/4 3/3/3"), 19,
                  "refers to v 5 but the file has 4 v lines");
  }
  SECTION("a face index that 32 bits would wrap to 2") {
    require_error("m.obj", replace_line(obj, 18, "f 1/1/1 4294967298/2/2 3/3/3"), 18,
                  "v index 4294967298 is beyond the largest index an OBJ reader keeps (2147483647)");
  }
  SECTION("a face index just past INT_MAX") {
    require_error("m.obj", replace_line(obj, 19, "f 2/2/2 4/4/4 3/2147483648/3"), 19, "vt index 2147483648 is beyond");
  }
  SECTION("a relative index below -INT_MAX") {
    require_error("m.obj", replace_line(obj, 19, "f 2/2/2 4/4/4 3/3/-2147483648"), 19,
                  "vn index -2147483648 is beyond");
  }
  SECTION("a face index above the file's v lines, before any is indexed") {
    // A face ahead of the v lines it names is valid OBJ; one naming a v the file never has is not.
    require_error("m.obj", "f 1 2 7\n" + obj, 1, "corner 3 refers to v 7 but the file has 4 v lines");
  }
  SECTION("a relative face index before the start") {
    require_error("m.obj", replace_line(obj, 19, "f -5 -1 -2"), 19,
                  "relative index -5 reaches before the first v (4 so far)");
  }
  SECTION("a relative vt index before the start") {
    require_error("m.obj", replace_line(obj, 19, "f -1/-5/1 -2/-1/2 -3/-2/3"), 19, "before the first vt");
  }
  SECTION("a face beyond the vt") {
    require_error("m.obj", replace_line(obj, 18, "f 1/9/1 2/2/2 3/3/3"), 18, "refers to vt 9");
  }
  SECTION("a face beyond the vn") {
    require_error("m.obj", replace_line(obj, 18, "f 1/1/7 2/2/2 3/3/3"), 18, "refers to vn 7");
  }
  SECTION("a zero face index") {
    require_error("m.obj", replace_line(obj, 18, "f 0/1/1 2/2/2 3/3/3"), 18, "non-zero integer");
  }
  SECTION("a non-number face index") {
    require_error("m.obj", replace_line(obj, 18, "f 1/1/1 x/2/2 3/3/3"), 18, "non-zero integer");
  }
  SECTION("a face of two corners") {
    require_error("m.obj", replace_line(obj, 18, "f 1/1/1 2/2/2"), 18, "at least 3 corners");
  }
  SECTION("two uvs for one v") {
    require_error("m.obj", replace_line(obj, 19, "f 2/3/2 4/4/4 3/3/3"), 19, "one uv per v");
  }
  SECTION("two normals for one v") {
    const std::string tilted = replace_line(obj, 13, "vn 0 1 0");
    require_error("m.obj", replace_line(tilted, 19, "f 2/2/4 4/4/4 3/3/3"), 19, "one normal per v");
  }
  SECTION("an empty file") { require_error("m.obj", "", 1, "empty"); }
  SECTION("a file cut inside a line") { require_error("m.obj", obj.substr(0, obj.size() - 5), 19, "truncated"); }
  SECTION("a file cut before its faces") {
    const std::string cut = obj.substr(0, obj.find("f 1/1/1"));
    require_error("m.obj", cut, 17, "no f lines");
  }
  SECTION("a file cut inside its sk lines") {
    const std::string cut = obj.substr(0, obj.find("sk 1 1"));
    require_error("m.obj", cut, 15, "2 sk lines for 4 v lines");
  }
  SECTION("no sk lines") {
    std::string no_sk = obj;
    for (int line = 17; line >= 14; --line) no_sk = replace_line(no_sk, line, "");
    require_error("m.obj", no_sk, 15, "no sk lines");
  }
}

TEST_CASE("bad skeleton files are reported at their line", "[course][format][errors]") {
  const std::string& s = good("m.skeleton");
  SECTION("a parent that is the joint itself") {
    require_error("m.skeleton", replace_line(s, 3, "1 0 1 0 0 0 0 1"), 3, "neither -1 (a root) nor an earlier joint");
  }
  SECTION("a parent that comes later") {
    require_error("m.skeleton", replace_line(s, 3, "4 0 1 0 0 0 0 1"), 3, "earlier joint");
  }
  SECTION("a parent below -1") {
    require_error("m.skeleton", replace_line(s, 2, "-2 0 0 0 0 0 0 1"), 2, "earlier joint");
  }
  SECTION("a zero-length quaternion") {
    require_error("m.skeleton", replace_line(s, 3, "0 0 1 0 0 0 0 0"), 3, "zero length");
  }
  SECTION("a NaN") { require_error("m.skeleton", replace_line(s, 3, "0 0 nan 0 0 0 0 1"), 3, "not a finite number"); }
  SECTION("a non-number") { require_error("m.skeleton", replace_line(s, 3, "0 0 1 0 0 zero 0 1"), 3, "not a number"); }
  SECTION("a parent that is not an integer") {
    require_error("m.skeleton", replace_line(s, 3, "0.5 0 1 0 0 0 0 1"), 3, "not an integer");
  }
  SECTION("a line short of qw") { require_error("m.skeleton", replace_line(s, 3, "0 0 1 0 0 0 0"), 3, "missing qw"); }
  SECTION("a line with too many numbers") {
    require_error("m.skeleton", replace_line(s, 3, "0 0 1 0 0 0 0 1 5"), 3, "parent x y z qx qy qz qw");
  }
  SECTION("an empty file") { require_error("m.skeleton", "", 1, "empty"); }
  SECTION("only comments") { require_error("m.skeleton", "# nothing\n", 1, "no joints"); }
  SECTION("a file cut inside a line") { require_error("m.skeleton", s.substr(0, s.size() - 3), 3, "truncated"); }
}

TEST_CASE("a skeleton one joint short makes the OBJ's sk joints fail at their line", "[course][format][errors]") {
  TempDir dir;
  write_set(dir, {{"m.skeleton", "-1 0 0 0 0 0 0 1\n"}, {"m.names", "root\n"}});
  const std::string where = dir.file("m.obj") + ":15: ";
  try {
    load_dir(dir);
    FAIL("loaded");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).rfind(where, 0) == 0);
  }
}

TEST_CASE("bad animation files are reported at their line", "[course][format][errors]") {
  const std::string& a = good("m.animations");
  SECTION("a frame short of a joint") {
    require_error("m.animations", replace_line(a, 3, ""), 1, "this frame has 1 lines, not one per joint (2)");
  }
  SECTION("the last frame short of a joint") {
    require_error("m.animations", replace_line(a, 6, ""), 4, "this frame has 1 lines");
  }
  SECTION("no headers and a line count not a multiple of the joints") {
    require_error("m.animations", "0 0 0 0 0 0 1\n0 1 0 0 0 0 1\n0 0 0 0 0 0 1\n", 3,
                  "3 frame lines are not a multiple of the skeleton's 2 joints");
  }
  SECTION("a zero-length quaternion") {
    require_error("m.animations", replace_line(a, 5, "0 0 0 0 0 0 0"), 5, "zero length");
  }
  SECTION("an infinite translation") {
    require_error("m.animations", replace_line(a, 6, "0 -inf 0 0 0 0 1"), 6, "not a finite number");
  }
  SECTION("a non-number") {
    require_error("m.animations", replace_line(a, 6, "0 1 0 0 0 0.7071 one"), 6, "'one' is not a number");
  }
  SECTION("a bad fps") { require_error("m.animations", "# fps 0\n" + a, 1, "fps must be more than 0"); }
  SECTION("an fps that is not a number") { require_error("m.animations", "# fps fast\n" + a, 1, "not a number"); }
  SECTION("a frame header without its number") {
    require_error("m.animations", replace_line(a, 4, "# frame"), 4, "missing frame number");
  }
  SECTION("an empty file") { require_error("m.animations", "", 1, "empty"); }
  SECTION("only comments") { require_error("m.animations", "# frame 0\n", 1, "no frames"); }
  SECTION("a file cut inside a line") { require_error("m.animations", a.substr(0, a.size() - 4), 6, "truncated"); }
}

TEST_CASE("bad names files are reported at their line", "[course][format][errors]") {
  SECTION("too many") { require_error("m.names", "root\ntip\nextra\n", 3, "more names than the skeleton's 2 joints"); }
  SECTION("too few") { require_error("m.names", "root\n", 1, "1 names for the skeleton's 2 joints"); }
  SECTION("twice the same") { require_error("m.names", "root\nroot\n", 2, "given twice"); }
  SECTION("an empty name") { require_error("m.names", "root\n\ntip\n", 2, "empty joint name"); }
}

TEST_CASE("a directory's clips are named by their files, walk first, with their fps", "[course][format]") {
  TempDir dir;
  write_set(dir);
  const std::string& a = good("m.animations");
  dir.write("sit.animations", a);
  dir.write("walk.animations", "# fps 24\n" + a);
  dir.write("blink.animations", a);
  const Model m = load_dir(dir);
  REQUIRE(m.clips.size() == 4);
  CHECK(m.clips[0].name == "walk");
  CHECK(m.clips[0].fps == 24.0f);
  CHECK(m.clips[1].name == "blink");
  CHECK(m.clips[2].name == "m");
  CHECK(m.clips[3].name == "sit");
  CHECK(m.clips[3].fps == 30.0f);
}

TEST_CASE("explicit files take the place of the directory's", "[course][format]") {
  TempDir dir;
  write_set(dir);
  dir.write("other.animations", "0 0 0 0 0 0 1\n0 2 0 0 0 0 1\n");
  dir.write("other.names", "a\nb\n");
  ModelRequest r;
  r.model = dir.path.string();
  r.animation = dir.file("other.animations");
  r.names = dir.file("other.names");
  {
    const Model m = load_model(r);
    REQUIRE(m.clips.size() == 1);
    CHECK(m.clips[0].name == "other");
    CHECK(m.clips[0].key_count() == 1);
    CHECK(m.skeleton.names[1] == "b");
  }
  // Without a directory: the files alone, the rest found beside the mesh.
  ModelRequest files;
  files.model.clear();
  files.mesh = dir.file("m.obj");
  files.skeleton = dir.file("m.skeleton");
  files.names = dir.file("m.names");
  files.animation = dir.file("m.animations");
  const Model m = load_model(files);
  CHECK(m.clips.size() == 1);
  CHECK(m.clips[0].name == "m");
  CHECK(m.skeleton.names[1] == "tip");
}

TEST_CASE("a directory's ambiguous or missing files are reported", "[course][format][errors]") {
  TempDir dir;
  write_set(dir);
  auto message = [&] {
    try {
      load_dir(dir);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  SECTION("two meshes") {
    dir.write("n.obj", good("m.obj"));
    CHECK(message().find("several *.obj files (m.obj, n.obj): name one with --mesh") != std::string::npos);
  }
  SECTION("no skeleton") {
    fs::remove(dir.path / "m.skeleton");
    CHECK(message().find("no *.skeleton file") != std::string::npos);
  }
  SECTION("a texture that is not a PNG") {
    dir.write("m.png", "not a picture\n");
    CHECK(message().find("m.png: the texture is not a PNG image") != std::string::npos);
  }
  SECTION("a PNG signature alone is refused, with the decoder's reason") {
    // Measured (stbi_info) when the model loads, not first when it is drawn.
    dir.write("m.png", std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string m = message();
    CHECK(m.find("m.png: cannot read the texture (") != std::string::npos);
    CHECK(m.find("()") == std::string::npos);
  }
  SECTION("a real PNG is taken as the texture") {
    // 1 x 1 RGBA, 70 bytes, written by zlib and struct by hand.
    static const char png[] =
        "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01"
        "\x08\x06\x00\x00\x00\x1f\x15\xc4\x89\x00\x00\x00\x0d\x49\x44\x41\x54\x78\x9c\x63\xf8\xdf\xc0\xf0"
        "\x1f\x00\x06\x80\x02\x7f\x10\x4c\x1b\xe1\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
    dir.write("m.png", std::string(png, sizeof png - 1));
    CHECK(message() == "loaded");
    CHECK(load_dir(dir).texture_path == dir.file("m.png"));
  }
}
