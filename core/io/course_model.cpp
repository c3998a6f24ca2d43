#include "core/io/course_model.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/io/course_animation.hpp"
#include "core/io/course_names.hpp"
#include "core/io/course_obj.hpp"
#include "core/io/course_skeleton.hpp"
#include "core/io/image_file.hpp"
#include "core/error.hpp"

namespace skinlab {

namespace fs = std::filesystem;

namespace {

// The directory's regular files ending in `extension` (lower case compared), sorted.
std::vector<std::string> files_with(const fs::path& dir, const std::string& extension) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == extension) found.push_back(e.path().string());
  }
  if (ec) throw Error(dir.string() + ": cannot list: " + ec.message());
  std::sort(found.begin(), found.end());
  return found;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + fs::path(n).filename().string();
  return s;
}

// The one file of a kind: none -> "" (or an error when required), several -> the one
// whose stem is `preferred_stem`, else an error asking for the option.
std::string one_of(const fs::path& dir, const std::string& extension, const char* option, bool required,
                   const std::string& preferred_stem = "") {
  const std::vector<std::string> found = files_with(dir, extension);
  if (found.empty()) {
    if (required) throw Error(dir.string() + ": no *" + extension + " file (or name one with " + option + ")");
    return "";
  }
  if (found.size() == 1) return found[0];
  for (const std::string& f : found)
    if (!preferred_stem.empty() && fs::path(f).stem() == preferred_stem) return f;
  throw Error(dir.string() + ": several *" + extension + " files (" + join(found) + "): name one with " + option);
}

// The texture's header only (decoded later, by load_model_textures): a PNG within
// the pixel budget.
void check_png(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": the texture is not a regular file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open the texture: " + std::strerror(errno));
  unsigned char head[64] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  const char* kind = image_kind(head, n);
  if (!kind || std::strcmp(kind, "PNG") != 0) throw Error(path + ": the texture is not a PNG image");
  measure_image(head, n, path, "texture");
}

}  // namespace

CourseFiles find_course_files(const std::string& directory, const CourseFiles& given) {
  CourseFiles files = given;
  fs::path dir = directory;
  if (dir.empty() && !given.mesh.empty()) dir = fs::path(given.mesh).parent_path();
  if (dir.empty() && !given.skeleton.empty()) dir = fs::path(given.skeleton).parent_path();
  if (dir.empty() && !given.animations.empty()) dir = fs::path(given.animations.front()).parent_path();
  if (dir.empty()) dir = ".";
  if (!directory.empty()) {
    std::error_code ec;
    if (!fs::is_directory(directory, ec)) throw Error(directory + ": not a directory");
  }
  if (files.mesh.empty()) files.mesh = one_of(dir, ".obj", "--mesh", true);
  const std::string stem = fs::path(files.mesh).stem().string();
  if (files.skeleton.empty()) files.skeleton = one_of(dir, ".skeleton", "--skeleton", true, stem);
  if (files.names.empty())
    files.names = one_of(dir, ".names", "--names", false, fs::path(files.skeleton).stem().string());
  if (files.texture.empty()) files.texture = one_of(dir, ".png", "--texture", false, stem);
  if (files.animations.empty()) files.animations = files_with(dir, ".animations");
  return files;
}

void sort_clips(std::vector<Clip>& clips) {
  std::stable_sort(clips.begin(), clips.end(), [](const Clip& a, const Clip& b) {
    const bool a_walk = a.name == "walk", b_walk = b.name == "walk";
    if (a_walk != b_walk) return a_walk;
    return a.name < b.name;
  });
}

Model load_course_model(const CourseFiles& files, const std::string& name, const WeightsFromModel& weights) {
  Model model;
  model.name = name;
  // The skeleton first: it bounds the sk joint indices and sizes the clips.
  CourseSkeleton skeleton = read_course_skeleton(files.skeleton);
  const int joints = static_cast<int>(skeleton.parents.size());
  model.skeleton.parents = std::move(skeleton.parents);
  model.bind_global = std::move(skeleton.bind_global);
  if (!files.names.empty()) {
    model.skeleton.names = read_course_names(files.names, joints);
  } else {
    for (int j = 0; j < joints; ++j) model.skeleton.names.push_back("joint" + std::to_string(j));
  }
  CourseMesh mesh = read_course_obj(files.mesh, joints, static_cast<bool>(weights));
  model.mesh = std::move(mesh.mesh);
  model.weights = std::move(mesh.weights);
  model.loaded_weight_sum_min = mesh.weight_sum_min;
  model.loaded_weight_sum_max = mesh.weight_sum_max;
  for (const std::string& path : files.animations) {
    const std::string clip_name = fs::path(path).stem().string();
    for (const Clip& c : model.clips)
      if (c.name == clip_name) throw Error(path + ": a second clip named '" + clip_name + "'");
    model.clips.push_back(read_course_animation(path, joints, clip_name));
  }
  sort_clips(model.clips);
  if (!files.texture.empty()) {
    check_png(files.texture);
    model.texture_path = files.texture;
  }
  compute_inverse_bind(model);
  if (weights) model.weights = weights(model);
  if (auto error = validate(model)) throw Error(name + ": " + *error);
  return model;
}

}  // namespace skinlab
