// The option table's uses (app/common/option_use.hpp), the parser reading a list of
// them (options.hpp), the usage line, --help and manual page written from the same
// list (help_text.hpp, man_page.hpp), and the viewer's own: what it accepts is what
// its help explains, with the defaults it really has.
#include <algorithm>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>

#include "app/common/help_text.hpp"
#include "app/common/man_page.hpp"
#include "app/common/options.hpp"
#include "app/viewer/shortcuts.hpp"
#include "app/viewer/viewer_args.hpp"
#include "app/viewer/viewer_manual.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

std::string message_of(const std::vector<std::string>& args) {
  try {
    parse_viewer_args(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A command line of three options: a group of two (one with a default), a
// required option, and a repeated one.
CommandHelp example() {
  return {"prog run",
          "[MODEL]",
          "runs the model",
          {{"MODEL", "the model"}},
          {OptionUse("--frame").in_group("pose"), OptionUse("--bind").in_group("pose"),
           OptionUse("--out").with_value("FILE.obj").as_required(), "--clip...",
           OptionUse("--size").with_default("64x48")}};
}

}  // namespace

TEST_CASE("help: a group is one bracket, its default said, required options last", "[help]") {
  const CommandHelp c = example();
  CHECK(usage_text(c) ==
        "usage: prog run [MODEL] [--frame F (default 0)|--bind] [--clip C...] [--size WxH] --out FILE.obj\n");
  const std::vector<std::string> lines = lines_of(help_text(c));
  REQUIRE(lines.size() == 11);
  CHECK(lines[2] == "Runs the model.");
  CHECK(lines[4] == "  MODEL                     the model");
  CHECK(lines[5].rfind("  --frame F                 the pose at frame F", 0) == 0);
  CHECK(lines[5].find("(default: 0)") != std::string::npos);
  CHECK(lines[7] == "  --out FILE.obj            the file written (required)");
  CHECK(lines[8].find("(repeatable)") != std::string::npos);
  CHECK(lines[9].find("(default: 64x48)") != std::string::npos);
  CHECK(lines[10] == "  -h, --help                this help");
  // A required group: parentheses, and each line names the others.
  const CommandHelp r{
      "prog",
      "",
      "x",
      {},
      {OptionUse("--joint").in_group("s").as_required(), OptionUse("--vertex").in_group("s").as_required()}};
  CHECK(usage_text(r) == "usage: prog (--joint JOINT|--vertex INDEX)\n");
  CHECK(help_text(r).find("(required, or --vertex)") != std::string::npos);
}

TEST_CASE("help: the usage wraps between words at 100 columns, under the first argument", "[help]") {
  const CommandHelp v = viewer_help();
  const std::vector<std::string> lines = lines_of(usage_text(v));
  REQUIRE(lines.size() > 2);
  for (const std::string& line : lines) CHECK(line.size() <= 100);
  for (std::size_t i = 1; i < lines.size(); ++i) CHECK(lines[i].rfind(std::string(15, ' ') + "[", 0) == 0);
  // The words, unwrapped, are the usage on one line.
  std::string joined;
  for (const std::string& line : lines)
    joined.append(joined.empty() ? "" : " ").append(line.substr(line.find_first_not_of(' ')));
  CHECK(joined + "\n" == usage_text(v, 100000));
}

TEST_CASE("parser: what a command's list says of its options", "[help][args]") {
  const std::vector<OptionUse> uses = example().options;
  const Options o = parse_options("run", {"m", "--out", "x.obj", "--clip", "a", "--clip=b"}, uses, 1);
  CHECK(o.get("--size") == "64x48");                 // the list's default
  CHECK(o.get("--frame") == "0");                    // the table's
  CHECK(o.get("--size", "fallback") == "fallback");  // one given by the code wins
  CHECK_FALSE(o.has("--size"));
  CHECK(o.repeated.at("--clip") == std::vector<std::string>{"a", "b"});
  CHECK_THROWS_WITH(parse_options("run", {}, uses, 1), "run: --out is required");
  const std::vector<OptionUse> subject = {OptionUse("--joint").in_group("s").as_required(),
                                          OptionUse("--vertex").in_group("s").as_required()};
  CHECK_THROWS_WITH(parse_options("inspect", {}, subject, 0), "inspect: give one of --joint or --vertex");
  CHECK(parse_options("inspect", {"--vertex", "3"}, subject, 0).get("--vertex") == "3");
  CHECK_THROWS_WITH(parse_options("run", {"--out", "x", "--bind=1"}, uses, 1), "run: --bind takes no value");
  CHECK_THROWS_WITH(parse_options("run", {"--out", "x", "--json"}, uses, 1), "run: unknown option --json");
  CHECK_THROWS_AS(OptionUse("--no-such-option").row(), std::logic_error);
}

TEST_CASE("viewer: every option its help lists is accepted, every other one of the table refused", "[help][args]") {
  const std::vector<OptionUse> uses = viewer_options();
  for (const OptionRow& row : option_table()) {
    INFO(row.name);
    std::vector<std::string> args = {row.name};
    if (row.takes_value()) args.push_back("1");
    const std::string m = message_of(args);
    const bool refused = m.rfind("unknown option " + row.name, 0) == 0;
    CHECK(refused == (find_use(uses, row.name) == nullptr));
  }
  // And the help has one line for each, the usage line names each.
  const std::string help = help_text(viewer_help());
  const std::string usage = usage_text(viewer_help());
  for (const OptionUse& u : uses) {
    INFO(u.name);
    CHECK(std::regex_search(help, std::regex("\n  (-h, )?" + u.name + "[ \n]")));
    CHECK(usage.find(u.name + (u.row().takes_value() ? " " : "]")) != std::string::npos);
  }
  CHECK(help.rfind("usage: skinlab [MODEL ...] ", 0) == 0);
  CHECK(help.find("skinlab-cli render") != std::string::npos);
}

TEST_CASE("viewer: the defaults its help states are the ones it starts with", "[help][args]") {
  const std::vector<OptionUse> uses = viewer_options();
  const auto declared = [&](const char* name) { return find_use(uses, name)->shown_default(); };
  const ViewerArgs none = parse_viewer_args({});
  const ViewerArgs size = parse_viewer_args({"--size", declared("--size")});
  CHECK((size.width == none.width && size.height == none.height));
  const ViewerArgs show = parse_viewer_args({"--show", declared("--show")});
  const gpu::DisplayOptions &a = show.view.display, &b = none.view.display;
  CHECK((a.mesh == b.mesh && a.skeleton == b.skeleton && a.ground == b.ground && a.texture == b.texture &&
         a.wireframe == b.wireframe && a.joint_axes == b.joint_axes && a.bind_ghost == b.bind_ghost &&
         a.colouring == b.colouring));
  CHECK((show.view.show_panel == none.view.show_panel && show.view.split == none.view.split &&
         show.view.show_comparison == none.view.show_comparison));
  CHECK(parse_viewer_args({"--skinning", declared("--skinning")}).view.display.skinning == b.skinning);
  CHECK(parse_viewer_args({"--method", declared("--method")}).view.display.method == b.method);
  CHECK(parse_viewer_args({"--cor-sigma", declared("--cor-sigma")}).view.cor_sigma == none.view.cor_sigma);
  CHECK(parse_viewer_args({"--weights", declared("--weights")}).cylinder.weights == none.cylinder.weights);
  CHECK(parse_viewer_args({"--band", declared("--band")}).cylinder.band == none.cylinder.band);
  const ViewerArgs split = parse_viewer_args({"--split-methods", declared("--split-methods")});
  CHECK((split.view.split_left == none.view.split_left && split.view.split_right == none.view.split_right));
  CHECK(declared("--frame").empty());  // without --frame it plays: no frame to name
}

TEST_CASE("manual: roff escaped, every option and every key of the viewer", "[help]") {
  CHECK(roff_escaped("--frame") == "\\-\\-frame");
  CHECK(roff_escaped("a\\b") == "a\\eb");
  CHECK(roff_escaped(".TH x\n'quote") == "\\&.TH x\n\\&'quote");
  const std::string page = viewer_manual();
  CHECK(page.rfind(".TH SKINLAB 1 ", 0) == 0);
  for (const char* section : {"NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS", "KEYS AND MOUSE", "EXIT STATUS", "FILES"})
    CHECK(page.find(std::string(".SH \"") + section + "\"") != std::string::npos);
  const auto term = [](std::string_view name) { return std::string(".TP\n\\fB").append(roff_escaped(name)) + "\\fR"; };
  for (const OptionUse& u : viewer_options()) {
    INFO(u.name);
    CHECK(page.find(u.name == "--help" ? term("-h") + ",\\ \\fB\\-\\-help\\fR" : term(u.name)) != std::string::npos);
  }
  for (const Shortcut& s : shortcuts())
    if (*s.keys) CHECK(page.find(term(s.keys) + "\n" + roff_escaped(s.does)) != std::string::npos);
  // Nothing but ASCII: man reads the page in any locale.
  CHECK(std::all_of(page.begin(), page.end(), [](char c) { return static_cast<unsigned char>(c) < 128; }));
}
