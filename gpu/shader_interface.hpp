#pragma once
// The interface between the C++ side and shaders/, declared once here: vertex
// attribute locations, the colouring modes of mesh.frag, the influence count,
// and every program's uniform names. Every program is compiled with
// shader_interface_defines() after its #version line (ShaderProgram does it), so
// the GLSL names these numbers by macro (A_POSITION, COLOURING_WEIGHTS,
// MAX_INFLUENCES, ...) and its uniforms by macro too (U_PLACEMENT, defined to
// u_placement: uniform_macro), the names the C++ looks their locations up by,
// and cannot drift from them.
//
// Each name is written once, in a list (SKINLAB_MESH_ATTRIBUTES, ...): the list
// makes the C++ constants (numbered from 0 in the list's order) and the names
// the defines are made from. A constant's macro is its group's prefix and its
// name in capitals (attribute::centre is A_CENTRE); a uniform's, its GLSL name
// in capitals (ground_uniform::cell is "u_cell", U_CELL).
#include <cstddef>
#include <string>

#include "core/model/skin_weights.hpp"
#include "gpu/gl.hpp"

// A list's entry as an enumerator, as its name, as a uniform's name ("u_" name).
#define SKINLAB_ENUMERATOR(name) name,
#define SKINLAB_NAME(name) #name,
#define SKINLAB_UNIFORM_ENUMERATOR(name) u_##name,
#define SKINLAB_UNIFORM_NAME(name) "u_" #name,
#define SKINLAB_UNIFORM_CONSTANT(name) inline constexpr const char* name = "u_" #name;

namespace skinlab::gpu {

// Mesh vertex attributes (mesh.vert; MeshBuffers' layout), macros A_POSITION, ...
// centre: the vertex's centre of rotation (core/skin/centres_of_rotation.hpp),
// for a method that needs centres only (shaders/skin_cor.glsl).
#define SKINLAB_MESH_ATTRIBUTES(X) \
  X(position) X(normal) X(uv) X(joints_a) X(joints_b) X(weights_a) X(weights_b) X(centre)
namespace attribute {
enum : GLuint { SKINLAB_MESH_ATTRIBUTES(SKINLAB_ENUMERATOR) };
inline constexpr const char* kNames[] = {SKINLAB_MESH_ATTRIBUTES(SKINLAB_NAME)};
}  // namespace attribute

// A vertex's kMaxInfluences (joint, weight) pairs (MAX_INFLUENCES in GLSL), in two
// attributes each: joints_a / weights_a the first four (ivec4, vec4), joints_b /
// weights_b the rest (JOINTS_B_TYPE, WEIGHTS_B_TYPE: ivec2 and vec2 for six).
inline constexpr int kInfluencesA = 4;
inline constexpr int kInfluencesB = kMaxInfluences - kInfluencesA;
static_assert(kInfluencesB >= 2 && kInfluencesB <= 4, "mesh.vert reads the influences past the fourth as one vector");

// Skeleton overlay vertex attributes (overlay.vert): position xyz, colour rgba.
#define SKINLAB_OVERLAY_ATTRIBUTES(X) X(position) X(colour)
namespace overlay_attribute {
enum : GLuint { SKINLAB_OVERLAY_ATTRIBUTES(SKINLAB_ENUMERATOR) };
inline constexpr const char* kNames[] = {SKINLAB_OVERLAY_ATTRIBUTES(SKINLAB_NAME)};
}  // namespace overlay_attribute

// mesh.frag's u_colouring.
#define SKINLAB_COLOURING_MODES(X) X(shaded) X(weights) X(heatmap) X(flat) X(given)
namespace colouring_mode {
enum : int { SKINLAB_COLOURING_MODES(SKINLAB_ENUMERATOR) };
inline constexpr const char* kNames[] = {SKINLAB_COLOURING_MODES(SKINLAB_NAME)};
}  // namespace colouring_mode

// Uniforms. The GLSL declares and uses each by its macro, the name in capitals.

// The mesh programs' uniforms other than the skinning arrays, by index into
// tables of locations (MeshUniformLocations): u_placement, ...
// (Left as written: clang-format 14 reflows an X-macro list differently on each pass.)
// clang-format off
#define SKINLAB_MESH_UNIFORMS(X)                                                                               \
  X(placement) X(view_projection) X(heat_joint) X(colouring) X(textured) X(texture) X(flat_colour) X(eye) \
      X(light_direction) X(base_colour) X(texture_tint)
// clang-format on
enum MeshUniform { SKINLAB_MESH_UNIFORMS(SKINLAB_UNIFORM_ENUMERATOR) kMeshUniformCount };
inline constexpr const char* kMeshUniformNames[kMeshUniformCount] = {SKINLAB_MESH_UNIFORMS(SKINLAB_UNIFORM_NAME)};

// The skinning programs' per-joint arrays (shaders/skin_*.glsl), one for each
// per-joint need of core's SkinningNeeds, located by element 0: u_skinning the
// matrices S_j (mat4), u_dual_quaternions the palette (two vec4 a joint, real then
// dual), u_rotations its rotations (a vec4 a joint, the uniform scale as the
// squared length).
#define SKINLAB_SKINNING_UNIFORMS(X) X(skinning) X(dual_quaternions) X(rotations)
namespace skinning_uniform {
SKINLAB_SKINNING_UNIFORMS(SKINLAB_UNIFORM_CONSTANT)
inline constexpr const char* kAll[] = {SKINLAB_SKINNING_UNIFORMS(SKINLAB_UNIFORM_NAME)};
}  // namespace skinning_uniform

// ground.vert and ground.frag.
#define SKINLAB_GROUND_UNIFORMS(X) X(view_projection) X(height) X(center) X(half_size) X(cell) X(background)
namespace ground_uniform {
SKINLAB_GROUND_UNIFORMS(SKINLAB_UNIFORM_CONSTANT)
inline constexpr const char* kAll[] = {SKINLAB_GROUND_UNIFORMS(SKINLAB_UNIFORM_NAME)};
}  // namespace ground_uniform

// overlay.vert, overlay_line.geom (the bones' and axes' program) and the joints' program.
#define SKINLAB_OVERLAY_UNIFORMS(X) X(view_projection) X(viewport_size) X(line_width) X(point_size)
namespace overlay_uniform {
SKINLAB_OVERLAY_UNIFORMS(SKINLAB_UNIFORM_CONSTANT)
inline constexpr const char* kAll[] = {SKINLAB_OVERLAY_UNIFORMS(SKINLAB_UNIFORM_NAME)};
}  // namespace overlay_uniform

// The macro the GLSL names uniform `name` by: "u_skinning" is U_SKINNING.
std::string uniform_macro(const char* name);
// What transform feedback captures (model-space skinned position and normal).
inline constexpr const char* kFeedbackVaryings[2] = {"tf_position", "tf_normal"};

// "#define A_POSITION 0\n...#define MAX_INFLUENCES 6\n...#define U_PLACEMENT
// u_placement\n..." for every constant and uniform above.
const std::string& shader_interface_defines();

}  // namespace skinlab::gpu

#undef SKINLAB_ENUMERATOR
#undef SKINLAB_NAME
#undef SKINLAB_UNIFORM_ENUMERATOR
#undef SKINLAB_UNIFORM_NAME
#undef SKINLAB_UNIFORM_CONSTANT
