// skinlab-catgen OUTDIR: writes the project's own cat (assets/cat) from nothing but
// this program: same program, same bytes.
#include <cstdio>
#include <exception>
#include <string>

#include "tools/catgen/asset.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: skinlab-catgen OUTDIR (an existing directory, e.g. assets/cat)\n");
    return 2;
  }
  try {
    using namespace catgen;
    const Design design = make_design();
    Asset asset;
    add_body(asset, design, 11000);
    add_eyes_and_lids(asset, design);
    write_files(argv[1], asset, design, make_clips(design), paint_texture(design));
    std::printf("%zu vertices, %zu triangles, %zu joints written to %s\n", asset.positions.size(),
                asset.triangles.size(), design.joints.size(), argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinlab-catgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
