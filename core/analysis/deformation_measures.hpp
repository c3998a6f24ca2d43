#pragma once
// What a skinning method costs, measured against the rest pose: how much the
// surface stretches, how thin a cross-section gets, how much volume is lost.
// Linear blend skinning thins bending joints and collapses twisting ones (the
// "candy wrapper"); dual quaternion skinning keeps each vertex's transform rigid.
//
// Vertices that share a rest position (texture seams) are welded first, so a
// seam is neither a hole nor counted twice.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/model/mesh.hpp"
#include "core/model/model.hpp"
#include "core/anim/pose.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/skin.hpp"  // skin_points
#include "core/skin/skinning_method.hpp"

namespace skinlab {

// For each vertex, the smallest index of a vertex with exactly the same position.
std::vector<std::uint32_t> weld_by_position(std::span<const glm::vec3> positions);

// The mean over the mesh's distinct edges (after welding) of |l / l0 - 1|, with
// l0 an edge's rest length and l its length in `deformed` (same vertex order).
// Edges of zero rest length are skipped. 0 for a rigid motion, 1 for a doubling.
double mean_relative_edge_change(const Mesh& rest, std::span<const glm::vec3> deformed);

// The volume the surface `positions` (in the mesh's vertex order, topology from
// `rest`) encloses once each boundary loop is closed by a fan of triangles to the
// loop's centroid: an open tube gets its two caps. Positive for outward-facing
// triangles (counter-clockwise seen from outside).
double enclosed_volume(const Mesh& rest, std::span<const glm::vec3> positions);

// The rest surface's cross-section by the plane z = height: one point per
// distinct mesh edge that crosses it (one end below, the other at or above;
// duplicate points dropped), where the triangle surface itself meets the plane.
// Each point carries the weights the surface has there: the two ends' weights
// interpolated along the edge as positions are, the kMaxInfluences largest kept
// and scaled to sum 1. Skinning these points gives the deformed image of the
// rest cross-section, whether or not a ring of vertices lies on the plane.
struct SurfaceSection {
  std::vector<glm::vec3> positions;
  SkinWeights weights;
};
SurfaceSection section_at_height(const Mesh& mesh, const SkinWeights& weights, float height);

// The mean distance of the points from their centroid (0 for no points).
double mean_distance_from_centroid(std::span<const glm::vec3> points);

struct DeformationMeasures {
  double edge_change = 0.0;            // mean_relative_edge_change of the skinned mesh
  double volume_ratio = 1.0;           // enclosed_volume skinned / rest
  std::optional<double> radius_ratio;  // of the section at section_height, when asked and not empty
  std::size_t section_points = 0;
};

// Skins the model's mesh in `pose` by `method` (on the CPU) and measures it. The
// radius ratio is mean_distance_from_centroid of the skinned section over that of
// the rest section. Throws Error where dual quaternion skinning is refused. cor
// skins about centres from `centres` (the mesh's and the section's; Error without
// a cache).
DeformationMeasures measure_deformation(const Model& model, const Pose& pose, SkinningMethod method,
                                        std::optional<float> section_height, const CentresSource& centres = {});

// measure_deformation for one model measured pose after pose (the viewer's panel
// during playback): the welded edges, the boundary loops, the rest volume and the
// cross-section found once by prepare(), which allocates; measure() then gives
// the same numbers, summed in the same order, and allocates nothing (cor's
// centres once in the cache).
class DeformationMeter {
 public:
  void prepare(const Model& model, std::optional<float> section_height);
  // For the model prepare() saw (same mesh and weights); throws Error as measure_deformation does.
  DeformationMeasures measure(const Model& model, const Pose& pose, SkinningMethod method,
                              const CentresSource& centres = {});

 private:
  struct LengthEdge {
    std::uint32_t lo, hi;
    double rest_length;
  };
  struct CapEdge {
    std::uint32_t from, to, loop;
  };
  double edge_change(std::span<const glm::vec3> deformed) const;
  double volume(const Mesh& rest, std::span<const glm::vec3> positions);

  std::vector<std::uint32_t> weld_;
  std::vector<LengthEdge> edges_;  // distinct, of non-zero rest length, in mean_relative_edge_change's order
  std::vector<std::pair<std::uint32_t, std::uint32_t>> loop_vertices_;  // (vertex, loop), as first met
  std::vector<CapEdge> caps_;  // the boundary edges, in enclosed_volume's order
  std::vector<glm::dvec3> loop_sum_;
  std::vector<double> loop_count_;
  double rest_volume_ = 0.0;
  std::optional<float> section_height_;
  SurfaceSection section_;
  double rest_radius_ = 0.0;
  std::vector<glm::vec3> skinned_, moved_;
};

}  // namespace skinlab
