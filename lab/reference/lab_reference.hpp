#pragma once
// The lab's API answered by the project's own code (core/): what the grader
// holds a student's functions to. Same signatures as lab/lab.hpp, each a few
// lines around the core function that does the work (named beside it).
#include "lab/lab.hpp"

namespace skinlab::lab_reference {

::lab::mesh_skinned build_cylinder(float radius, float length, int samples_around,
                                   int samples_along);       // build_cylinder_mesh
::lab::skeleton_geometry cylinder_bind_pose(float length);   // cylinder_bind_pose
::lab::skeleton_parent_id cylinder_parent_id();              // make_cylinder's skeleton
::lab::skeleton_animation cylinder_animation(float length);  // cylinder_bend_clip
std::vector<::lab::vertex_weight_parameter> rigid_weights(const ::lab::mesh_skinned& mesh,
                                                          float length);  // cylinder_weights
std::vector<::lab::vertex_weight_parameter> linear_weights(const ::lab::mesh_skinned& mesh,
                                                           float length);  // cylinder_weights
::lab::skeleton_geometry local_to_global(const ::lab::skeleton_geometry& local,
                                         const ::lab::skeleton_parent_id& parent_id);
std::vector<glm::vec3> extract_bones(const ::lab::skeleton_geometry& global,
                                     const ::lab::skeleton_parent_id& parent_id);
::lab::skeleton_geometry inversed(const ::lab::skeleton_geometry& skeleton);  // inverse
::lab::skeleton_geometry multiply(const ::lab::skeleton_geometry& a, const ::lab::skeleton_geometry& b);
int current_key(int elapsed_ms, int key_duration_ms, int key_count);     // locate, looping
glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha);   // interpolate's translation
glm::quat slerp(const glm::quat& q1, const glm::quat& q2, float alpha);  // slerp_shortest
::lab::skeleton_geometry interpolated(const ::lab::skeleton_geometry& a, const ::lab::skeleton_geometry& b,
                                      float alpha);
::lab::skeleton_geometry pose_at(const ::lab::skeleton_animation& animation, const ::lab::skeleton_parent_id& parent_id,
                                 int key, float alpha);  // sample, looping, then local_to_global
::lab::skeleton_geometry binded_skeleton(const ::lab::skeleton_geometry& animated_global,
                                         const ::lab::skeleton_geometry& bind_global);  // multiply(T, inverse(B))
std::vector<glm::vec3> apply_skinning(const ::lab::mesh_skinned& rest,
                                      const ::lab::skeleton_geometry& binded);  // skin_vertex
// The blend of mesh.vert's weight colours (shaders/mesh.vert), on the CPU.
glm::vec3 weight_colour(const ::lab::vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours);

}  // namespace skinlab::lab_reference
