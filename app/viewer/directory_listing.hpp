#pragma once
// What the file browser (File → Open…) lists in a folder: its folders, the folders
// in the course's formats (a *.obj with a *.skeleton: they open as one model), and
// the files Skinlab opens (a course .obj, or a skinned file assimp imports).
// Window-free, so the tests check it.
#include <string>
#include <vector>

namespace skinlab::viewer {

struct DirectoryEntry {
  enum class Kind { folder, course_folder, model_file };
  std::string name;  // the entry's own name, no path
  Kind kind = Kind::folder;
};

// A folder holding a *.obj and a *.skeleton: a model in the course's formats.
bool is_course_folder(const std::string& path);
// A file Skinlab opens by its extension (any case): .obj or one that assimp imports.
bool is_model_file(const std::string& path);

// `dir`'s folders (course folders marked), then its model files, each group by name;
// hidden entries (".name") left out. Empty, with `error` set, when it cannot be read.
std::vector<DirectoryEntry> list_directory(const std::string& dir, std::string& error);

}  // namespace skinlab::viewer
