// Unit tests of the dependency-free physics headers (kernels, V^2_ij, shear stress).
// Built and run by tests/test_physics_headers.py; prints "N passed, M failed".

#include "sph_kernel.h"
#include "sph_viscous_stress.h"
#include "sph_volume.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace SPHGodunov;

static int passed = 0, failed = 0;

static void check(bool ok, const std::string &what, double value, double bound)
{
  if (ok) {
    ++passed;
  } else {
    ++failed;
    std::printf("FAILED %s: %.6e (bound %.6e)\n", what.c_str(), value, bound);
  }
}

static void check_below(const std::string &what, double value, double bound)
{
  check(std::fabs(value) < bound, what, value, bound);
}

// integral of W over space by the midpoint rule on a radial grid
template <class Kernel, int DIM> double kernel_integral(double h)
{
  const int n = 200000;
  const double rmax = Kernel::support * h * 1.0001;
  const double dr = rmax / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    const double shell = DIM == 1 ? 2.0 : (DIM == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r);
    sum += shell * Kernel::value(r * r, h) * dr;
  }
  return sum;
}

// F = (1/r) dW/dr against a central difference of W
template <class Kernel> double gradient_error(double h)
{
  double worst = 0.0;
  for (double q = 0.05; q < Kernel::support - 0.05; q += 0.1) {
    const double r = q * h, e = 1.0e-6 * h;
    const double dwdr = (Kernel::value((r + e) * (r + e), h) - Kernel::value((r - e) * (r - e), h)) / (2 * e);
    const double scale = std::fabs(Kernel::gradient_factor(0.01 * h * h, h) * h);
    worst = std::max(worst, std::fabs(Kernel::gradient_factor(r * r, h) * r - dwdr) / scale);
  }
  return worst;
}

int main()
{
  // normalisation: the truncated Gaussian is renormalised to 1 exactly (quadrature error
  // measured below 1e-9); the spline integrates to 1 by construction
  const double h = 0.37;
  check_below("gaussian 1d norm", kernel_integral<GaussianKernel<1>, 1>(h) - 1.0, 1e-8);
  check_below("gaussian 2d norm", kernel_integral<GaussianKernel<2>, 2>(h) - 1.0, 1e-8);
  check_below("gaussian 3d norm", kernel_integral<GaussianKernel<3>, 3>(h) - 1.0, 1e-8);
  check_below("spline 1d norm", kernel_integral<CubicSplineKernel<1>, 1>(h) - 1.0, 1e-8);
  check_below("spline 2d norm", kernel_integral<CubicSplineKernel<2>, 2>(h) - 1.0, 1e-8);
  check_below("spline 3d norm", kernel_integral<CubicSplineKernel<3>, 3>(h) - 1.0, 1e-8);

  // the Gaussian's peak is (1/(h sqrt(pi)))^d divided by its mass fraction inside 3h
  check_below("gaussian 2d peak", GaussianKernel<2>::value(0.0, 1.0) * M_PI * (1 - std::exp(-9.0)) - 1.0, 1e-15);
  check_below("gaussian outside support", GaussianKernel<2>::value(9.0 * h * h * 1.0001, h), 1e-300);
  check_below("spline outside support", CubicSplineKernel<3>::value(4.0 * h * h * 1.0001, h), 1e-300);

  // gradient factors against finite differences (measured below 1e-8 relative)
  check_below("gaussian 2d gradient", gradient_error<GaussianKernel<2>>(h), 1e-7);
  check_below("gaussian 3d gradient", gradient_error<GaussianKernel<3>>(h), 1e-7);
  check_below("spline 2d gradient", gradient_error<CubicSplineKernel<2>>(h), 1e-7);
  check_below("spline 3d gradient", gradient_error<CubicSplineKernel<3>>(h), 1e-7);

  // V^2_ij: equal volumes give V^2; the linear profile adds (slope h/2)^2; point is 1/rho^2
  check_below("volume equal", volume_squared_linear(0.5, 0.5, 0.1, 0.2) - 0.25, 1e-16);
  const double c = (1.0 - 0.5) / 0.1, d = 0.75;
  check_below("volume linear", volume_squared_linear(1.0, 0.5, 0.1, 0.2) - (d * d + c * c * 0.01), 1e-15);
  check_below("volume zero separation", volume_squared_linear(1.0, 0.5, 0.0, 0.2) - d * d, 1e-15);
  const PairVolumes point = pair_volumes(VolumeInterpolation::Point, 2.0, 4.0, 0.1, 0.2, 0.3);
  check_below("volume point i", point.at_hi - 0.25, 1e-16);
  check_below("volume point j", point.at_hj - 0.0625, 1e-16);
  const PairVolumes lin = pair_volumes(VolumeInterpolation::Linear, 2.0, 4.0, 0.1, 0.2, 0.3);
  check_below("volume linear symmetric in i,j but for h",
              lin.at_hi - volume_squared_linear(0.5, 0.25, 0.1, 0.2), 1e-16);

  // sigma (eq. 10): symmetric, traceless with the 3D factor, G + G^T - (2/d) tr G in 2D
  Eigen::Matrix3d g;
  g << 0.3, 1.2, -0.4, 0.7, -0.9, 0.25, 0.1, 0.5, 0.2;
  const Eigen::Matrix3d s3 = shear_stress(g, trace_factor(true, 3), 3);
  check_below("sigma symmetric", (s3 - s3.transpose()).norm(), 1e-15);
  check_below("sigma traceless 3d", s3.trace(), 1e-15);
  check_below("sigma xy", s3(0, 1) - 1.9, 1e-15);
  Eigen::Matrix3d g2 = Eigen::Matrix3d::Zero();
  g2 << 0.3, 1.2, 0.0, 0.7, -0.1, 0.0, 0.0, 0.0, 0.0;
  const Eigen::Matrix3d s2 = shear_stress(g2, trace_factor(false, 2), 2);
  check_below("sigma traceless 2d fluid", s2.trace(), 1e-15);
  const Eigen::Matrix3d s2p = shear_stress(g2, trace_factor(true, 2), 2);
  check_below("sigma 2d plane flow of a 3d fluid", s2p(0, 0) - (0.6 - 2.0 / 3.0 * 0.2), 1e-15);
  check_below("sigma of a pure shear", shear_stress(Eigen::Matrix3d::Zero(), 2.0 / 3.0, 3).norm(), 1e-300);

  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
