#include "tools/catgen/implicit.hpp"

#include <algorithm>
#include <cmath>

namespace catgen {

namespace {

double sign_of(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
double dot2(const dvec3& v) { return glm::dot(v, v); }

// Inigo Quilez's exact round-cone distance.
double round_cone_distance(const dvec3& p, const dvec3& a, const dvec3& b, double r1, double r2) {
  const dvec3 ba = b - a;
  const double l2 = glm::dot(ba, ba);
  const double rr = r1 - r2;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const dvec3 pa = p - a;
  const double y = glm::dot(pa, ba);
  const double z = y - l2;
  const double x2 = dot2(pa * l2 - ba * y);
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = sign_of(rr) * rr * rr * x2;
  if (sign_of(z) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if (sign_of(y) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

// A good approximation of the distance to an axis-aligned ellipsoid (exact on the surface).
double ellipsoid_distance(const dvec3& p, const dvec3& r) {
  const double k1 = glm::length(p / (r * r));
  if (k1 < 1e-12) return -std::min(r.x, std::min(r.y, r.z));
  const double k0 = glm::length(p / r);
  return k0 * (k0 - 1.0) / k1;
}

double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

}  // namespace

double shape_distance(const Shape& s, const dvec3& p) {
  if (s.kind == Shape::Kind::ellipsoid) return ellipsoid_distance(glm::transpose(s.axes) * (p - s.center), s.radii);
  if (s.thin_factor != 1.0) {
    // Stretch space across the thin axis about the cone's axis: the shape thins.
    const dvec3 q = p - s.a;
    const dvec3 flattened = s.a + q + (s.thin_factor - 1.0) * glm::dot(q, s.thin_axis) * s.thin_axis;
    return round_cone_distance(flattened, s.a, s.b, s.ra, s.rb) / std::sqrt(s.thin_factor);
  }
  return round_cone_distance(p, s.a, s.b, s.ra, s.rb);
}

namespace {

// A shape of `kind` with what every kind has; the caller sets its geometry.
Shape shape_of(Shape::Kind kind, double blend, int joint) {
  Shape s;
  s.kind = kind;
  s.blend = blend;
  s.joint = joint;
  return s;
}

}  // namespace

Shape round_cone(dvec3 a, dvec3 b, double ra, double rb, double blend, int joint) {
  Shape s = shape_of(Shape::Kind::round_cone, blend, joint);
  s.a = a;
  s.b = b;
  s.ra = ra;
  s.rb = rb;
  return s;
}

Shape ellipsoid(dvec3 center, dvec3 radii, double blend, int joint) {
  Shape s = shape_of(Shape::Kind::ellipsoid, blend, joint);
  s.center = center;
  s.radii = radii;
  return s;
}

Shape sphere_carve(dvec3 center, double radius, double blend) {
  Shape s = ellipsoid(center, dvec3(radius), blend, -1);
  s.carve = true;
  return s;
}

double Field::operator()(const dvec3& p) const {
  double d = 1e9;
  for (const Shape& s : shapes) {
    const double di = shape_distance(s, p);
    d = s.carve ? -smooth_min(-d, di, s.blend) : smooth_min(d, di, s.blend);
  }
  return d;
}

double Field::detail(const dvec3& p) const {
  double best = 1e30, scale = 1.0;
  for (const Shape& s : shapes) {
    const double d = std::abs(shape_distance(s, p));
    if (d < best) {
      best = d;
      scale = s.detail;
    }
  }
  return scale;
}

dvec3 Field::gradient(const dvec3& p) const {
  const double e = 1e-4;
  const Field& f = *this;
  return dvec3(f(p + dvec3(e, 0, 0)) - f(p - dvec3(e, 0, 0)), f(p + dvec3(0, e, 0)) - f(p - dvec3(0, e, 0)),
               f(p + dvec3(0, 0, e)) - f(p - dvec3(0, 0, e))) /
         (2.0 * e);
}

dvec3 Field::project(dvec3 p, int steps) const {
  for (int i = 0; i < steps; ++i) {
    const double d = (*this)(p);
    if (std::abs(d) < 1e-7) break;
    const dvec3 g = gradient(p);
    const double g2 = glm::dot(g, g);
    if (g2 < 1e-12) break;
    p -= (d / g2) * g;
  }
  return p;
}

}  // namespace catgen
