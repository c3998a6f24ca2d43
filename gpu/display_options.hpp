#pragma once
// What a frame shows and how the surface is deformed: the toggles of the viewer's
// panel and of `skinlab-cli render --show ... --heat J --skinning gpu|cpu`.
#include <string_view>

#include "core/skin/skinning_method.hpp"

namespace skinlab::gpu {

// Where vertices are deformed: in the vertex shader, or on the CPU (the lab
// sheet's way: skin() by the method, update the vertex buffer, draw unskinned).
enum class Skinning { gpu, cpu };

enum class Colouring {
  shaded,   // lit; textured when `texture` is on and the model has a texture
  weights,  // each joint's colour (palette.hpp) blended by the vertex's weights
  heatmap,  // the weight of joint `heat_joint` alone, on the heat ramp
  given,    // a colour per vertex in its first three weights' slots (r, g, b): for a model
            // drawn by Renderer::draw_model_deformed alone (the lab's student's weight_colour, Q25)
};

struct DisplayOptions {
  bool mesh = true;
  bool skeleton = false;    // bones as lines, joints as points, over the mesh
  bool joint_axes = false;  // each joint's x, y, z axes in red, green, blue
  bool wireframe = false;   // triangle edges over the mesh (alone when mesh is off)
  bool ground = false;      // a grid under the model's motion bounds
  bool texture = true;
  bool bind_ghost = false;  // the bind pose too: rest mesh as a translucent ghost, bind skeleton in grey
  Colouring colouring = Colouring::shaded;
  int heat_joint = 0;
  Skinning skinning = Skinning::gpu;
  // How (core/skin/skinning_method.hpp). On the GPU each method has its own program
  // per model (mesh.vert linked with the method's shaders/skin_*.glsl), so
  // switching is a field change, from one draw to the next.
  SkinningMethod method = SkinningMethod::linear_blend;
};

// One item of a `--show` list (mesh, skeleton, weights, ground, bind, wireframe,
// axes) turned on in `d`; false for a name that is not one of them, so that a
// caller can accept items of its own (the viewer's texture, panel, split).
inline bool show_item(std::string_view item, DisplayOptions& d) {
  if (item == "mesh") d.mesh = true;
  else if (item == "skeleton") d.skeleton = true;
  else if (item == "weights") d.colouring = Colouring::weights;
  else if (item == "ground") d.ground = true;
  else if (item == "bind") d.bind_ghost = true;
  else if (item == "wireframe") d.wireframe = true;
  else if (item == "axes") d.joint_axes = true;
  else return false;
  return true;
}

}  // namespace skinlab::gpu
