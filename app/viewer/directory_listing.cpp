#include "app/viewer/directory_listing.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/io/assimp_import.hpp"

namespace skinlab::viewer {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool is_course_folder(const std::string& path) {
  bool obj = false, skeleton = false;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(path, ec)) {
    const std::string ext = lower_extension(e.path());
    obj = obj || ext == ".obj";
    skeleton = skeleton || ext == ".skeleton";
  }
  return obj && skeleton;
}

bool is_model_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return true;
  const auto formats = imported_extensions();
  return std::find(formats.begin(), formats.end(), ext) != formats.end();
}

std::vector<DirectoryEntry> list_directory(const std::string& dir, std::string& error) {
  error.clear();
  std::vector<DirectoryEntry> folders, files;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) {
    error = dir + ": " + ec.message();
    return {};
  }
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind_ec;
    if (e.is_directory(kind_ec)) {
      const bool course = is_course_folder(e.path().string());
      folders.push_back({name, course ? DirectoryEntry::Kind::course_folder : DirectoryEntry::Kind::folder});
    } else if (e.is_regular_file(kind_ec) && is_model_file(name)) {
      files.push_back({name, DirectoryEntry::Kind::model_file});
    }
  }
  const auto by_name = [](const DirectoryEntry& a, const DirectoryEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  folders.insert(folders.end(), files.begin(), files.end());
  return folders;
}

}  // namespace skinlab::viewer
