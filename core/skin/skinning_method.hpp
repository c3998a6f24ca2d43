#pragma once
// How vertices are deformed: the one table of skinning methods. A method's row
// says all that the rest of Skinlab knows of it: its names, what it reads of the
// pose and the model (SkinningNeeds), its CPU entry and its GLSL file. The CPU
// path (skin.cpp), the GPU programs (gpu/skinning_programs.cpp), the inspector's
// report, the command line and the comparisons loop over the rows; none switches
// on a method. Adding one: its enum value, its row (skinning_method.cpp), its
// job, its shaders/skin_*.glsl, and their tests (docs/methods.md).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace skinlab {

struct Model;           // core/model/model.hpp
struct Pose;            // core/anim/pose.hpp
struct SkinningInputs;  // core/skin/skinning_inputs.hpp

enum class SkinningMethod {
  linear_blend,         // "lbs": the lab sheet's blend of skinning matrices, the reference
  dual_quaternion,      // "dqs": a blend of unit dual quaternions (rigid, keeps volume at twists)
  centres_of_rotation,  // "cor": quaternions blended about a per-vertex centre (Le and Hodgins 2016)
};

// Every method, in the enum's order: the table's rows, the panel's buttons, the plots' curves.
inline constexpr SkinningMethod kSkinningMethods[] = {SkinningMethod::linear_blend, SkinningMethod::dual_quaternion,
                                                      SkinningMethod::centres_of_rotation};
inline constexpr std::size_t kSkinningMethodCount = std::size(kSkinningMethods);

// What a method reads besides the rest points and their weights. On the GPU each
// per-joint need is one uniform array (gpu/shader_interface.hpp, skinning_uniform)
// and the centres one vertex attribute.
struct SkinningNeeds {
  bool matrices = false;          // the pose's skinning matrices S_j
  bool dual_quaternions = false;  // the pose's dual quaternion palette, real and dual parts
  bool rotations = false;         // the palette's rotations alone (real parts, the scale as their size)
  bool centres = false;           // each vertex's centre of rotation (centres_of_rotation.hpp)
  // The palette in either form: refused where the pose has none (method_refusal).
  constexpr bool palette() const { return dual_quaternions || rotations; }
};

struct SkinningMethodInfo {
  SkinningMethod method;
  const char* name;             // "lbs": what --method takes and what reports print
  const char* abbreviation;     // "LBS": the inspector's rows, the split view's pairs
  const char* title;            // "linear blend": for people (the panel's buttons, labels)
  const char* refusal_subject;  // "dual quaternion skinning": what its refusals call it
  glm::vec3 colour;             // its curve in the CLI's plots and the viewer's comparison
  SkinningNeeds needs;
  // The CPU job over every point of `in`: positions, and normals where given. False
  // (nothing written) where the spans do not fit together. Allocates nothing.
  bool (*skin)(const SkinningInputs& in);
  // Point v's position alone, by the method's scalar reference arithmetic (the
  // inspector's); `in` holds what the method needs, its outputs unused.
  glm::vec3 (*skin_point)(const SkinningInputs& in, std::size_t v);
  // The shaders/ file that defines its GLSL skin() (mesh.vert declares and calls it).
  const char* glsl;
};

// The method's row.
const SkinningMethodInfo& skinning_method_info(SkinningMethod method);

// "lbs", "dqs", "cor": what --method takes and what reports print.
const char* skinning_method_name(SkinningMethod method);
// "linear blend", "dual quaternion", "centres of rotation": for people (panel, labels).
const char* skinning_method_title(SkinningMethod method);
// The method named `name` (as skinning_method_name gives it), or nothing.
std::optional<SkinningMethod> parse_skinning_method(std::string_view name);
// "lbs, dqs or cor": the accepted names, for messages; or joined by `separator`
// ("lbs|dqs|cor"), for usage lines.
std::string skinning_method_names(std::string_view separator = {});

// Why `method` cannot skin `model` in `pose`, on either processor, or nothing: for
// a method that needs the palette, rotation_blend_refusal worded with its
// refusal_subject (dual_quaternion_refusal's message for dqs); never for lbs.
std::optional<std::string> method_refusal(const Model& model, const Pose& pose, SkinningMethod method);

// One value per method, indexed by the method (the enum's order).
template <class T>
struct PerMethod {
  std::array<T, kSkinningMethodCount> values{};
  T& operator[](SkinningMethod m) { return values[static_cast<std::size_t>(m)]; }
  const T& operator[](SkinningMethod m) const { return values[static_cast<std::size_t>(m)]; }
};

}  // namespace skinlab
