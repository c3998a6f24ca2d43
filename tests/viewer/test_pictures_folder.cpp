// Where S saves: user-dirs.dirs read as the shell that xdg-user-dir is reads it (the
// file's own examples, quoting, the last line winning), the path built in that folder.
#include <sstream>

#include <catch2/catch.hpp>

#include "app/viewer/pictures_folder.hpp"
#include "app/viewer/screenshot.hpp"

using namespace skinlab::viewer;

namespace {
std::optional<std::string> pictures(const std::string& text) {
  std::istringstream in(text);
  return user_dir_of(in, "PICTURES", "/home/ana");
}
}  // namespace

TEST_CASE("user-dirs.dirs: XDG_PICTURES_DIR as the shell reads it", "[screenshot]") {
  // As xdg-user-dirs-update writes the file.
  CHECK(pictures("# This file is written by xdg-user-dirs-update\n"
                 "XDG_DESKTOP_DIR=\"$HOME/Desktop\"\n"
                 "XDG_PICTURES_DIR=\"$HOME/Pictures\"\n") == "/home/ana/Pictures");
  CHECK(pictures("XDG_PICTURES_DIR=\"/data/photos\"\n") == "/data/photos");
  CHECK(pictures("XDG_PICTURES_DIR=\"${HOME}/Images\"\n") == "/home/ana/Images");
  CHECK(pictures("XDG_PICTURES_DIR=\"$HOME/My \\\"best\\\" \\$pics\"\n") == "/home/ana/My \"best\" $pics");
  CHECK(pictures("XDG_PICTURES_DIR=$HOME/Bilder\n") == "/home/ana/Bilder");                            // unquoted
  CHECK(pictures("  XDG_PICTURES_DIR=\"$HOME/a\"\nXDG_PICTURES_DIR=\"$HOME/b\"\n") == "/home/ana/b");  // the last
  // Not set: a comment, another folder, a relative path.
  CHECK(!pictures("# XDG_PICTURES_DIR=\"$HOME/Pictures\"\n"));
  CHECK(!pictures("XDG_MUSIC_DIR=\"$HOME/Music\"\n"));
  CHECK(!pictures("XDG_PICTURES_DIR=\"Pictures\"\n"));
  CHECK(!pictures(""));
}

TEST_CASE("S's file: skinlab-DATE-TIME.png in the folder given", "[screenshot]") {
  const std::string path = next_screenshot_path("/nowhere/pics");
  REQUIRE(path.size() == std::string("/nowhere/pics/skinlab-YYYYMMDD-HHMMSS.png").size());
  CHECK(path.rfind("/nowhere/pics/skinlab-", 0) == 0);
  CHECK(path.substr(path.size() - 4) == ".png");
  CHECK(path[path.size() - 11] == '-');  // between the date and the time
}
