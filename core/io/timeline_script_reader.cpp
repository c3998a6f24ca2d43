#include "core/io/timeline_script_reader.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/io/line_reader.hpp"
#include "core/io/read_file.hpp"

namespace skinlab {

namespace {

constexpr double kMaxScriptSeconds = 1e6;  // about 11.6 days
constexpr const char* kCommands = "play, crossfade, blink, layer, speed, loop, seek, pause, resume, end";

// The words of one line, comments ('#' to the end) left out; a control character
// anywhere in them is an error.
std::vector<std::string_view> words_of(const LineReader& reader) {
  std::string_view line = reader.line();
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  for (const char c : line)  // tabs and carriage returns separate words like spaces
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || static_cast<unsigned char>(c) == 0x7f)
      throw reader.error("control character in the line");
  std::vector<std::string_view> words;
  std::string_view rest;
  for (std::string_view w = first_word(line, rest); !w.empty(); w = first_word(rest, rest)) words.push_back(w);
  return words;
}

// Numbers in double (script clocks run long) with the messages of the format.
struct Numbers {
  const LineReader& reader;

  double number(std::string_view word, const char* what) const {
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(x))
      throw reader.error(std::string(what) + " '" + std::string(word) + "' is not a finite number");
    return x;
  }

  // A time or a duration: from 0 up to what a script may last, so that the frame
  // count and the clock stay far inside double's and long's range.
  double non_negative(std::string_view word, const char* what) const {
    const double x = number(word, what);
    if (x < 0.0) throw reader.error(std::string(what) + " " + std::string(word) + " is negative");
    if (x > kMaxScriptSeconds)
      throw reader.error(std::string(what) + " " + std::string(word) + " is beyond the " +
                         std::to_string(static_cast<long>(kMaxScriptSeconds)) + " s a script may last");
    return x;
  }

  // A speed factor: 0 (stopped) or between 1/1000 and 1000 in size, either sign.
  double speed(std::string_view word) const {
    const double x = number(word, "speed");
    if (x != 0.0 && !(std::fabs(x) >= 1e-3 && std::fabs(x) <= 1e3))
      throw reader.error("speed " + std::string(word) + " is outside 0.001 to 1000 in size (or 0 to stop)");
    return x;
  }

  // A seek target (seconds or a frame), bounded like the times.
  double seek_target(std::string_view word, const char* what) const {
    const double x = number(word, what);
    if (std::fabs(x) > kMaxScriptSeconds * 1000.0)
      throw reader.error(std::string(what) + " " + std::string(word) + " is out of range");
    return x;
  }

  void arity(const std::vector<std::string_view>& args, std::size_t low, std::size_t high, const char* usage) const {
    if (args.size() < low || args.size() > high) throw reader.error(std::string("expected '") + usage + "'");
  }
};

void read_crossfade(const Numbers& n, const std::vector<std::string_view>& args, TimelineEvent& e) {
  n.arity(args, 2, 3, "crossfade CLIP SECONDS [EASING]");
  e.command = TimelineCommand::crossfade;
  e.clip = args[0];
  e.value = n.non_negative(args[1], "crossfade duration");
  if (args.size() == 3) {
    const auto easing = parse_easing(args[2]);
    if (!easing)
      throw n.reader.error("unknown easing '" + std::string(args[2]) + "' (expected " + easing_names() + ")");
    e.easing = *easing;
  }
}

void read_layer(const Numbers& n, const std::vector<std::string_view>& args, TimelineEvent& e) {
  n.arity(args, 1, 2, "layer CLIP [WEIGHT]");
  e.command = TimelineCommand::layer;
  e.clip = args[0];
  e.value = 1.0;
  if (args.size() == 2) {
    e.value = n.number(args[1], "layer weight");
    if (e.value < 0.0 || e.value > 1.0)
      throw n.reader.error("layer weight " + std::string(args[1]) + " is outside [0, 1]");
  }
}

void read_loop(const Numbers& n, const std::vector<std::string_view>& args, TimelineEvent& e) {
  n.arity(args, 1, 1, "loop loop|ping-pong|clamp");
  const auto mode = parse_loop_mode(args[0]);
  if (!mode)
    throw n.reader.error("unknown loop mode '" + std::string(args[0]) + "' (expected loop, ping-pong or clamp)");
  e.command = TimelineCommand::loop;
  e.mode = *mode;
}

void read_seek(const Numbers& n, const std::vector<std::string_view>& args, TimelineEvent& e) {
  n.arity(args, 1, 2, "seek SECONDS' or 'seek frame FRAME");
  if (args.size() == 2) {
    if (args[0] != "frame") throw n.reader.error("expected 'seek SECONDS' or 'seek frame FRAME'");
    e.command = TimelineCommand::seek_frame;
    e.value = n.seek_target(args[1], "frame");
  } else {
    e.command = TimelineCommand::seek;
    e.value = n.seek_target(args[0], "seek time");
  }
}

// The command and its arguments into `e` (whose time is already set).
void read_command(const Numbers& n, std::string_view command, const std::vector<std::string_view>& args,
                  TimelineEvent& e) {
  if (command == "play") {
    n.arity(args, 1, 1, "play CLIP");
    e.command = TimelineCommand::play;
    e.clip = args[0];
  } else if (command == "crossfade") {
    read_crossfade(n, args, e);
  } else if (command == "blink") {
    n.arity(args, 0, 0, "blink");
    e.command = TimelineCommand::blink;
  } else if (command == "layer") {
    read_layer(n, args, e);
  } else if (command == "speed") {
    n.arity(args, 1, 1, "speed FACTOR");
    e.command = TimelineCommand::speed;
    e.value = n.speed(args[0]);
  } else if (command == "loop") {
    read_loop(n, args, e);
  } else if (command == "seek") {
    read_seek(n, args, e);
  } else if (command == "pause" || command == "resume") {
    n.arity(args, 0, 0, command == "pause" ? "pause" : "resume");
    e.command = command == "pause" ? TimelineCommand::pause : TimelineCommand::resume;
  } else {
    throw n.reader.error("unknown command '" + std::string(command) + "' (expected " + kCommands + ")");
  }
}

void read_end(const Numbers& n, const std::vector<std::string_view>& words, TimelineScript& script) {
  n.arity(words, 2, 2, "end SECONDS");
  if (script.end) throw n.reader.error("a second 'end' (the first is on line " + std::to_string(script.end_line) + ")");
  script.end = n.non_negative(words[1], "end time");
  script.end_line = static_cast<int>(n.reader.number());
}

// One event line: "[at SECONDS] COMMAND ARGS"; a line without `at` happens with
// the line before it (`previous` is that line's event, or null).
TimelineEvent read_event(const Numbers& n, const std::vector<std::string_view>& words, const TimelineEvent* previous) {
  TimelineEvent e;
  e.line = static_cast<int>(n.reader.number());
  e.time = previous ? previous->time : 0.0;
  std::size_t at = 0;
  if (words[0] == "at") {
    if (words.size() < 3) throw n.reader.error("expected 'at SECONDS COMMAND ...'");
    e.time = n.non_negative(words[1], "time");
    if (previous && e.time < previous->time)
      throw n.reader.error("time " + std::string(words[1]) + " is before the time of line " +
                           std::to_string(previous->line) + " (times must not decrease)");
    at = 2;
  }
  const std::vector<std::string_view> args(words.begin() + static_cast<std::ptrdiff_t>(at + 1), words.end());
  read_command(n, words[at], args, e);
  return e;
}

}  // namespace

TimelineScript parse_timeline_text(std::string_view text, const std::string& file) {
  TimelineScript script;
  script.file = file;
  LineReader reader(file, without_bom(text));
  const Numbers numbers{reader};
  while (reader.next()) {
    const std::vector<std::string_view> words = words_of(reader);
    if (words.empty()) continue;
    if (words[0] == "end") {
      read_end(numbers, words, script);
      continue;
    }
    script.events.push_back(read_event(numbers, words, script.events.empty() ? nullptr : &script.events.back()));
  }
  if (script.end) {
    for (const TimelineEvent& e : script.events)
      if (e.time > *script.end)
        throw file_error(file, e.line,
                         "this event comes after the script's end (line " + std::to_string(script.end_line) + ")");
  }
  return script;
}

TimelineScript parse_timeline_file(const std::string& path) {
  return parse_timeline_text(read_file(path, "script"), path);
}

}  // namespace skinlab
