#pragma once
// Where S saves its screenshots: the user's pictures folder, as `xdg-user-dir
// PICTURES` (xdg-user-dirs) reports it from user-dirs.dirs, else the working directory.
#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace skinlab::viewer {

// XDG_<NAME>_DIR of a user-dirs.dirs file (its lines `XDG_NAME_DIR="$HOME/yyy"` or
// `XDG_NAME_DIR="/yyy"`, sourced by a shell: the last one wins; `$HOME` and
// `${HOME}` expand to `home`, `\"`, `\\`, `\$` and `` \` `` to the character).
// Empty when no line sets it, or sets it to a relative path (which the format does
// not allow).
std::optional<std::string> user_dir_of(std::istream& user_dirs, std::string_view name, std::string_view home);

// The file xdg-user-dir reads: $XDG_CONFIG_HOME/user-dirs.dirs, else
// $HOME/.config/user-dirs.dirs; empty when neither variable is set.
std::string user_dirs_path();

// The folder S writes into, absolute: XDG_PICTURES_DIR from user_dirs_path() when it
// names an existing folder, else the working directory.
std::string screenshot_folder();

}  // namespace skinlab::viewer
