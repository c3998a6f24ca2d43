#pragma once
// Implicit shapes the cat is modelled from: signed distances (negative inside) of
// round cones and ellipsoids, joined by smooth unions and carved by smooth
// subtractions. Each shape rides on one joint, which is what the weights come from.
#include <glm/glm.hpp>
#include <vector>

namespace catgen {

using glm::dvec3;

struct Shape {
  enum class Kind { round_cone, ellipsoid } kind = Kind::ellipsoid;
  // Round cone: a sphere of radius ra at a swept to a sphere of radius rb at b.
  dvec3 a{0.0}, b{0.0};
  double ra = 1.0, rb = 1.0;
  // Ellipsoid: centre, semi-axes along the columns of `axes` (world directions).
  dvec3 center{0.0}, radii{1.0};
  glm::dmat3 axes{1.0};
  // Round cones can be flattened across `thin_axis` (ears): distances along it count
  // `thin_factor` times.
  dvec3 thin_axis{0.0};
  double thin_factor = 1.0;

  double blend = 1.0;   // smooth-union (or subtraction) radius with what came before
  bool carve = false;   // subtracted instead of added
  int joint = -1;       // the joint that carries it (-1: none, for carvings)
  double detail = 1.0;  // relative edge length wanted near it (small: finer triangles)
  double reach = 0.7;   // how far its joint's weight reaches beyond it: exp(-distance / reach)
};

double shape_distance(const Shape& s, const dvec3& p);

Shape round_cone(dvec3 a, dvec3 b, double ra, double rb, double blend, int joint);
Shape ellipsoid(dvec3 center, dvec3 radii, double blend, int joint);
Shape sphere_carve(dvec3 center, double radius, double blend);

// The whole body: shapes combined in order.
struct Field {
  std::vector<Shape> shapes;
  double operator()(const dvec3& p) const;
  dvec3 gradient(const dvec3& p) const;  // central differences
  // The detail scale of the shape nearest to p.
  double detail(const dvec3& p) const;
  // Newton steps along the gradient onto the zero level set.
  dvec3 project(dvec3 p, int steps = 6) const;
};

}  // namespace catgen
