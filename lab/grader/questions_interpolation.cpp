// Time and interpolation (part 3.4 of the sheet): Q15 current_key, Q21 lerp and
// slerp, Q22 interpolated, Q23 pose_at.
#include "lab/grader/case_data.hpp"
#include "lab/grader/mistakes.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

namespace {

using ::lab::skeleton_animation;
using ::lab::skeleton_geometry;

const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

std::string joined(const std::vector<int>& values) {
  std::string text;
  for (const int v : values) text += (text.empty() ? "" : ", ") + std::to_string(v);
  return text;
}

Case current_key_case(std::string name, int key_ms, int keys, std::vector<int> elapsed) {
  std::string input = "key_duration_ms " + std::to_string(key_ms) + ", key_count " + std::to_string(keys) +
                      ", elapsed_ms " + joined(elapsed);
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            Output out;
            for (const int e : elapsed)
              out.add_number("current_key(" + std::to_string(e) + ", " + std::to_string(key_ms) + ", " +
                                 std::to_string(keys) + ")",
                             static_cast<double>(call("current_key", t.current_key, e, key_ms, keys)), 0.0);
            return out;
          }};
}

std::vector<Case> current_key_cases(const GradeContext&) {
  std::vector<int> every_37;
  for (int e = 0; e <= 400; e += 37) every_37.push_back(e);
  return {
      current_key_case("4 keys of 500 ms", 500, 4, {0, 1, 499, 500, 1000, 1999, 2000, 2499, 2600, 123456}),
      current_key_case("3 keys of 40 ms", 40, 3, every_37),
      current_key_case("one key", 100, 1, {0, 10, 5000}),
  };
}

Case lerp_case(std::string name, glm::vec3 p1, glm::vec3 p2, std::vector<float> alphas) {
  std::string input = "p1 " + format(p1) + ", p2 " + format(p2);
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            Output out;
            for (const float a : alphas)
              out.add("lerp(p1, p2, " + describe_number(a) + ")", call("lerp", t.lerp, p1, p2, a), 1e-5);
            return out;
          }};
}

Case slerp_case(std::string name, glm::quat q1, glm::quat q2, std::vector<float> alphas) {
  std::string input =
      "q1 " + format(q1) + ", q2 " + format(q2) + " (w, x, y, z), q1.q2 = " + describe_number(glm::dot(q1, q2));
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            Output out;
            for (const float a : alphas)
              out.add_rotation("slerp(q1, q2, " + describe_number(a) + ")", call("slerp", t.slerp, q1, q2, a),
                               kRotationTolerance);
            return out;
          }};
}

std::vector<Case> lerp_slerp_cases(const GradeContext&) {
  CaseRandom random(21);
  const glm::vec3 a = random.vector(5), b = random.vector(5);
  return {
      lerp_case("lerp between two points", {1, 2, 3}, {5, -2, 7}, {0.0f, 0.25f, 1.0f}),
      lerp_case("lerp, random points", a, b, {0.7f}),
      // By hand: 15 degrees about x at alpha = 0.25.
      slerp_case("slerp, 60 degrees apart about x", {1, 0, 0, 0}, turn(kX, 60), {0.0f, 0.25f, 1.0f}),
      slerp_case("slerp, rotations 150 degrees apart", turn(kZ, 10), turn(kZ, 10) * turn(kY, 150),
                 {0.25f, 0.5f, 0.75f}),
      // q2 = -Rx(70) is Rx(70) on the other hemisphere: the short way is Rx(10 + 60 alpha).
      slerp_case("slerp, quaternions on opposite hemispheres (q1.q2 < 0)", turn(kX, 10), -turn(kX, 70), {0.25f, 0.5f}),
  };
}

Case interpolated_case(std::string name, skeleton_geometry a, skeleton_geometry b, float alpha) {
  std::string input = "a " + describe(a) + ", b " + describe(b) + ", alpha " + describe_number(alpha);
  return skeleton_case(std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
    return call("interpolated", t.interpolated, a, b, alpha);
  });
}

std::vector<Case> interpolated_cases(const GradeContext&) {
  CaseRandom random(22);
  const skeleton_geometry a = random.skeleton(3, 5), b = random.skeleton(3, 5);
  skeleton_geometry far = a;  // each rotation 120 degrees on, its quaternion on the other side
  for (::lab::joint_frame& f : far) f.rotation = -(f.rotation * turn(kY, 120));
  return {
      interpolated_case("two poses of 3 joints, halfway", a, b, 0.5f),
      interpolated_case("the same poses, a quarter of the way", a, b, 0.25f),
      interpolated_case("rotations on opposite hemispheres", a, far, 0.3f),
  };
}

Case pose_at_case(std::string name, skeleton_animation animation, ::lab::skeleton_parent_id parents, int key,
                  float alpha) {
  std::string input = "parent_id " + describe(parents) + ", key " + std::to_string(key) + ", alpha " +
                      describe_number(alpha) + ", " + std::to_string(animation.size()) + " keys:";
  for (std::size_t k = 0; k < animation.size(); ++k)
    input += " key " + std::to_string(k) + " " + describe(animation[k]);
  return skeleton_case(std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
    return call("pose_at", t.pose_at, animation, parents, key, alpha);
  });
}

std::vector<Case> pose_at_cases(const GradeContext&) {
  const skeleton_animation bend = lab_reference::cylinder_animation(50);
  const ::lab::skeleton_parent_id chain = {-1, 0, 1};
  CaseRandom random(23);
  skeleton_animation tree;
  for (int k = 0; k < 4; ++k) tree.push_back(random.skeleton(4, 5));
  return {
      pose_at_case("the bend at key 0", bend, chain, 0, 0.0f),
      pose_at_case("the bend, halfway from key 1 to key 2", bend, chain, 1, 0.5f),
      pose_at_case("the bend from its last key back to key 0 (the loop)", bend, chain, 3, 0.25f),
      pose_at_case("4 random keys of a tree of 4 joints", tree, {-1, 0, 0, 2}, 2, 0.3f),
  };
}

}  // namespace

std::vector<Question> interpolation_questions() {
  return {
      {"Q15", "current_key: the key shown after elapsed_ms, looping back to 0 after the last", "current_key",
       "interpolation.cpp",
       "(elapsed_ms / key_duration_ms) % key_count: the key advances every key_duration_ms and "
       "wraps after key_count - 1",
       nullptr, current_key_cases, current_key_mistakes()},
      {"Q21", "lerp and slerp: points, rotations 60 and 150 degrees apart, on opposite hemispheres", "lerp and slerp",
       "interpolation.cpp",
       "p = (1 - alpha) p1 + alpha p2; slerp: theta = acos(q1.q2) after flipping q2 when q1.q2 < 0, then "
       "(sin((1 - alpha) theta) q1 + sin(alpha theta) q2) / sin(theta)",
       nullptr, lerp_slerp_cases, lerp_slerp_mistakes()},
      {"Q22", "interpolated: each joint's translation by lerp and rotation by slerp", "interpolated",
       "interpolation.cpp",
       "joint by joint: translation lerp(a_j.t, b_j.t, alpha), rotation slerp(a_j.q, b_j.q, alpha)",
       "lerp and slerp (Q21)", interpolated_cases, interpolated_mistakes()},
      {"Q23", "pose_at: global frames between key k and the next (looping), local frames interpolated", "pose_at",
       "interpolation.cpp",
       "local_to_global(interpolated(animation[k], animation[(k + 1) % number of keys], alpha), parent_id)",
       "interpolated (Q22) and local_to_global (Q10)", pose_at_cases, pose_at_mistakes()},
  };
}

}  // namespace skinlab::grader
