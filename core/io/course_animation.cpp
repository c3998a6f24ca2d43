#include "core/io/course_animation.hpp"

#include <cstdio>

#include "core/io/course_frame_fields.hpp"
#include "core/io/line_reader.hpp"

namespace skinlab {

namespace {

// "# frame 12" -> true; "# fps 24" sets fps. Other comments say nothing.
enum class Comment { none, frame, fps };

Comment read_comment(const LineReader& r, std::string_view rest, float& fps) {
  Fields f(r, rest);
  const std::string_view word = f.token();
  if (word == "frame") {
    f.integer("frame number");
    f.expect_end("# frame K");
    return Comment::frame;
  }
  if (word == "fps") {
    fps = f.real("fps");
    if (!(fps > 0.0f)) throw r.error("fps must be more than 0");
    // A clip's keys must stay at times a player can reach and a frame count can hold.
    if (fps < 0.01f || fps > 10000.0f) {
      char why[64];
      std::snprintf(why, sizeof why, "fps %g is outside 0.01 to 10000", double(fps));
      throw r.error(why);
    }
    f.expect_end("# fps N");
    return Comment::fps;
  }
  return Comment::none;
}

}  // namespace

Clip read_course_animation(const std::string& path, int joint_count, const std::string& name, float default_fps) {
  const std::string text = read_text_file(path);
  Clip clip;
  clip.name = name;
  clip.fps = default_fps;
  clip.joint_count = joint_count;
  clip.keys.reserve(text.size() / 56);  // about 56 characters a line in the course's file
  const auto joints = static_cast<std::size_t>(joint_count);
  long block_line = 0;  // the last "# frame" line, 0 before the first
  long last_data_line = 0;
  LineReader r(path, text);
  while (r.next()) {
    std::string_view rest;
    const std::string_view word = first_word(r.line(), rest);
    if (word.empty()) continue;
    if (word[0] == '#') {
      if (word.size() > 1) rest = r.line().substr(r.line().find('#') + 1);  // "#frame 3"
      if (read_comment(r, rest, clip.fps) == Comment::frame) {
        if (clip.keys.size() % joints != 0)
          throw file_error(path, block_line ? block_line : r.number(),
                           "this frame has " + std::to_string(clip.keys.size() % joints) +
                               " lines, not one per joint (" + std::to_string(joint_count) + ")");
        block_line = r.number();
      }
      continue;
    }
    Fields f(r, r.line());
    const XyzQuaternion frame = read_xyz_quaternion(r, f, "x y z qx qy qz qw");
    clip.keys.push_back(RigidFrame{frame.rotation, frame.xyz});
    last_data_line = r.number();
  }
  if (clip.keys.empty()) throw file_error(path, r.number(), "no frames");
  if (clip.keys.size() % joints != 0) {
    if (block_line)
      throw file_error(path, block_line,
                       "this frame has " + std::to_string(clip.keys.size() % joints) + " lines, not one per joint (" +
                           std::to_string(joint_count) + ")");
    throw file_error(path, last_data_line,
                     std::to_string(clip.keys.size()) + " frame lines are not a multiple of the skeleton's " +
                         std::to_string(joint_count) + " joints");
  }
  return clip;
}

}  // namespace skinlab
