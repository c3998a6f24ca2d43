// The course's cat (../shared/tp-cat) as loaded, checked against an independent
// reading of its files and against what a correct skinning of it must do.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/io/course_skeleton.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "tests/core/test_course_data.hpp"

using namespace skinlab;
using course_test::cat;
using course_test::raw_lines;
using course_test::tp_cat_dir;

namespace {

std::string file(const char* name) { return tp_cat_dir() + "/" + name; }

double quat_norm(const std::vector<double>& row, std::size_t at) {
  return std::sqrt(row[at] * row[at] + row[at + 1] * row[at + 1] + row[at + 2] * row[at + 2] +
                   row[at + 3] * row[at + 3]);
}

// The angle in degrees of the rotation from a to b, accurate for small angles too
// (acos of w near 1 is not).
double degrees_between(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::conjugate(glm::dquat(a)) * glm::dquat(b);
  return glm::degrees(2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w)));
}

// Unique undirected edges of the triangles.
std::vector<std::pair<std::uint32_t, std::uint32_t>> edges(const Mesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> set;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
      set.insert({std::min(a, b), std::max(a, b)});
    }
  return {set.begin(), set.end()};
}

// Mean over the edges of |l - l_rest| / l_rest.
double mean_edge_change(const Mesh& rest, const std::vector<glm::vec3>& posed,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& e) {
  double sum = 0.0;
  for (const auto& [a, b] : e) {
    const double l0 = glm::length(rest.positions[a] - rest.positions[b]);
    const double l1 = glm::length(posed[a] - posed[b]);
    sum += std::abs(l1 - l0) / l0;
  }
  return sum / static_cast<double>(e.size());
}

// The cat skinned at key `k` of its clip with the bind frames `bind`.
std::vector<glm::vec3> skin_key(const std::vector<RigidFrame>& bind, int k) {
  Model m = cat();
  m.bind_global = bind;
  compute_inverse_bind(m);
  Pose pose;
  evaluate_pose(m, 0, k, ClipEnd::clamp, pose);
  std::vector<glm::vec3> positions, normals;
  skin_linear_blend(m, pose, positions, normals);
  return positions;
}

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // How far p lies outside the box (0 inside).
  float outside(const glm::vec3& p) const { return glm::length(glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f))); }
};

// Per joint: the box of the vertices it drives at all, and of those it drives most.
void joint_boxes(const Model& m, std::vector<Box>& any, std::vector<Box>& most) {
  any.assign(static_cast<std::size_t>(m.joint_count()), Box{});
  most = any;
  for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v) {
    int top = -1;
    float top_w = 0.0f;
    for (int i = 0; i < kMaxInfluences; ++i) {
      const int j = m.weights.joints[v * kMaxInfluences + i];
      const float w = m.weights.weights[v * kMaxInfluences + i];
      if (w > 0.0f) any[static_cast<std::size_t>(j)].add(m.mesh.positions[v]);
      if (w > top_w) {
        top_w = w;
        top = j;
      }
    }
    most[static_cast<std::size_t>(top)].add(m.mesh.positions[v]);
  }
}

}  // namespace

TEST_CASE("the course's cat loads with the counts its files hold", "[course][cat][course_cat]") {
  const Model& m = cat();
  CHECK(m.mesh.vertex_count() == 5489);
  CHECK(m.mesh.triangle_count() == 8898);
  CHECK(m.mesh.normals.size() == 5489);
  CHECK(m.mesh.uvs.size() == 5489);
  CHECK(m.joint_count() == 39);
  REQUIRE(m.clips.size() == 1);
  CHECK(m.clips[0].name == "cat");
  CHECK(m.clips[0].key_count() == 299);
  CHECK(m.clips[0].fps == 30.0f);
  CHECK(m.skeleton.names[0] == "spine_root");
  CHECK(m.skeleton.names[25] == "eyelid_upper_R");
  CHECK(m.skeleton.names[38] == "muzzle_L");
  CHECK(std::filesystem::path(m.texture_path).filename() == "cat.png");
  CHECK_FALSE(validate(m).has_value());
}

TEST_CASE("the cat's positions, uvs, normals and faces are the file's, in its order", "[course][cat][course_cat]") {
  const Model& m = cat();
  const auto v = raw_lines(file("cat.obj"), "v");
  const auto vt = raw_lines(file("cat.obj"), "vt");
  const auto vn = raw_lines(file("cat.obj"), "vn");
  REQUIRE(v.size() == m.mesh.vertex_count());
  for (std::size_t i = 0; i < v.size(); ++i) {
    INFO("v " << i + 1);
    for (int k = 0; k < 3; ++k) REQUIRE(m.mesh.positions[i][k] == Approx(v[i][k]).margin(1e-6));
    // The course's faces use index i for v, vt and vn alike.
    for (int k = 0; k < 2; ++k) REQUIRE(m.mesh.uvs[i][k] == Approx(vt[i][k]).margin(1e-6));
    for (int k = 0; k < 3; ++k) REQUIRE(m.mesh.normals[i][k] == Approx(vn[i][k]).margin(1e-6));
  }
  std::ifstream in(file("cat.obj"));
  std::vector<std::uint32_t> faces;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream s(line.substr(2));
    for (std::string corner; s >> corner;) faces.push_back(static_cast<std::uint32_t>(std::stoul(corner) - 1));
  }
  REQUIRE(faces == m.mesh.indices);
}

TEST_CASE("the cat's weights are normalized, their sums as written kept", "[course][cat][course_cat]") {
  const Model& m = cat();
  const auto sk = raw_lines(file("cat.obj"), "sk");
  REQUIRE(sk.size() == 5489);
  double lo = 1e9, hi = -1e9;
  for (std::size_t v = 0; v < sk.size(); ++v) {
    double sum = 0.0, loaded = 0.0;
    for (int i = 0; i < 6; ++i) {
      sum += sk[v][2 * i + 1];
      REQUIRE(m.weights.joints[v * 6 + i] == static_cast<int>(sk[v][2 * i]));
      loaded += m.weights.weights[v * 6 + i];
    }
    for (int i = 0; i < 6; ++i) REQUIRE(m.weights.weights[v * 6 + i] == Approx(sk[v][2 * i + 1] / sum).margin(1e-6));
    REQUIRE(loaded == Approx(1.0).margin(1e-5));
    lo = std::min(lo, sum);
    hi = std::max(hi, sum);
  }
  // docs/formats.md's measured range: 0.99999 to 1.0216.
  CHECK(lo == Approx(0.99999).margin(2e-5));
  CHECK(hi == Approx(1.0216).margin(1e-4));
  CHECK(m.loaded_weight_sum_min == Approx(lo).margin(1e-6));
  CHECK(m.loaded_weight_sum_max == Approx(hi).margin(1e-6));
}

TEST_CASE("the cat's quaternions are stored unnormalized and loaded as unit rotations", "[course][cat][course_cat]") {
  const Model& m = cat();
  const auto skeleton = raw_lines(file("cat_bind_pose.skeleton"), "");
  const auto anim = raw_lines(file("cat.animations"), "");
  REQUIRE(skeleton.size() == 39);
  REQUIRE(anim.size() == 39 * 299);
  double lo = 1e9, hi = 0.0;
  for (const auto& row : skeleton) {
    lo = std::min(lo, quat_norm(row, 4));
    hi = std::max(hi, quat_norm(row, 4));
  }
  const Clip& clip = m.clips[0];
  for (std::size_t i = 0; i < anim.size(); ++i) {
    const double n = quat_norm(anim[i], 3);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    const glm::quat& q = clip.keys[i].rotation;
    INFO("animation line " << i);
    REQUIRE(glm::length(q) == Approx(1.0f).margin(1e-5));
    // Same rotation, same sign as written.
    REQUIRE(q.x == Approx(anim[i][3] / n).margin(1e-5));
    REQUIRE(q.w == Approx(anim[i][6] / n).margin(1e-5));
  }
  // Measured: the skeleton's are unit, the animation's run from 0.107 to 1.2196.
  CHECK(lo < 0.11);
  CHECK(hi > 1.2);
  for (const RigidFrame& b : m.bind_global) CHECK(glm::length(b.rotation) == Approx(1.0f).margin(1e-5));
}

TEST_CASE("between frames whose signs flip the cat's joints take the short way", "[course][cat][course_cat]") {
  const Clip& clip = cat().clips[0];
  const auto anim = raw_lines(file("cat.animations"), "");
  // The data: joint 15's quaternion changes sign from frame 10 to 11 in the file.
  const auto& a = anim[10 * 39 + 15];
  const auto& b = anim[11 * 39 + 15];
  REQUIRE(a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6] < 0.0);
  int flips = 0;
  std::vector<RigidFrame> half(39);
  for (int k = 0; k + 1 < clip.key_count(); ++k) {
    sample(clip, k + 0.5, ClipEnd::clamp, half);
    for (int j = 0; j < 39; ++j) {
      const glm::quat qa = clip.key(k)[static_cast<std::size_t>(j)].rotation;
      const glm::quat qb = clip.key(k + 1)[static_cast<std::size_t>(j)].rotation;
      flips += glm::dot(qa, qb) < 0.0f;
      // Halfway, a joint is half the short turn from each key: a swing the long
      // way round would put it more than 90 degrees from both.
      const double step = degrees_between(qa, qb);
      const glm::quat q = half[static_cast<std::size_t>(j)].rotation;
      INFO("frame " << k << ".5 joint " << j);
      REQUIRE(degrees_between(qa, q) == Approx(step / 2).margin(0.01));
      REQUIRE(degrees_between(qb, q) == Approx(step / 2).margin(0.01));
    }
    if (k == 10) {
      CHECK(degrees_between(clip.key(10)[15].rotation, half[15].rotation) < 10.0);
    }
  }
  CHECK(flips == 16);  // docs/formats.md's count
}

TEST_CASE("the bind-pose file holds global frames applied translation first", "[course][cat][course_cat][bind]") {
  // Five readings of cat_bind_pose.skeleton's "parent x y z q" lines, B_j each.
  const std::vector<CourseSkeletonLine> lines = read_course_skeleton_lines(file("cat_bind_pose.skeleton"));
  std::vector<int> parents;
  std::vector<RigidFrame> as_written;
  for (const auto& l : lines) {
    parents.push_back(l.parent);
    as_written.push_back({l.rotation, l.xyz});
  }
  struct Reading {
    const char* name;
    std::vector<RigidFrame> bind;
  };
  std::vector<Reading> readings;
  {
    std::vector<RigidFrame> chosen;
    for (const auto& l : lines) chosen.push_back(course_bind_frame(l));
    readings.push_back({"global, x -> q (x + t) (the loader's)", chosen});
  }
  readings.push_back({"global, x -> q x + t", as_written});
  readings.push_back({"local to the parent, x -> q x + t", local_to_global(parents, as_written)});
  readings.push_back({"inverse global", inverse(as_written)});
  readings.push_back({"inverse local", local_to_global(parents, inverse(as_written))});
  REQUIRE(cat().bind_global.size() == readings[0].bind.size());
  for (std::size_t j = 0; j < lines.size(); ++j)
    REQUIRE(glm::length(cat().bind_global[j].translation - readings[0].bind[j].translation) < 1e-5f);

  std::vector<Box> any, most;
  joint_boxes(cat(), any, most);
  const Clip& clip = cat().clips[0];
  const auto e = edges(cat().mesh);
  for (std::size_t r = 0; r < readings.size(); ++r) {
    const std::vector<RigidFrame>& b = readings[r].bind;
    int inside = 0, bones = 0;
    float worst_most = 0.0f;
    for (std::size_t j = 0; j < b.size(); ++j) {
      inside += any[j].outside(b[j].translation) == 0.0f;
      worst_most = std::max(worst_most, most[j].outside(b[j].translation));
      // Bone lengths: the bind pose's local translations against the animation's.
      if (parents[j] < 0) continue;
      const RigidFrame local = inverse(b[static_cast<std::size_t>(parents[j])]) * b[j];
      bones += std::abs(glm::length(local.translation) - glm::length(clip.key(0)[j].translation)) < 0.01f;
    }
    const double stretch = mean_edge_change(cat().mesh, skin_key(b, 0), e);
    INFO(readings[r].name << ": " << inside << " joints inside the box of the vertices they drive, " << bones
                          << " of 38 bones as long as the animation's, the farthest " << worst_most
                          << " units from its own vertices' box, edges changed by " << 100 * stretch << "% at frame 0");
    if (r == 0) {
      CHECK(inside == 39);
      CHECK(worst_most < 5.0f);  // the cat is 70 units long
      CHECK(bones >= 36);        // all but the two hips, which the animation moves
      CHECK(stretch < 0.05);
    } else {
      CHECK(inside <= 5);
      CHECK(worst_most > 10.0f);
      CHECK(bones <= 5);
      CHECK(stretch > 1.0);
    }
  }
}

TEST_CASE("each joint of the cat's bind pose lies among the vertices it drives", "[course][cat][course_cat][bind]") {
  const Model& m = cat();
  std::vector<Box> any, most;
  joint_boxes(m, any, most);
  for (int j = 0; j < m.joint_count(); ++j) {
    const glm::vec3 p = m.bind_global[static_cast<std::size_t>(j)].translation;
    INFO(m.skeleton.names[static_cast<std::size_t>(j)] << " at (" << p.x << ", " << p.y << ", " << p.z << ")");
    // Inside the box of every vertex it moves. A joint sits at the root of the
    // part it drives most, so that part's box may start a little past it: within
    // 5 units (the cat is 70 long; spine_mid, whose 14 vertices lie under the
    // belly, is the farthest at 4.5).
    CHECK(any[static_cast<std::size_t>(j)].outside(p) == 0.0f);
    CHECK(most[static_cast<std::size_t>(j)].outside(p) < 5.0f);
  }
}

TEST_CASE("the skinned cat keeps its edge lengths within 5% on every frame", "[course][cat][course_cat][slow]") {
  const Model& m = cat();
  const auto e = edges(m.mesh);
  Pose pose;
  std::vector<glm::vec3> positions, normals;
  double worst = 0.0;
  int worst_frame = -1;
  for (int k = 0; k < m.clips[0].key_count(); ++k) {
    evaluate_pose(m, 0, k, ClipEnd::clamp, pose);
    skin_linear_blend(m, pose, positions, normals);
    const double change = mean_edge_change(m.mesh, positions, e);
    if (change > worst) {
      worst = change;
      worst_frame = k;
    }
  }
  INFO("the worst frame is " << worst_frame << ": " << 100 * worst << "%");
  CHECK(worst < 0.05);
  CHECK(worst > 0.0);
}
