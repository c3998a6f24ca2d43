#pragma once
// The inner sums of the centres of rotation (centres_of_rotation.hpp), one joint
// pair (j, k) at a time. For a vertex with weights (a, b) on the pair, the pair's
// part of the formula is, over the triangle groups g that carry both joints
// (x_g, y_g their weights of j and k, P_g = x_g y_g a_g, M_g = x_g y_g a_g v_g):
//   den(a, b) = sum_g P_g exp(-(a y_g - b x_g)^2 / sigma^2),  num(a, b) = the same with M_g.
// The groups are held as "bins": exactly one group each (the exact evaluation),
// or the groups whose (x, y) fall in one cell of a grid summed into one bin at
// their P-weighted mean (x, y), with the first-order term of num kept (Gx, Gy
// below), so that a bin's error is of second order in the cell's size.
#include <cstddef>
#include <vector>

namespace skinlab {

struct PairBins {
  // Structure of arrays, one entry per bin.
  std::vector<double> x, y;        // the pair's two weights (a bin: their P-weighted means)
  std::vector<double> p;           // sum of P_g
  std::vector<double> mx, my, mz;  // sum of M_g
  // sum_g (x_g - x) M_g and sum_g (y_g - y) M_g: what num's first-order term needs
  // (both 0 for a bin of one group, and then left empty).
  std::vector<double> gxx, gxy, gxz, gyx, gyy, gyz;

  std::size_t size() const { return x.size(); }
  bool first_order() const { return !gxx.empty(); }
};

// den and num (as in the comment above) of one pair for the weights (a, b), with
// inv_sigma2 = 1 / sigma^2; exp to within 1e-9 relative. The bins' arrays are
// padded to a multiple of four (bins of no area). Vectorized where the CPU
// has AVX2 and FMA (chosen at run time); allocates nothing.
struct PairSum {
  double den = 0.0, nx = 0.0, ny = 0.0, nz = 0.0;
};
PairSum sum_pair(const PairBins& bins, double a, double b, double inv_sigma2);

// The same sums and their derivatives in a and b (those of the bins' first-order
// terms left out: of second order), for the weights near (a, b) to share one
// evaluation: sum(a + da, b + db) ~ value + da d_a + db d_b.
struct PairSumGradient {
  PairSum value, d_a, d_b;
};
PairSumGradient sum_pair_gradient(const PairBins& bins, double a, double b, double inv_sigma2);

// exp(t) for t <= 0 (below -700: exp(-700)), to within 1e-9 relative: the
// vectorizable exp the sums use, exposed for its test.
double exp_nonpositive(double t);

}  // namespace skinlab
