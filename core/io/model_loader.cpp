#include "core/io/model_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "core/io/assimp_import.hpp"
#include "core/io/course_model.hpp"
#include "core/io/program_files.hpp"
#include "core/error.hpp"

namespace skinlab {

// What a MODEL that names a file may be, for the message refusing one that does not exist.
static const std::string kAcceptedModelFiles =
    std::string(
        "a directory in the course's formats (a .obj mesh, its .skeleton, .animations, .names and .png) or "
        "one of its files, or a skinned file assimp imports: ") +
    imported_format_list();

bool is_assimp_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext != ".obj" && ext != ".skeleton" && ext != ".animations" && ext != ".names";
}

// The files of `dir` ending in `extension` (lower case), by name.
static std::vector<std::string> names_ending(const std::filesystem::path& dir, const std::string& extension) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec)) {
    std::string ext = e.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == extension) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A mesh in the course's formats with no skeleton beside it (and none named): what
// is missing, where it was looked for, and how to name it.
static void require_skeleton_beside(const std::filesystem::path& dir, const std::string& mesh) {
  if (!names_ending(dir, ".skeleton").empty()) return;
  const std::string where = dir.empty() ? std::string("the working directory") : dir.string() + "/";
  const std::string obj = !mesh.empty() ? std::filesystem::path(mesh).filename().string() : [&] {
    const std::vector<std::string> objs = names_ending(dir, ".obj");
    return objs.empty() ? std::string() : objs.front();
  }();
  if (obj.empty()) return;  // no mesh either: the course loader says so
  const bool clips = !names_ending(dir, ".animations").empty();
  const std::string subject = mesh.empty() ? (dir.empty() ? std::string(".") : dir.string()) : mesh;
  throw Error(subject + ": no *.skeleton file beside " + (mesh.empty() ? obj : std::string("this OBJ")) + " in " +
              where + (clips ? "" : " (nor *.animations for its clips)") +
              ": put its skeleton there, or name one with --skeleton FILE");
}

// MODEL a directory in the course's formats (or one of its files, the others found
// beside it), or no MODEL with the files named one by one.
static Model load_course_request(const ModelRequest& request) {
  CourseFiles given{request.mesh, request.skeleton, request.texture, request.names, {}};
  if (!request.animation.empty()) given.animations.push_back(request.animation);
  std::string directory;
  std::error_code ec;
  if (std::filesystem::is_directory(request.model, ec)) directory = request.model;
  else if (std::filesystem::is_regular_file(request.model, ec)) {
    // A file stands for the kind its extension names; the rest is found beside it.
    const std::string ext = std::filesystem::path(request.model).extension().string();
    std::string& slot = ext == ".skeleton" ? given.skeleton : ext == ".names" ? given.names : given.mesh;
    if (ext == ".animations") {
      if (given.animations.empty()) given.animations.push_back(request.model);
    } else if (slot.empty()) {
      slot = request.model;
    }
  }
  if (given.skeleton.empty()) {
    const std::filesystem::path dir =
        !directory.empty() ? std::filesystem::path(directory) : std::filesystem::path(given.mesh).parent_path();
    require_skeleton_beside(dir, directory.empty() ? given.mesh : "");
  }
  const CourseFiles files = find_course_files(directory, given);
  return load_course_model(files, request.model.empty() ? files.mesh : request.model, request.weights);
}

// A model loaded whole with its own weights, given `request.weights` in their place.
static Model with_requested_weights(Model model, const ModelRequest& request) {
  if (!request.weights) return model;
  model.weights = request.weights(model);
  if (auto error = validate(model)) throw Error(model.name + ": " + *error);
  return model;
}

// The project's own cat (tools/catgen writes it), where the program's layout puts
// it (program_files.hpp: the build tree's link to assets/, or the installed copy),
// so that any working directory finds it.
static std::string own_cat_directory() { return program_file(std::string(data_directory()) + "/assets/cat"); }

Model load_model(const ModelRequest& request) {
  if (request.model == "cat") {
    ModelRequest own = request;
    own.model = own_cat_directory();
    own.weights = nullptr;
    Model model = load_model(own);
    model.name = "cat";
    return with_requested_weights(std::move(model), request);
  }
  const bool files_given = !request.mesh.empty() || !request.skeleton.empty() || !request.animation.empty() ||
                           !request.texture.empty() || !request.names.empty();
  if (request.model == "cylinder") {
    if (files_given) throw Error("--mesh, --skeleton, --animation, --texture and --names do not apply to the cylinder");
    return with_requested_weights(make_cylinder(request.cylinder), request);
  }
  std::error_code ec;
  if (is_assimp_file(request.model)) {
    if (files_given)
      throw Error("--mesh, --skeleton, --animation, --texture and --names do not apply to " + request.model);
    return with_requested_weights(import_with_assimp(request.model), request);
  }
  if (request.model.empty() || std::filesystem::exists(request.model, ec)) return load_course_request(request);
  throw Error(request.model + ": no such file or directory (MODEL is cylinder, cat, " + kAcceptedModelFiles + ")");
}

}  // namespace skinlab
