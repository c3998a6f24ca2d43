#pragma once
// Skinned characters from the files assimp reads (glTF, FBX, Collada, DirectX .x,
// md5mesh, ...), mapped onto a Model:
//   - mesh: every mesh of the file, once per node that places it (a mesh no node
//     places: once, at the scene root), meshes in file order, each mesh's vertices
//     in the file's order (only triangulation, which keeps vertices, is applied),
//     in scene world space, with one Submesh each for its material. Point and line
//     primitives are left out. A mesh is placed by its node's world transform W,
//     except a skinned mesh whose bones all agree, in the scene's rest pose, on
//     another placement P = world(bone) * offset: its skin leaves W out (glTF by its
//     specification, DirectX .x files as Direct3D did), and P is where the file
//     shows it (BCN_Epileptic.X: W would lay the body down and lift its head off).
//   - skeleton: every node named by a bone, plus their ancestors up to their
//     lowest common ancestor, in depth-first (parent before child) order with the
//     nodes' names. Ancestors above it join the skeleton when an animation moves
//     them or when their transform cannot be folded into the root (a scale that is
//     not uniform); otherwise their world transform is folded into the root joint.
//   - inverse bind matrices: the bone's offset matrix times the inverse of the
//     mesh's placement (the mesh is already in world space), so that the
//     animated position is  world(bone, t) * offset * v  as assimp defines it, and
//     the bind pose (B_j = inverse_bind_j^-1) gives the mesh as placed in the scene.
//     Joints that are no bone: the inverse of their rest world transform.
//   - weights: from the bones; more than six influences keep the six largest,
//     renormalized. A vertex with no weight is bound rigidly to its mesh node's
//     joint (or that node's nearest ancestor in the skeleton, else the root). A bone
//     whose name matches no node cannot be animated: its weights are left out.
//     Each adaptation is counted in Model::import_warnings.
//   - clips: every animation, by name ("animation N" when unnamed, counting from
//     0), as tracked clips: each channel keeps its own key times in seconds
//     (ticks / ticksPerSecond, 25 ticks per second when the file gives 0); joints
//     without a channel hold their node's rest transform. Clip::fps (the rate of
//     --frame) is the file's ticks per second when that is a frame rate (a whole
//     number from 1 to 120), else 30.
//   - no unit or axis conversion beyond what assimp's importer itself applies.
#include <functional>
#include <span>
#include <string>

#include "core/model/model.hpp"

namespace skinlab {

// Isolation: assimp reads the file in a process of its own, the helper program
// skinlab-import started afresh (posix_spawn, importer_process.hpp), on a thread
// with a 512 MB stack, under limits of 2 GB of address space (beyond what the helper
// maps at its start) and 30 s of CPU time; the helper sends the Model back over a pipe
// (model_wire.hpp) and the parent checks it before use. A crash, an abort, a limit
// hit, a child stopped without using CPU for 2 x 30 + 5 s, or a malformed reply is
// one Error line. Ahead of its reply the helper sends assimp's progress, which the
// parent reports to its thread's LoadControl (0 to 600 per mille, load_control.hpp);
// a cancelled control kills the helper within a tenth of a second ("FILE: loading
// cancelled"). Only the formats listed in skinned_format (assimp_import.cpp) are
// handed to assimp.
// Test only: SKINLAB_IMPORT_MEMORY_MB and SKINLAB_IMPORT_CPU_SECONDS override the
// limits; SKINLAB_TEST_IMPORTER=segv|abort|allocate|spin|sleep|garbage|fds makes the
// helper misbehave on purpose (importer_process.cpp); SKINLAB_IMPORTER names the helper.
//
// Throws Error naming the file when assimp cannot read it, when it holds no bone,
// when what it holds does not make a valid model, or when the importer fails.
Model import_with_assimp(const std::string& path);
// The same import without the child process: what the helper runs, and what tests
// compare the two with. `progress`, when given, hears assimp's read in percent.
using ImportProgress = std::function<void(int percent)>;
Model import_with_assimp_in_process(const std::string& path, const ImportProgress& progress = {});

// The formats handed to assimp, for messages and the viewer's file browser:
// "glTF (.gltf, .glb), FBX, ..." and the extensions themselves (".gltf", ".glb", ...).
const char* imported_format_list();
std::span<const char* const> imported_extensions();

}  // namespace skinlab
