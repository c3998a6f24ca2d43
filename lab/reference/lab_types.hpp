#pragma once
// The lab's plain types (lab/lab.hpp) to core's and back: a joint_frame is a
// RigidFrame, a skeleton_geometry a span of them, a vertex_weight_parameter one
// row of SkinWeights.
#include <span>
#include <vector>

#include "core/model/mesh.hpp"
#include "core/model/skin_weights.hpp"
#include "core/math/rigid_frame.hpp"
#include "lab/lab.hpp"

namespace skinlab::lab_reference {

inline RigidFrame to_core(const ::lab::joint_frame& f) { return {f.rotation, f.translation}; }
inline ::lab::joint_frame to_lab(const RigidFrame& f) { return {f.translation, f.rotation}; }

std::vector<RigidFrame> to_core(const ::lab::skeleton_geometry& skeleton);
::lab::skeleton_geometry to_lab(std::span<const RigidFrame> frames);

// A mesh's positions and triangles (uvs and normals left empty).
Mesh to_core(const ::lab::mesh_skinned& mesh);
::lab::mesh_skinned to_lab(const Mesh& mesh);

// Rows of six (joint, weight) pairs, slot by slot.
SkinWeights to_core(const std::vector<::lab::vertex_weight_parameter>& weights);
std::vector<::lab::vertex_weight_parameter> to_lab(const SkinWeights& weights);

}  // namespace skinlab::lab_reference
