// Skinning with optimized centres of rotation (Le and Hodgins 2016): the
// precomputation against the formula summed over every triangle, the skinning
// against what hand derivation gives on the cylinder, and the hemisphere tie
// that made the twist clip's last key pop under DQS.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/analysis/deformation_measures.hpp"
#include "core/anim/pose.hpp"
#include "core/error.hpp"
#include "core/model/cylinder.hpp"
#include "core/io/model_loader.hpp"
#include "core/model/subdivision.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/centres_of_rotation.hpp"
#include "core/skin/centres_of_rotation_pair_sums.hpp"
#include "core/skin/centres_of_rotation_skinning.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/skin.hpp"
#include "core/skin/skinning_spans.hpp"
#include "tests/core/test_course_data.hpp"

using namespace skinlab;

namespace {

float model_size(const Model& model) { return compute_bounds(model.mesh.positions).diagonal(); }

Model cylinder(CylinderWeights w) {
  CylinderParams params;
  params.weights = w;
  return make_cylinder(params);
}

// These tests' centres of rotation, kept as a caller of skin() keeps them.
const CentresSource& test_centres() {
  static const CentresCache cache;
  static const CentresSource source{&cache, kDefaultCorSigma};
  return source;
}

std::vector<glm::vec3> skinned(const Model& model, const Pose& pose, SkinningMethod method) {
  std::vector<glm::vec3> p, n;
  skin(model, pose, method, p, n, nullptr, skinning_centres(test_centres(), model, pose, method).get());
  return p;
}

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  REQUIRE(a.size() == b.size());
  float d = 0.0f;
  for (std::size_t v = 0; v < a.size(); ++v) d = std::max(d, glm::length(a[v] - b[v]));
  return d;
}

// The formula summed over every triangle, plainly: each triangle's dense mean
// weight vector, a_t and v_t, then per vertex s(w_i, w_t) over the ordered pairs
// of the vertex's joints (the other terms carry a factor w_ij = 0).
struct ExactCentres {
  std::size_t joint_count = 0;
  std::vector<double> triangle_weights;  // joint_count per triangle
  std::vector<double> area;
  std::vector<glm::dvec3> mean;

  explicit ExactCentres(const Model& m) : joint_count(static_cast<std::size_t>(m.joint_count())) {
    for (std::size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3) {
      glm::dvec3 c[3];
      const std::size_t base = triangle_weights.size();
      triangle_weights.resize(base + joint_count, 0.0);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t v = m.mesh.indices[t + k];
        c[k] = glm::dvec3(m.mesh.positions[v]);
        for (std::size_t i = 0; i < kMaxInfluences; ++i)
          triangle_weights[base + static_cast<std::size_t>(m.weights.joints[v * kMaxInfluences + i])] +=
              m.weights.weights[v * kMaxInfluences + i] / 3.0;
      }
      area.push_back(0.5 * glm::length(glm::cross(c[1] - c[0], c[2] - c[0])));
      mean.push_back((c[0] + c[1] + c[2]) / 3.0);
    }
  }

  std::optional<glm::dvec3> centre(const Model& m, std::size_t v, double sigma) const {
    std::vector<std::pair<std::size_t, double>> wp;
    for (std::size_t i = 0; i < kMaxInfluences; ++i)
      if (const float w = m.weights.weights[v * kMaxInfluences + i]; w != 0.0f)
        wp.emplace_back(static_cast<std::size_t>(m.weights.joints[v * kMaxInfluences + i]), w);
    double den = 0.0;
    glm::dvec3 num(0.0);
    for (std::size_t t = 0; t < area.size(); ++t) {
      const double* wt = &triangle_weights[t * joint_count];
      double s = 0.0;
      for (const auto& [j, wj] : wp)
        for (const auto& [k, wk] : wp) {
          if (j == k) continue;
          const double d = wj * wt[k] - wk * wt[j];
          s += wj * wk * wt[j] * wt[k] * std::exp(-d * d / (sigma * sigma));
        }
      den += s * area[t];
      num += s * area[t] * mean[t];
    }
    if (!(den > 0.0)) return std::nullopt;
    return num / den;
  }
};

// The fast precomputation against the formula over every triangle, on `samples`
// of the model's vertices that blend two joints or more (spread over the mesh).
// Returns the worst distance.
double check_against_exact(const Model& model, std::size_t samples, int weight_grid = kCorAutoGrid) {
  const CentresOfRotation fast = compute_centres_of_rotation(model.mesh.positions, model.weights, model.mesh,
                                                             model.weights, kDefaultCorSigma, 2, {}, weight_grid);
  std::vector<std::size_t> blended;
  for (std::size_t v = 0; v < model.mesh.vertex_count(); ++v)
    if (std::count_if(&model.weights.weights[v * kMaxInfluences], &model.weights.weights[(v + 1) * kMaxInfluences],
                      [](float w) { return w != 0.0f; }) >= 2)
      blended.push_back(v);
  REQUIRE(blended.size() >= samples);
  const double tolerance = 1e-4 * static_cast<double>(model_size(model));
  const ExactCentres exact_centres(model);
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const std::size_t v = blended[i * blended.size() / samples];
    const auto exact = exact_centres.centre(model, v, kDefaultCorSigma);
    // A vertex without a similar triangle keeps itself (LBS), in both.
    const glm::dvec3 want = exact ? *exact : glm::dvec3(model.mesh.positions[v]);
    worst = std::max(worst, glm::length(glm::dvec3(fast.centres[v]) - want));
    ++checked;
  }
  INFO(model.name << ": worst " << worst << " over " << checked << " vertices, tolerance " << tolerance);
  CHECK(worst <= tolerance);
  return worst;
}

}  // namespace

TEST_CASE("the weight similarity is the paper's, by hand", "[centres_of_rotation]") {
  const double half[2] = {0.5, 0.5}, quarter[2] = {0.25, 0.75}, one[2] = {1.0, 0.0};
  // Equal vectors: exp(0) = 1, two ordered pairs of 0.5^4.
  CHECK(weight_similarity(half, half, 0.1) == Approx(2 * 0.0625));
  // (0.5, 0.5) against (0.25, 0.75): products 0.5 0.5 0.25 0.75, difference 0.5 0.75 - 0.5 0.25 = 0.25.
  CHECK(weight_similarity(half, quarter, 0.1) == Approx(2 * 0.046875 * std::exp(-0.0625 / 0.01)));
  // A vertex on one joint shares no pair with anything.
  CHECK(weight_similarity(one, half, 0.1) == 0.0);
}

TEST_CASE("the precomputation gives the formula summed over every triangle",
          "[centres_of_rotation][own_cat][course_cat]") {
  ModelRequest request;
  request.model = "cat";
  check_against_exact(load_model(request), 300);
  check_against_exact(course_test::cat(), 300);
  check_against_exact(cylinder(CylinderWeights::smooth), 200);
}

TEST_CASE("on a large model the binned evaluation stays within 1e-4 of the size of the exact one",
          "[centres_of_rotation][own_cat][large]") {
  // The project's cat subdivided once (32,710 vertices, 65,376 triangles): past
  // kCorExactWork terms, so the automatic choice bins the pairs' weights.
  ModelRequest request;
  request.model = "cat";
  const Model large = subdivided(load_model(request));
  const CentresOfRotation binned =
      compute_centres_of_rotation(large.mesh.positions, large.weights, large.mesh, large.weights, kDefaultCorSigma, 2);
  CHECK(binned.weight_grid == kCorGrid);
  check_against_exact(large, 300);
}

TEST_CASE("the sums' exp is std::exp's within 1e-9 relative", "[centres_of_rotation]") {
  double worst = 0.0;
  for (double t = 0.0; t >= -700.0; t -= 0.0137)
    worst = std::max(worst, std::abs(exp_nonpositive(t) / std::exp(t) - 1.0));
  CHECK(worst < 1e-9);
  CHECK(exp_nonpositive(0.0) == 1.0);
  CHECK(exp_nonpositive(-1e4) == exp_nonpositive(-700.0));  // clamped: far below any term that counts
}

TEST_CASE("the linear cylinder's centres lie on its axis, each at its own ring's height",
          "[centres_of_rotation][cylinder]") {
  // Every ring has one weight vector (w1 = z / L), the tube is symmetric about
  // its axis, so the weighted mean of the triangles' centres lies on the axis.
  const Model model = cylinder(CylinderWeights::linear);
  const CentresOfRotation c =
      compute_centres_of_rotation(model.mesh.positions, model.weights, model.mesh, model.weights);
  CHECK(c.single_joint == 2 * 41);  // the end rings (w1 = 0 and 1): 40 samples and the seam copy each
  CHECK(c.fallbacks == 0);
  CHECK(c.distinct_weights == 38);  // one row per other ring
  for (std::size_t v = 0; v < model.mesh.vertex_count(); ++v) {
    const glm::vec3 p = model.mesh.positions[v];
    if (p.z == 0.0f || p.z == 50.0f) continue;
    REQUIRE(std::hypot(c.centres[v].x, c.centres[v].y) < 1e-4f);
    // s grows with the triangle's w_0 w_1, largest at the middle: each centre is
    // drawn from its ring towards z = L / 2, never past it.
    const float z = c.centres[v].z;
    if (p.z < 25.0f) REQUIRE((z >= p.z && z <= 25.0f));
    if (p.z > 25.0f) REQUIRE((z <= p.z && z >= 25.0f));
  }
}

TEST_CASE("a point with no similar triangle falls back to linear blend skinning, counted",
          "[centres_of_rotation][cylinder]") {
  const Model model = cylinder(CylinderWeights::linear);
  // Joints 0 and 2: no triangle of the linear cylinder carries joint 2.
  const glm::vec3 points[2] = {{4, 0, 10}, {4, 0, 20}};
  SkinWeights w;
  w.resize(2);
  w.set(0, 0, 0, 0.5f);
  w.set(0, 1, 2, 0.5f);
  w.set(1, 0, 0, 0.5f);
  w.set(1, 1, 1, 0.5f);
  const CentresOfRotation c = compute_centres_of_rotation(points, w, model.mesh, model.weights);
  CHECK(c.fallbacks == 1);
  CHECK(c.centres[0] == points[0]);
  CHECK(c.centres[1] != points[1]);
  REQUIRE_THROWS_AS(compute_centres_of_rotation(points, w, model.mesh, model.weights, 0.0f), Error);
}

TEST_CASE("a vertex with all its weight on one joint goes exactly to S_j p", "[centres_of_rotation][own_cat]") {
  ModelRequest request;
  request.model = "cat";
  const Model model = load_model(request);
  Pose pose;
  evaluate_pose(model, 0, 12.5, ClipEnd::loop, pose);
  const std::vector<glm::vec3> p = skinned(model, pose, SkinningMethod::centres_of_rotation);
  std::size_t single = 0;
  for (std::size_t v = 0; v < model.mesh.vertex_count(); ++v)
    for (int i = 0; i < kMaxInfluences; ++i)
      if (model.weights.weights[v * kMaxInfluences + static_cast<std::size_t>(i)] == 1.0f) {
        const auto j = static_cast<std::size_t>(model.weights.joints[v * kMaxInfluences + static_cast<std::size_t>(i)]);
        REQUIRE(p[v] == glm::vec3(pose.skinning[j] * glm::vec4(model.mesh.positions[v], 1.0f)));
        ++single;
      }
  CHECK(single > 100);
}

TEST_CASE("with rigid weights the three methods agree", "[centres_of_rotation][cylinder]") {
  const Model model = cylinder(CylinderWeights::rigid);
  const float tolerance = 1e-5f * model_size(model);
  Pose pose;
  for (const char* clip : {"bend", "twist"})
    for (const double frame : {1.0, 2.5, 3.0}) {
      evaluate_pose(model, model.find_clip(clip), frame, ClipEnd::clamp, pose);
      const std::vector<glm::vec3> lbs = skinned(model, pose, SkinningMethod::linear_blend);
      CHECK(max_distance(skinned(model, pose, SkinningMethod::dual_quaternion), lbs) <= tolerance);
      CHECK(max_distance(skinned(model, pose, SkinningMethod::centres_of_rotation), lbs) <= tolerance);
    }
}

TEST_CASE("the twisted linear cylinder keeps its radius under cor, at 90 and 180 degrees",
          "[centres_of_rotation][cylinder]") {
  // Each ring's centre is on the axis, which the twist leaves in place: the ring
  // turns rigidly about it, radius unchanged (where LBS gives |1 - 2w| r at 180).
  const Model model = cylinder(CylinderWeights::linear);
  Pose pose;
  for (const double frame : {1.5, 3.0}) {
    evaluate_pose(model, model.find_clip("twist"), frame, ClipEnd::clamp, pose);
    const DeformationMeasures m =
        measure_deformation(model, pose, SkinningMethod::centres_of_rotation, 25.0f, test_centres());
    REQUIRE(m.radius_ratio);
    INFO("frame " << frame);
    CHECK(*m.radius_ratio == Approx(1.0).margin(1e-5));
    for (const glm::vec3& p : skinned(model, pose, SkinningMethod::centres_of_rotation))
      REQUIRE(std::fabs(std::hypot(p.x, p.y) - 4.0f) < 1e-4f);
  }
}

TEST_CASE("the bent cylinder's outer elbow does not bulge under cor as under dqs", "[centres_of_rotation][cylinder]") {
  // Bend clip at 90 degrees about x through the joint J = (0, 0, 25); the tube
  // bends towards -y, so its outer side is the rest line y = +r. The rings next to
  // the joint sit at z = 25 +- d, d = 25 / 39 (40 rings over L = 50). DQS turns
  // them rigidly about J: the outer points keep their rest distance from J,
  // sqrt(r^2 + d^2) = 1.0128 r, a bulge. CoR turns each ring about its own
  // centre on the axis and carries that centre by LBS, inwards: within 1% of r.
  const Model model = cylinder(CylinderWeights::linear);
  Pose pose;
  evaluate_pose(model, model.find_clip("bend"), 3.0, ClipEnd::clamp, pose);
  const std::vector<glm::vec3> dqs = skinned(model, pose, SkinningMethod::dual_quaternion);
  const std::vector<glm::vec3> cor = skinned(model, pose, SkinningMethod::centres_of_rotation);
  const glm::vec3 joint(0, 0, 25);
  const float r = 4.0f, d = 25.0f / 39.0f;
  std::size_t outer = 0;
  for (std::size_t v = 0; v < model.mesh.vertex_count(); ++v) {
    const glm::vec3 p = model.mesh.positions[v];
    if (std::fabs(p.y - r) > 1e-4f || std::fabs(std::fabs(p.z - 25.0f) - d) > 1e-3f) continue;
    ++outer;
    CHECK(glm::length(dqs[v] - joint) == Approx(std::sqrt(r * r + d * d)).epsilon(1e-5));
    const float cor_distance = glm::length(cor[v] - joint);
    INFO("cor: outer elbow point at " << cor_distance << " from the joint, r = " << r);
    CHECK(std::fabs(cor_distance - r) <= 0.01f * r);
  }
  CHECK(outer == 2);
}

TEST_CASE("a rotation within rounding of the other hemisphere does not flip the blend", "[dual_quaternion][skinning]") {
  // The 180-degree twist as float trigonometry stored it, w = cos(90 deg) = -4.4e-8,
  // and as it is meant, w = 0: the same blend, not the other way round.
  const std::int32_t joints[kMaxInfluences] = {0, 1, 0, 0, 0, 0};
  const float weights[kMaxInfluences] = {0.5f, 0.5f, 0, 0, 0, 0};
  const glm::vec3 p(4, 0, 25);
  glm::vec3 turned[2];
  for (int k = 0; k < 2; ++k) {
    const float w = k == 0 ? -4.371139e-8f : 0.0f;
    const DualQuaternion palette[2] = {to_dual_quaternion(RigidFrame{}),
                                       to_dual_quaternion(RigidFrame{glm::quat(w, 0, 0, 1), glm::vec3(0)})};
    turned[k] = transform_point(blend_dual_quaternions(joints, weights, palette), p);
  }
  CHECK(glm::length(turned[0] - turned[1]) < 1e-5f);
  // Halfway from the identity to a half turn about z: a quarter turn, +x to +y.
  CHECK(glm::length(turned[1] - glm::vec3(0, 4, 25)) < 1e-5f);
  // The key itself is built exact.
  CHECK(axis_angle({0, 0, 1}, 180.0f).w == 0.0f);
  CHECK(axis_angle({0, 0, 1}, 360.0f).w == -1.0f);
}

TEST_CASE("the twist clip does not pop at its last key under dqs and cor", "[centres_of_rotation][cylinder]") {
  const Model model = cylinder(CylinderWeights::linear);
  Pose before, at;
  evaluate_pose(model, model.find_clip("twist"), 2.999, ClipEnd::clamp, before);
  evaluate_pose(model, model.find_clip("twist"), 3.0, ClipEnd::clamp, at);
  for (const SkinningMethod m : {SkinningMethod::dual_quaternion, SkinningMethod::centres_of_rotation}) {
    INFO(skinning_method_name(m));
    CHECK(max_distance(skinned(model, before, m), skinned(model, at, m)) < 0.02f);
  }
}

TEST_CASE("the centres are computed once per rest mesh, weight set and sigma", "[centres_of_rotation][cylinder]") {
  Model model = cylinder(CylinderWeights::smooth);
  const CentresCache cache;
  CHECK_FALSE(cache.find_model_centres(model, kDefaultCorSigma));  // never computes
  const auto first = cache.model_centres(model, kDefaultCorSigma);
  CHECK(cache.model_centres(model, kDefaultCorSigma) == first);  // the same, not recomputed
  CHECK(cache.find_model_centres(model, kDefaultCorSigma) == first);
  CHECK(cache.lookups() == 4);  // one a call, each a fingerprint of the mesh and weights
  // Another sigma: other centres, as compute_centres_of_rotation gives them for it.
  const auto wider = cache.model_centres(model, 0.3f);
  CHECK(wider != first);
  CHECK(wider->sigma == 0.3f);
  CHECK(wider->centres ==
        compute_centres_of_rotation(model.mesh.positions, model.weights, model.mesh, model.weights, 0.3f, 1).centres);
  CHECK(wider->centres != first->centres);
  CHECK(cache.model_centres(model, kDefaultCorSigma) == first);  // both kept
  // The model's own vertices and weights as points: its mesh centres.
  CHECK(cache.point_centres(model, model.mesh.positions, model.weights, kDefaultCorSigma) == first);
  model.weights = cylinder_weights(model.mesh, CylinderWeights::linear, 50.0f, 10.0f);
  const auto changed = cache.model_centres(model, kDefaultCorSigma);
  CHECK(changed != first);
  CHECK(changed->centres != first->centres);
  // Another cache holds none of them: nothing is shared behind its owner's back.
  CHECK_FALSE(CentresCache().find_model_centres(model, kDefaultCorSigma));
}

TEST_CASE("skin() by cor needs the caller's centres", "[centres_of_rotation][cylinder]") {
  const Model model = cylinder(CylinderWeights::linear);
  Pose pose;
  evaluate_pose(model, model.find_clip("bend"), 3.0, ClipEnd::clamp, pose);
  std::vector<glm::vec3> p, n;
  CHECK_THROWS_WITH(skin(model, pose, SkinningMethod::centres_of_rotation, p, n),
                    Catch::Contains("was given no centres"));
  CHECK_THROWS_WITH(skinning_centres(CentresSource{}, model, pose, SkinningMethod::centres_of_rotation),
                    Catch::Contains("no CentresCache"));
  // The other methods need none, and none are looked up for them.
  CHECK_FALSE(skinning_centres(CentresSource{}, model, pose, SkinningMethod::dual_quaternion));
  skin(model, pose, SkinningMethod::dual_quaternion, p, n);
}

TEST_CASE("skin() skins about the centres its caller holds", "[centres_of_rotation][cylinder]") {
  // The renderer passes the centres it holds (no lookup a frame): skin() must use
  // those, not the cache's. Centres moved 2 along y (across the bend's axis, x) give
  // the job's own result about them, and not the cached centres' result.
  const Model model = cylinder(CylinderWeights::linear);
  Pose pose;
  evaluate_pose(model, model.find_clip("bend"), 3.0, ClipEnd::clamp, pose);
  CentresOfRotation moved = *test_centres().model_centres(model);
  for (glm::vec3& c : moved.centres) c.y += 2.0f;
  std::vector<glm::vec3> p, n;
  skin(model, pose, SkinningMethod::centres_of_rotation, p, n, nullptr, &moved);
  std::vector<glm::vec3> want_p(p.size()), want_n(n.size());
  CentresOfRotationSkinningJob job;
  set_spans(job, model.mesh.positions, model.mesh.normals, model.weights, want_p, want_n);
  job.centres = moved.centres;
  job.dual_quaternions = pose.dual_quaternions;
  job.skinning_matrices = pose.skinning;
  REQUIRE(job.run());
  CHECK(p == want_p);
  CHECK(n == want_n);
  CHECK(max_distance(p, skinned(model, pose, SkinningMethod::centres_of_rotation)) > 0.1f);
}

TEST_CASE("cor refuses a non-uniform joint scale by the joint's name", "[centres_of_rotation][cylinder]") {
  const Model model = cylinder(CylinderWeights::linear);
  Pose pose;
  evaluate_pose(model, 1, 1.5, ClipEnd::clamp, pose);
  pose.skinning[1][2] *= 1.5f;
  update_dual_quaternions(model, pose);
  std::vector<glm::vec3> p, n;
  try {
    skin(model, pose, SkinningMethod::centres_of_rotation, p, n);
    FAIL("cor took a non-uniform scale");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("joint 'joint1' has a non-uniform scale") &&
                             Catch::Contains("skinning with centres of rotation"));
  }
}

TEST_CASE("cor blends a uniform joint scale as dqs does", "[centres_of_rotation][cylinder]") {
  // Every S_j scaled by 2.5 about the origin: each vertex lands at 2.5 times where
  // the unscaled model puts it (the rotations unchanged, the centres' LBS scaled).
  const Model rigid = cylinder(CylinderWeights::linear);
  Pose pose;
  evaluate_pose(rigid, rigid.find_clip("bend"), 2.0, ClipEnd::clamp, pose);
  const std::vector<glm::vec3> want = skinned(rigid, pose, SkinningMethod::centres_of_rotation);
  Model scaled = rigid;
  scaled.has_scale = true;
  for (glm::mat4& s : pose.skinning) s = glm::scale(glm::mat4(1.0f), glm::vec3(2.5f)) * s;
  update_dual_quaternions(scaled, pose);
  REQUIRE(pose.dual_quaternions_valid);
  const std::vector<glm::vec3> got = skinned(scaled, pose, SkinningMethod::centres_of_rotation);
  for (std::size_t v = 0; v < want.size(); v += 7) REQUIRE(glm::length(got[v] - 2.5f * want[v]) < 1e-4f);
}

TEST_CASE("the weight grid skins within 1e-4 of the size of the exact centres",
          "[centres_of_rotation][own_cat][course_cat]") {
  // What a large model gets (kCorAutoGrid past kCorExactWork terms), tried on the
  // cats at kCorGrid and at half of it: the skinned surface in a walking pose
  // against the one the exact centres give. (The centres themselves may move more
  // for a vertex all but rigid on one joint, whose position hardly depends on its centre.)
  ModelRequest request;
  request.model = "cat";
  const Model own = load_model(request);
  for (const Model* model : {&own, &course_test::cat()}) {
    Pose pose;
    evaluate_pose(*model, 0, 10.0, ClipEnd::loop, pose);
    const auto skin_with = [&](const CentresOfRotation& c) {
      std::vector<glm::vec3> p(model->mesh.vertex_count()), n(model->mesh.vertex_count());
      CentresOfRotationSkinningJob job;
      job.rest_positions = model->mesh.positions;
      job.rest_normals = model->mesh.normals;
      job.joints = model->weights.joints;
      job.weights = model->weights.weights;
      job.centres = c.centres;
      job.dual_quaternions = pose.dual_quaternions;
      job.skinning_matrices = pose.skinning;
      job.positions = p;
      job.normals = n;
      REQUIRE(job.run());
      return p;
    };
    const CentresOfRotation exact = compute_centres_of_rotation(model->mesh.positions, model->weights, model->mesh,
                                                                model->weights, kDefaultCorSigma, 2, {}, 0);
    CHECK(exact.weight_grid == 0);
    const std::vector<glm::vec3> want = skin_with(exact);
    for (const int g : {kCorGrid, kCorGrid / 2}) {
      const CentresOfRotation grid = compute_centres_of_rotation(model->mesh.positions, model->weights, model->mesh,
                                                                 model->weights, kDefaultCorSigma, 2, {}, g);
      CHECK(grid.weight_grid == g);
      CHECK(grid.fallbacks == exact.fallbacks);
      const std::vector<glm::vec3> got = skin_with(grid);
      float worst = 0.0f;
      for (std::size_t v = 0; v < got.size(); ++v) worst = std::max(worst, glm::length(got[v] - want[v]));
      INFO(model->name << ": grid " << g << ", worst " << worst << ", size " << model_size(*model));
      CHECK(worst <= 1e-4f * model_size(*model));
    }
  }
}
