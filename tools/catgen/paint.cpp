// The texture: a ginger tabby. Every texel of the body area stands for a point
// (z, y) of the side projection; what it shows depends on which part of the cat
// lies there (legs, tail, head, ears) and on smooth deterministic noise.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "tools/catgen/asset.hpp"

namespace catgen {

namespace {

using glm::dvec2;

struct Rgb {
  double r, g, b;
};
Rgb mix(Rgb a, Rgb b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
Rgb scale(Rgb a, double s) { return {a.r * s, a.g * s, a.b * s}; }

constexpr Rgb kGinger{224, 146, 74}, kStripe{158, 84, 38}, kCream{246, 232, 208}, kPink{222, 132, 142},
    kDark{70, 42, 28}, kIrisOuter{118, 160, 40}, kIrisInner{214, 196, 58};

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Integer-hash value noise in [0, 1], smooth between lattice points.
double lattice(int x, int y) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return double(h & 0xffffu) / 65535.0;
}
double noise(double x, double y) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const double fx = x - ix, fy = y - iy;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = lattice(ix, iy), b = lattice(ix + 1, iy), c = lattice(ix, iy + 1), d = lattice(ix + 1, iy + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}
double fbm(double x, double y) {
  return 0.5 * noise(x, y) + 0.3 * noise(2.1 * x, 2.1 * y) + 0.2 * noise(4.3 * x, 4.3 * y);
}

// Distance from q to segment ab, and the parameter of the closest point.
double segment_distance(dvec2 q, dvec2 a, dvec2 b, double& t) {
  const dvec2 ab = b - a;
  t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(q - (a + t * ab));
}

// A stripe profile: 1 on a stripe, 0 between, soft edges; `x` in stripe periods.
double stripes(double x, double duty) {
  const double f = x - std::floor(x);
  return smoothstep(0.0, 0.08, f) * (1.0 - smoothstep(duty, duty + 0.08, f));
}

dvec2 zy(const dvec3& p) { return {p.z, p.y}; }

// Tail: rings along its length, a dark tip; nothing off the tail.
std::optional<Rgb> tail_colour(const Design& d, const dvec2& q, double z, double grain, const Rgb& fur) {
  double best = 1e9, along = 0.0, run = 0.0;
  const int tail1 = d.find("tail_1");
  for (int i = 0; i < 5; ++i) {
    const dvec2 a = zy(d.joints[static_cast<std::size_t>(tail1 + i)].position);
    const dvec2 b = zy(d.joints[static_cast<std::size_t>(tail1 + i + 1)].position);
    double t;
    const double dist = segment_distance(q, a, b, t);
    if (dist < best) {
      best = dist;
      along = run + t * glm::length(b - a);
    }
    run += glm::length(b - a);
  }
  if (best < 2.2 && z < -15.0) {
    const double ring = stripes(along / 3.0 + 0.15 * grain, 0.42);
    Rgb c = mix(fur, kStripe, 0.85 * ring);
    return mix(c, kDark, smoothstep(run - 1.0, run + 2.5, along));
  }
  return std::nullopt;
}

// Head: the skull's side-view ellipse and the ears above it, marked over `fur`;
// head_mask says how much of (z, y) is head.
Rgb head_colour(const Design& d, const dvec2& q, double z, double y, const Rgb& fur, double& head_mask) {
  const double head_r = glm::length(dvec2((z - 21.5) / 5.4, (y - 28.6) / 5.0));
  const dvec3 ear_base = d.joints[static_cast<std::size_t>(d.find("ear_L"))].position;
  const bool in_ear = y > 31.0 && std::abs(z - ear_base.z) < 1.6;
  head_mask = in_ear ? 1.0 : smoothstep(1.08, 0.96, head_r) * smoothstep(23.0, 24.5, y);
  Rgb head = fur;
  if (head_mask > 0.0) {
    const double eye_z = d.eyes[0].center.z, eye_y = d.eyes[0].center.y;
    // Forehead stripes and the cheek lines running back from the eyes.
    const double forehead = stripes((z + 0.4 * std::sin(y * 1.7)) / 1.3, 0.3) * smoothstep(30.6, 31.4, y) *
                            smoothstep(17.5, 19.0, z) * smoothstep(24.8, 23.6, z);
    const double line_y = eye_y - 0.7 - 0.3 * (eye_z - z);
    const double cheek = smoothstep(0.28, 0.12, std::abs(y - line_y)) * smoothstep(18.0, 19.5, z) *
                         smoothstep(eye_z - 1.2, eye_z - 2.0, z);
    head = mix(head, kStripe, 0.9 * std::max(forehead, cheek));
    // A dark line around the eye sockets.
    const double rim = glm::length(q - dvec2(eye_z, eye_y));
    head = mix(head, kDark, 0.75 * smoothstep(1.35, 1.5, rim) * smoothstep(1.85, 1.6, rim) * smoothstep(23.0, 24.0, z));
    // Ears: the front half of their thickness is the inside (pink), tips dark.
    const double skull_top = 33.3;
    if (in_ear) {
      const double mid = ear_base.z - 0.12 * (y - ear_base.y);
      const double inside =
          smoothstep(mid - 0.1, mid + 0.2, z) * smoothstep(skull_top, skull_top + 0.6, y) * smoothstep(36.4, 35.6, y);
      head = mix(head, kPink, 0.85 * inside);
      head = mix(head, kDark, 0.7 * smoothstep(36.0, 36.8, y));
    }
    // Cream muzzle pads and chin, pink nose leather on top of the muzzle.
    const double muzzle = std::min(glm::length(q - dvec2(25.5, 27.1)) - 1.6, glm::length(q - dvec2(24.3, 26.0)) - 1.5);
    head = mix(head, kCream, smoothstep(0.4, -0.2, muzzle));
    const double nose = glm::length(dvec2((z - 26.9) / 0.75, (y - 28.15) / 0.42));
    head = mix(head, kPink, smoothstep(1.0, 0.8, nose));
  }
  return head;
}

// Legs (below y = 12.5): horizontal bands, cream paws.
Rgb leg_colour(double z, double y, const Rgb& fur) {
  const double band = stripes((y + 0.5 * std::sin(z * 0.9)) / 2.4, 0.32) * smoothstep(2.2, 4.0, y);
  Rgb c = mix(fur, kStripe, 0.75 * band);
  c = mix(c, kCream, smoothstep(2.6, 1.8, y));
  // The belly between the legs is pale.
  return mix(c, kCream, smoothstep(10.5, 12.8, y));
}

// Trunk: mackerel stripes from the spine down the flanks, a darker line along the
// back, a pale belly and bib.
Rgb trunk_colour(double z, double y, const Rgb& fur) {
  const double wobble = 1.1 * std::sin(0.42 * y + 0.2 * z) + 0.9 * (fbm(z * 0.25, y * 0.25) - 0.5);
  const double stripe = stripes((z + wobble) / 3.3, 0.36);
  Rgb c = mix(fur, kStripe, 0.85 * stripe * smoothstep(14.5, 18.0, y));
  c = mix(c, kStripe, 0.6 * smoothstep(22.8, 24.5, y));
  c = mix(c, kCream, smoothstep(15.0, 12.8, y));
  // The bib: chest and throat.
  return mix(c, kCream, smoothstep(12.0, 15.0, z) * smoothstep(25.5, 21.0, y) * smoothstep(13.0, 15.5, y));
}

Rgb body_colour(const Design& d, double z, double y) {
  const dvec2 q{z, y};
  const double grain = fbm(z * 1.3, y * 1.3);
  const Rgb fur = scale(kGinger, 0.92 + 0.16 * grain);
  if (const std::optional<Rgb> tail = tail_colour(d, q, z, grain, fur)) return *tail;
  double head_mask = 0.0;
  const Rgb head = head_colour(d, q, z, y, fur, head_mask);
  if (y < 12.5) return leg_colour(z, y, fur);
  return mix(trunk_colour(z, y, fur), head, head_mask);
}

Rgb iris_colour(double x, double y) {
  // x, y in [-1, 1] across the eye's front; a slit pupil, a highlight, a dark limbus.
  const double r = std::sqrt(x * x + y * y);
  Rgb c = mix(kIrisInner, kIrisOuter, smoothstep(0.1, 0.62, r));
  c = scale(c, 0.9 + 0.2 * noise(std::atan2(y, x) * 6.0, r * 9.0));
  c = mix(c, kDark, smoothstep(0.62, 0.72, r));
  const double pupil = std::abs(x) / (0.16 * std::sqrt(std::max(0.0, 1.0 - (y / 0.6) * (y / 0.6))) + 1e-6);
  if (std::abs(y) < 0.6) c = mix(c, Rgb{8, 8, 8}, smoothstep(1.2, 0.9, pupil));
  const double glint = glm::length(glm::dvec2(x + 0.22, y - 0.26));
  return mix(c, Rgb{255, 255, 255}, smoothstep(0.14, 0.08, glint));
}

Rgb lid_colour(double u, double v) {
  // v = 0 at the free edge: a dark rim, then fur.
  return mix(kDark, scale(kGinger, 0.95 + 0.1 * noise(u * 20.0, v * 5.0)), smoothstep(0.03, 0.09, v));
}

}  // namespace

Image paint_texture(const Design& d) {
  Image img;
  img.width = kTextureWidth;
  img.height = kTextureHeight;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 0);
  for (int row = 0; row < img.height; ++row)
    for (int col = 0; col < img.width; ++col) {
      // OBJ texture coordinates: v = 0 is the bottom row of the image.
      const double u = (col + 0.5) / img.width, v = 1.0 - (row + 0.5) / img.height;
      Rgb c = kGinger;
      if (v >= kBodyV0) {
        const double z = kZ0 + u * (kZ1 - kZ0);
        const double y = kY0 + (v - kBodyV0) / (1.0 - kBodyV0) * (kY1 - kY0);
        c = body_colour(d, z, y);
      } else if (u < kIrisU0 + kSquareU) {
        c = iris_colour(((u - kIrisU0) / kSquareU - 0.5) / 0.45, (v / kSquareV - 0.5) / 0.45);
      } else if (u < kLidU0 + kSquareU) {
        c = lid_colour(((u - kLidU0) / kSquareU - 0.05) / 0.9, (v / kSquareV - 0.05) / 0.9);
      }
      std::uint8_t* px = &img.rgb[(static_cast<std::size_t>(row) * img.width + col) * 3];
      px[0] = static_cast<std::uint8_t>(std::clamp(std::lround(c.r), 0L, 255L));
      px[1] = static_cast<std::uint8_t>(std::clamp(std::lround(c.g), 0L, 255L));
      px[2] = static_cast<std::uint8_t>(std::clamp(std::lround(c.b), 0L, 255L));
    }
  return img;
}

}  // namespace catgen
