#include "tools/catgen/design.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

namespace catgen {

namespace {

dvec3 mirror(dvec3 p) { return {-p.x, p.y, p.z}; }

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

glm::dmat3 Eye::frame() const {
  const double c = std::cos(radians(yaw_degrees)), s = std::sin(radians(yaw_degrees));
  return glm::dmat3(dvec3(c, 0.0, -s), dvec3(0.0, 1.0, 0.0), dvec3(s, 0.0, c));
}

int Design::find(const std::string& name) const {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  throw std::logic_error("no joint " + name);
}

namespace {

// The joints and points the body is built around.
struct Rig {
  int root, pelvis, spine_mid, chest, neck, head, jaw, ear_l, ear_r;
  int tail[6];
  dvec3 tail_points[7];                     // the last is the tip, not a joint
  int hind_joint[2][4], front_joint[2][4];  // hip (shoulder) to paw, left then right
  dvec3 hind_toe, front_toe;                // left
  dvec3 ear_base, ear_tip;                  // left
};

int add_joint(Design& d, const std::string& name, const std::string& parent, dvec3 p) {
  d.joints.push_back({name, parent.empty() ? -1 : d.find(parent), p});
  return static_cast<int>(d.joints.size()) - 1;
}

// A leg a side, four joints from `parent` down: NAME_L at `points`, NAME_R mirrored.
void add_legs(Design& d, const char* const* names, const dvec3* points, const std::string& parent,
              int (&joints)[2][4]) {
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < 4; ++i) {
      const std::string suffix = side == 0 ? "_L" : "_R";
      const dvec3 p = side == 0 ? points[i] : mirror(points[i]);
      joints[side][i] = add_joint(d, names[i] + suffix, i == 0 ? parent : names[i - 1] + suffix, p);
    }
}

// The skeleton, in the joint order of the files: spine and tail, hind legs, spine
// to head with ears, eyes and lids, front legs.
Rig add_skeleton(Design& d) {
  Rig r;
  r.root = add_joint(d, "spine_root", "", {0.0, 19.5, -3.0});
  r.pelvis = add_joint(d, "pelvis", "spine_root", {0.0, 19.0, -10.0});
  const dvec3 tail_points[] = {{0.0, 20.2, -15.5}, {0.0, 21.0, -20.0}, {0.0, 22.4, -24.4}, {0.0, 24.8, -28.2},
                               {0.0, 28.2, -31.0}, {0.0, 32.2, -32.4}, {0.0, 36.0, -32.0}};
  std::copy(std::begin(tail_points), std::end(tail_points), r.tail_points);
  for (int i = 0; i < 6; ++i)
    r.tail[i] =
        add_joint(d, "tail_" + std::to_string(i + 1), i == 0 ? "pelvis" : "tail_" + std::to_string(i), tail_points[i]);

  // Hind legs: hip, knee (forwards), hock (backwards), paw, then the toe tip.
  const dvec3 hind[] = {{3.2, 16.5, -11.0}, {3.6, 10.4, -7.6}, {3.6, 4.4, -13.2}, {3.6, 1.2, -11.8}};
  r.hind_toe = {3.6, 1.0, -9.6};
  const char* hind_names[] = {"hind_hip", "hind_knee", "hind_ankle", "hind_paw"};
  add_legs(d, hind_names, hind, "pelvis", r.hind_joint);

  r.spine_mid = add_joint(d, "spine_mid", "spine_root", {0.0, 20.0, 3.5});
  r.chest = add_joint(d, "chest", "spine_mid", {0.0, 20.5, 10.0});
  r.neck = add_joint(d, "neck", "chest", {0.0, 22.0, 14.5});
  r.head = add_joint(d, "head", "neck", {0.0, 27.0, 20.0});
  r.jaw = add_joint(d, "jaw", "head", {0.0, 26.6, 22.2});
  r.ear_base = {2.9, 31.4, 21.0};
  r.ear_tip = {4.5, 37.0, 20.3};
  r.ear_l = add_joint(d, "ear_L", "head", r.ear_base);
  r.ear_r = add_joint(d, "ear_R", "head", mirror(r.ear_base));
  const dvec3 eye_center{2.05, 29.4, 24.8};
  const double eye_radius = 1.12;
  const int eye_l = add_joint(d, "eye_L", "head", eye_center);
  const int eye_r = add_joint(d, "eye_R", "head", mirror(eye_center));
  const int lid_ul = add_joint(d, "eyelid_upper_L", "head", eye_center);
  const int lid_ll = add_joint(d, "eyelid_lower_L", "head", eye_center);
  const int lid_ur = add_joint(d, "eyelid_upper_R", "head", mirror(eye_center));
  const int lid_lr = add_joint(d, "eyelid_lower_R", "head", mirror(eye_center));
  d.eyes[0] = {eye_l, lid_ul, lid_ll, eye_center, eye_radius, 12.0};
  d.eyes[1] = {eye_r, lid_ur, lid_lr, mirror(eye_center), eye_radius, -12.0};

  // Front legs: shoulder, elbow, wrist, paw, then the toe tip.
  const dvec3 front[] = {{3.1, 17.5, 11.6}, {3.4, 10.2, 10.4}, {3.4, 3.6, 12.0}, {3.4, 1.2, 12.6}};
  r.front_toe = {3.4, 1.0, 14.8};
  const char* front_names[] = {"front_shoulder", "front_elbow", "front_wrist", "front_paw"};
  add_legs(d, front_names, front, "chest", r.front_joint);
  return r;
}

// Shapes [from, end) get the detail scale `scale`.
void set_detail(std::vector<Shape>& s, std::size_t from, double scale) {
  for (std::size_t i = from; i < s.size(); ++i) s[i].detail = scale;
}

// The trunk, neck and head: skull, cheeks, brow, muzzle pads, nose bridge, nose, chin.
void add_trunk_and_head(std::vector<Shape>& s, const Rig& r) {
  s.push_back(ellipsoid({0.0, 18.2, -10.4}, {5.3, 5.6, 6.4}, 1.0, r.pelvis));
  s.push_back(ellipsoid({0.0, 17.8, -3.0}, {4.9, 5.5, 6.6}, 3.0, r.root));
  s.push_back(ellipsoid({0.0, 18.4, 3.6}, {5.0, 5.9, 6.2}, 3.0, r.spine_mid));
  s.push_back(ellipsoid({0.0, 19.0, 9.8}, {5.1, 6.2, 5.8}, 3.0, r.chest));
  s.push_back(round_cone({0.0, 20.8, 12.0}, {0.0, 26.6, 19.6}, 4.1, 3.3, 2.0, r.neck));
  set_detail(s, 0, 1.5);
  const std::size_t head_from = s.size();
  s.push_back(ellipsoid({0.0, 28.9, 21.5}, {5.0, 4.5, 4.6}, 2.0, r.head));
  s.push_back(ellipsoid({2.6, 27.4, 22.6}, {2.4, 2.1, 2.4}, 1.2, r.head));
  s.push_back(ellipsoid(mirror({2.6, 27.4, 22.6}), {2.4, 2.1, 2.4}, 1.2, r.head));
  s.push_back(ellipsoid({1.0, 27.3, 25.3}, {1.45, 1.25, 1.45}, 0.8, r.head));
  s.push_back(ellipsoid(mirror({1.0, 27.3, 25.3}), {1.45, 1.25, 1.45}, 0.8, r.head));
  s.push_back(round_cone({0.0, 29.6, 24.0}, {0.0, 28.1, 26.2}, 1.3, 0.9, 0.8, r.head));
  s.push_back(ellipsoid({0.0, 28.1, 26.45}, {0.7, 0.45, 0.45}, 0.4, r.head));
  s.push_back(ellipsoid({0.0, 26.0, 24.2}, {1.3, 0.85, 1.6}, 0.7, r.jaw));
  set_detail(s, head_from, 0.75);
}

// Ears: flattened cones, thin from front to back.
void add_ears(std::vector<Shape>& s, const Rig& r) {
  const std::size_t ears_from = s.size();
  for (int side = 0; side < 2; ++side) {
    const dvec3 a = side == 0 ? r.ear_base : mirror(r.ear_base);
    const dvec3 b = side == 0 ? r.ear_tip : mirror(r.ear_tip);
    Shape ear = round_cone(a, b, 2.1, 0.25, 0.8, side == 0 ? r.ear_l : r.ear_r);
    const dvec3 axis = glm::normalize(b - a);
    dvec3 thin = dvec3(0.0, 0.0, 1.0) - glm::dot(dvec3(0.0, 0.0, 1.0), axis) * axis;
    ear.thin_axis = glm::normalize(thin);
    ear.thin_factor = 2.8;
    s.push_back(ear);
  }
  set_detail(s, ears_from, 0.45);
}

// Legs, then paws, front and hind a side at a time.
void add_limbs(std::vector<Shape>& s, const Design& d, const Rig& r) {
  for (int side = 0; side < 2; ++side) {
    const int* f = r.front_joint[side];
    auto P = [&](int j) { return d.joints[static_cast<std::size_t>(j)].position; };
    const dvec3 toe = side == 0 ? r.front_toe : mirror(r.front_toe);
    s.push_back(round_cone(P(f[0]) + dvec3(0.0, 1.5, 0.0), P(f[1]), 2.6, 1.5, 2.0, f[0]));
    s.push_back(round_cone(P(f[1]), P(f[2]), 1.5, 1.15, 0.6, f[1]));
    s.push_back(round_cone(P(f[2]), P(f[3]), 1.15, 1.1, 0.5, f[2]));
    const dvec3 paw_c = 0.5 * (P(f[3]) + toe) + dvec3(0.0, 0.05, 0.0);
    s.push_back(ellipsoid(paw_c, {1.45, 1.1, 1.9}, 0.6, f[3]));
    s.back().detail = 0.7;
    const int* h = r.hind_joint[side];
    const dvec3 htoe = side == 0 ? r.hind_toe : mirror(r.hind_toe);
    s.push_back(round_cone(P(h[0]) + dvec3(0.0, 1.5, -0.5), P(h[1]), 3.5, 1.9, 2.0, h[0]));
    s.push_back(round_cone(P(h[1]), P(h[2]), 1.7, 1.05, 0.6, h[1]));
    s.back().reach = 0.35;  // the shin folds far under the thigh when sitting: keep it off the flank
    s.push_back(round_cone(P(h[2]), P(h[3]), 1.05, 1.0, 0.5, h[2]));
    const dvec3 hpaw_c = 0.5 * (P(h[3]) + htoe) + dvec3(0.0, 0.05, 0.0);
    s.push_back(ellipsoid(hpaw_c, {1.45, 1.1, 1.9}, 0.6, h[3]));
    s.back().detail = 0.7;
  }
}

}  // namespace

Design make_design() {
  Design d;
  const Rig r = add_skeleton(d);
  // The body, from the trunk outwards; blend radii say how softly parts merge.
  std::vector<Shape>& s = d.body.shapes;
  add_trunk_and_head(s, r);
  add_ears(s, r);
  add_limbs(s, d, r);
  // Tail: tapering cones from joint to joint.
  for (int i = 0; i < 6; ++i) {
    const double r0 = 1.45 - 0.09 * i, r1 = 1.45 - 0.09 * (i + 1);
    s.push_back(round_cone(r.tail_points[i], r.tail_points[i + 1], r0, r1, i == 0 ? 1.5 : 0.4, r.tail[i]));
  }
  // Eye sockets last: the eyes (separate spheres) sit in them with room for the lids.
  for (const Eye& e : d.eyes) {
    s.push_back(sphere_carve(e.center, e.radius * 1.28, 0.5));
    s.back().detail = 0.6;
  }
  return d;
}

}  // namespace catgen
