#pragma once
// The viewer's one typeface: Dear ImGui's font (the panel, the windows and the text
// drawn over the view: split labels, the skeleton's legend) is DejaVu Sans
// (core/io/font_file.hpp), rather than ImGui's built-in bitmap font, whose "l" and
// "1" look alike. ImGui rasterizes it into its atlas with its own stb_truetype; the
// file is checked first by gpu/glyph_rasterizer.hpp, the one that Skinlab's own
// pictures use, so that a file that is no font is one clear message, not a crash.

namespace skinlab::viewer {

// ImGui's font size in pixels (the built-in one is 13).
inline constexpr float kUiFontPixels = 15.0f;

// Between ImGui::CreateContext and the first frame. False, after one line on stderr
// saying why, when the font cannot be read: ImGui's built-in font stays.
bool use_ui_font();

}  // namespace skinlab::viewer
