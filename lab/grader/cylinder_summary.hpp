#pragma once
// What a mesh is as a cylinder, whatever its tessellation (a seam vertex
// repeated or not, any vertex or triangle order): Q3's output. Vertices closer
// than the tolerance are one; from them, in this order: triangle indices in
// range, distance to the z axis, heights, rings and their spacing, vertices per
// ring and the angle between neighbours, degenerate and inward triangles, edges
// on one triangle (the two rims) and on three or more, the area.
#include "lab/grader/output.hpp"
#include "lab/lab.hpp"

namespace skinlab::grader {

// `mesh` summarised against the tube asked for (radius, length, samples), which
// sets the tolerances: 1e-5 of radius + length on distances (float rounding of
// coordinates up to 54 is 4e-6 a rounding), 1e-3 degree on angles, 1e-4 of the
// area.
Output cylinder_summary(const ::lab::mesh_skinned& mesh, float radius, float length, int samples_around,
                        int samples_along);

}  // namespace skinlab::grader
