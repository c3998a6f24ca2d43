#include "core/io/font_file.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "core/io/read_file.hpp"

namespace skinlab {

std::string font_file_path() {
  const char* chosen = std::getenv("SKINLAB_FONT");
  return chosen && *chosen ? chosen : kDefaultFontPath;
}

std::string read_font_file() {
  const std::string path = font_file_path();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const bool ours = path == kDefaultFontPath;
    throw Error(
        "font " + path + ": no such file (" +
        (ours ? "install Debian's fonts-dejavu-core, as scripts/bootstrap.sh does, or set SKINLAB_FONT to a .ttf file"
              : "SKINLAB_FONT names it; unset it for " + std::string(kDefaultFontPath)) +
        ")");
  }
  return read_file(path, "font", std::size_t(64) << 20);
}

}  // namespace skinlab
