#include "core/timeline_script.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace skinlab {

namespace {

constexpr const char* kCommands = "play, crossfade, blink, layer, speed, loop, seek, pause, resume, end";

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

struct LineParser {
  const std::string& file;
  int line;

  [[noreturn]] void fail(const std::string& message) const { throw file_error(file, line, message); }

  double number(std::string_view word, const char* what) const {
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(x))
      fail(std::string(what) + " '" + std::string(word) + "' is not a finite number");
    return x;
  }

  double non_negative(std::string_view word, const char* what) const {
    const double x = number(word, what);
    if (x < 0.0) fail(std::string(what) + " " + std::string(word) + " is negative");
    return x;
  }

  void arity(const std::vector<std::string_view>& args, std::size_t low, std::size_t high, const char* usage) const {
    if (args.size() < low || args.size() > high) fail(std::string("expected '") + usage + "'");
  }
};

}  // namespace

TimelineScript parse_timeline_text(std::string_view text, const std::string& file) {
  TimelineScript script;
  script.file = file;
  double previous = 0.0;
  int previous_line = 0;
  int line_number = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> words = split_words(line);
    if (words.empty()) continue;
    const LineParser p{file, line_number};
    for (std::string_view w : words)
      for (char c : w)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f)
          p.fail("control character in the line");

    if (words[0] == "end") {
      p.arity(words, 2, 2, "end SECONDS");
      if (script.end) p.fail("a second 'end' (the first is on line " + std::to_string(script.end_line) + ")");
      script.end = p.non_negative(words[1], "end time");
      script.end_line = line_number;
      continue;
    }

    TimelineEvent e;
    e.line = line_number;
    e.time = previous;  // a line without `at` happens with the line before it
    std::size_t at = 0;
    if (words[0] == "at") {
      if (words.size() < 3) p.fail("expected 'at SECONDS COMMAND ...'");
      e.time = p.non_negative(words[1], "time");
      if (e.time < previous)
        p.fail("time " + std::string(words[1]) + " is before the time of line " + std::to_string(previous_line) +
               " (times must not decrease)");
      at = 2;
    }
    const std::string_view command = words[at];
    const std::vector<std::string_view> args(words.begin() + static_cast<std::ptrdiff_t>(at + 1), words.end());
    if (command == "play") {
      p.arity(args, 1, 1, "play CLIP");
      e.command = TimelineCommand::play;
      e.clip = args[0];
    } else if (command == "crossfade") {
      p.arity(args, 2, 3, "crossfade CLIP SECONDS [EASING]");
      e.command = TimelineCommand::crossfade;
      e.clip = args[0];
      e.value = p.non_negative(args[1], "crossfade duration");
      if (args.size() == 3) {
        const auto easing = parse_easing(args[2]);
        if (!easing) p.fail("unknown easing '" + std::string(args[2]) + "' (expected " + easing_names() + ")");
        e.easing = *easing;
      }
    } else if (command == "blink") {
      p.arity(args, 0, 0, "blink");
      e.command = TimelineCommand::blink;
    } else if (command == "layer") {
      p.arity(args, 1, 2, "layer CLIP [WEIGHT]");
      e.command = TimelineCommand::layer;
      e.clip = args[0];
      e.value = 1.0;
      if (args.size() == 2) {
        e.value = p.number(args[1], "layer weight");
        if (e.value < 0.0 || e.value > 1.0) p.fail("layer weight " + std::string(args[1]) + " is outside [0, 1]");
      }
    } else if (command == "speed") {
      p.arity(args, 1, 1, "speed FACTOR");
      e.command = TimelineCommand::speed;
      e.value = p.number(args[0], "speed");
    } else if (command == "loop") {
      p.arity(args, 1, 1, "loop loop|ping-pong|clamp");
      const auto mode = parse_loop_mode(args[0]);
      if (!mode) p.fail("unknown loop mode '" + std::string(args[0]) + "' (expected loop, ping-pong or clamp)");
      e.command = TimelineCommand::loop;
      e.mode = *mode;
    } else if (command == "seek") {
      p.arity(args, 1, 2, "seek SECONDS' or 'seek frame FRAME");
      if (args.size() == 2) {
        if (args[0] != "frame") p.fail("expected 'seek SECONDS' or 'seek frame FRAME'");
        e.command = TimelineCommand::seek_frame;
        e.value = p.number(args[1], "frame");
      } else {
        e.command = TimelineCommand::seek;
        e.value = p.number(args[0], "seek time");
      }
    } else if (command == "pause" || command == "resume") {
      p.arity(args, 0, 0, command == "pause" ? "pause" : "resume");
      e.command = command == "pause" ? TimelineCommand::pause : TimelineCommand::resume;
    } else {
      p.fail("unknown command '" + std::string(command) + "' (expected " + kCommands + ")");
    }
    previous = e.time;
    previous_line = line_number;
    script.events.push_back(std::move(e));
  }
  if (script.end) {
    for (const TimelineEvent& e : script.events)
      if (e.time > *script.end)
        throw file_error(file, e.line, "this event comes after the script's end (line " +
                                           std::to_string(script.end_line) + ")");
  }
  return script;
}

TimelineScript parse_timeline_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the script");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read the script");
  return parse_timeline_text(text.str(), path);
}

void bind_timeline(TimelineScript& script, const Model& model, const BlinkRig* blink) {
  for (TimelineEvent& e : script.events) {
    if (e.command == TimelineCommand::blink && (!blink || blink->empty()))
      throw file_error(script.file, e.line,
                       model.name + " cannot blink" +
                           (blink && !blink->why_empty.empty() ? " (" + blink->why_empty + ")" : std::string()));
    if (e.clip.empty()) continue;
    e.clip_index = model.find_clip(e.clip);
    if (e.clip_index < 0) {
      std::string names;
      for (const Clip& clip : model.clips) names += (names.empty() ? "" : ", ") + clip.name;
      throw file_error(script.file, e.line,
                       model.name + " has no clip '" + e.clip + "' (" +
                           (names.empty() ? std::string("it has none") : "it has " + names) + ")");
    }
  }
}

double timeline_duration(const TimelineScript& script, const Model& model) {
  if (script.end) return *script.end;
  int clip = model.clips.empty() ? -1 : 0;
  double speed = 1.0;
  bool playing = true;
  LoopMode mode = LoopMode::loop;
  double last = 0.0;
  double busy_until = 0.0;  // the end of the last fade or layer
  for (const TimelineEvent& e : script.events) {
    last = e.time;
    switch (e.command) {
      case TimelineCommand::play: clip = e.clip_index; break;
      case TimelineCommand::crossfade:
        clip = e.clip_index;
        if (playing && speed != 0.0) busy_until = std::max(busy_until, e.time + e.value / std::abs(speed));
        break;
      case TimelineCommand::blink:
        busy_until = std::max(busy_until, e.time + kBlinkSeconds);
        break;
      case TimelineCommand::layer:
        if (e.clip_index >= 0)
          busy_until = std::max(busy_until, e.time + model.clips[static_cast<std::size_t>(e.clip_index)].duration());
        break;
      case TimelineCommand::speed: speed = e.value; break;
      case TimelineCommand::loop: mode = e.mode; break;
      case TimelineCommand::seek:
      case TimelineCommand::seek_frame: break;
      case TimelineCommand::pause: playing = false; break;
      case TimelineCommand::resume: playing = true; break;
    }
  }
  double length = 0.0;
  if (clip >= 0 && playing && speed != 0.0)
    length = clip_period(model.clips[static_cast<std::size_t>(clip)], mode) / std::abs(speed);
  return std::max(last + length, busy_until);
}

long timeline_frame_count(double duration, double fps) {
  if (!(fps > 0.0) || !(duration >= 0.0)) return 1;
  return static_cast<long>(std::floor(duration * fps + 1e-6)) + 1;
}

std::string timeline_frame_name(long index, long count) {
  std::string digits = std::to_string(index);
  std::size_t width = std::max<std::size_t>(4, std::to_string(std::max(0L, count - 1)).size());
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return "frame_" + digits + ".png";
}

Timeline::Timeline(const Model& model, const TimelineScript& script, const BlinkRig* blink)
    : script_(&script), blink_(blink ? *blink : BlinkRig{}), player_(model), duration_(timeline_duration(script, model)) {}

void Timeline::apply(const TimelineEvent& e) {
  switch (e.command) {
    case TimelineCommand::play: player_.play(e.clip_index); break;
    case TimelineCommand::crossfade: player_.crossfade(e.clip_index, e.value, e.easing); break;
    case TimelineCommand::blink:
      player_.blink(blink_);  // an empty rig: bind_timeline has refused the script
      break;
    case TimelineCommand::layer: player_.add_clip_layer(e.clip_index, static_cast<float>(e.value)); break;
    case TimelineCommand::speed: player_.set_speed(e.value); break;
    case TimelineCommand::loop: player_.set_loop_mode(e.mode); break;
    case TimelineCommand::seek: player_.seek(e.value); break;
    case TimelineCommand::seek_frame: player_.seek_frame(e.value); break;
    case TimelineCommand::pause: player_.set_playing(false); break;
    case TimelineCommand::resume: player_.set_playing(true); break;
  }
}

void Timeline::replay(double seconds) {
  player_.reset();
  for (const TimelineEvent& e : script_->events) {
    if (e.time > seconds) break;
    player_.advance_to(e.time);
    apply(e);
  }
  player_.advance_to(seconds);
}

void Timeline::evaluate(double seconds, Pose& pose) {
  replay(seconds);
  player_.evaluate(pose);
}

}  // namespace skinlab
