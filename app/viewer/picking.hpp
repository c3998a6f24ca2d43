#pragma once
// Clicks in the view turned into a selection: the nearest joint drawn on screen
// within a few pixels, else the mesh vertex under the cursor on the deformed
// surface (the front-most triangle the cursor's ray hits, and its vertex nearest
// the hit). Screen positions are in pixels from the window's top-left, as ImGui
// reports the mouse; `viewport` is the window's size in the same units.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "app/viewer/selection.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/math/rigid_frame.hpp"

namespace skinlab::viewer {

inline constexpr float kJointPickPixels = 8.0f;

// `p` (world) on screen; false when it lies behind the camera.
bool project_to_screen(const glm::mat4& view_projection, const glm::vec3& p, glm::vec2 viewport, glm::vec2& out);

// The joint whose origin projects nearest the cursor, within `radius` pixels, or -1.
int pick_joint(std::span<const RigidFrame> global, const glm::mat4& view_projection, glm::vec2 viewport,
               glm::vec2 cursor, float radius = kJointPickPixels);

// The vertex of the nearest triangle hit by the cursor's ray (the corner with the
// largest barycentric weight at the hit), or -1 when the ray misses the mesh.
std::int64_t pick_vertex(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                         const glm::mat4& view_projection, glm::vec2 viewport, glm::vec2 cursor);

// The current model's surface as a view drawing `method` shows it: CPU skinning of
// the current pose (a pose whose rotations cannot be blended is drawn by linear
// blend). Returns the method it skinned by.
SkinningMethod skin_as_drawn(const ViewerApp& app, SkinningMethod method, std::vector<glm::vec3>& positions,
                             std::vector<glm::vec3>& normals);

// A click at `cursor` in a window of size `window`: joints first when the
// skeleton or the axes are drawn, then the surface as the view under the cursor
// deforms it (skin_as_drawn by that view's method: in split view, the method of
// the half under the cursor). Sets app.selection() (none on a miss) and returns
// it; a joint picked while one joint's weights show becomes the heat map's joint;
// the inspector opens where it hides least of the model (ViewerApp::place_inspector).
Selection pick(ViewerApp& app, glm::vec2 cursor, glm::vec2 window);

// The selection's line of the script output (script_output.hpp), so scripts can
// see what a click selected: "skinlab: selected joint 1 joint1", "skinlab: selected
// vertex 812 at X Y Z" (the inspector's CPU position by the view's method),
// "skinlab: selected nothing".
void print_selection(const ViewerApp& app);

}  // namespace skinlab::viewer
