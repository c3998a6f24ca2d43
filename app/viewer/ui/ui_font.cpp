#include "app/viewer/ui/ui_font.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <imgui.h>

#include "core/io/font_file.hpp"
#include "gpu/glyph_rasterizer.hpp"

namespace skinlab::viewer {

namespace {

// What the viewer writes beyond ASCII: Latin-1 (°, ×), Greek (Σ), punctuation (…, –),
// super- and subscripts (⁻¹, ₀), arrows (→) and mathematical operators (·, ≤).
// ImGui keeps the pointer until the atlas is built: static.
const ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2070,
                                0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};

}  // namespace

bool use_ui_font() {
  std::string bytes;
  try {
    bytes = read_font_file();
    const gpu::GlyphRasterizer check(bytes, font_file_path());  // throws for a file that is no font
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinlab: %s; the panel keeps ImGui's built-in font\n", e.what());
    return false;
  }
  // The atlas owns its copy of the bytes and frees it with ImGui's allocator.
  void* owned = ImGui::MemAlloc(bytes.size());
  std::memcpy(owned, bytes.data(), bytes.size());
  ImFontConfig config;
  config.FontDataOwnedByAtlas = true;
  config.OversampleH = 2;  // ImGui's default: sharp enough at 15 px, a small atlas
  std::snprintf(config.Name, sizeof config.Name, "DejaVu Sans %.0f px", kUiFontPixels);
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  io.Fonts->AddFontFromMemoryTTF(owned, static_cast<int>(bytes.size()), kUiFontPixels, &config, kGlyphRanges);
  return true;
}

}  // namespace skinlab::viewer
