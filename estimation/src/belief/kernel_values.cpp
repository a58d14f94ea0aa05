// Compiled with -ffast-math (estimation/CMakeLists.txt), the only way GCC maps std::exp and
// std::sqrt onto glibc's vector versions (libmvec: 8 doubles per call in the AVX-512 clone).
// The flag stays in this file: the loops see only finite distances (clamped at zero before the
// square root), and the callers check what comes out (a Cholesky fails on anything not
// positive definite). One loop per kernel, so that each vectorizes without a branch inside.
#include "kernel_values.hpp"

#include <algorithm>
#include <cmath>

#include "../vector_clones.hpp"

namespace tactex::estimation::detail {
namespace {

constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kSqrt5 = 2.2360679774997896964;

TACTEX_VECTOR_CLONES
void squaredExponential(const double* h, double* out, Eigen::Index count, double rate,
                        double scale) {
  for (Eigen::Index i = 0; i < count; ++i)
    out[i] = scale * std::exp(-rate * h[i]);
}

// a = sqrt(2 h) * sqrt(5) / l = sqrt(h * 10 / l^2).
TACTEX_VECTOR_CLONES
void matern52(const double* h, double* out, Eigen::Index count, double rate, double scale) {
  for (Eigen::Index i = 0; i < count; ++i) {
    const double a = std::sqrt(std::max(h[i], 0.0) * rate);
    out[i] = scale * (1.0 + a + a * a * (1.0 / 3.0)) * std::exp(-a);
  }
}

TACTEX_VECTOR_CLONES
void matern32(const double* h, double* out, Eigen::Index count, double rate, double scale) {
  for (Eigen::Index i = 0; i < count; ++i) {
    const double a = std::sqrt(std::max(h[i], 0.0) * rate);
    out[i] = scale * (1.0 + a) * std::exp(-a);
  }
}

// d/d log l of s^2 exp(-h / l^2) = s^2 exp(-h / l^2) * 2 h / l^2.
TACTEX_VECTOR_CLONES
void squaredExponentialDerivative(const double* h, double* out, Eigen::Index count, double rate,
                                  double scale) {
  for (Eigen::Index i = 0; i < count; ++i) {
    const double x = rate * h[i];
    out[i] = scale * 2.0 * x * std::exp(-x);
  }
}

// d/d log l = s^2 (a^2 / 3) (1 + a) exp(-a): a falls as l grows (da / d log l = -a).
TACTEX_VECTOR_CLONES
void matern52Derivative(const double* h, double* out, Eigen::Index count, double rate,
                        double scale) {
  for (Eigen::Index i = 0; i < count; ++i) {
    const double square = std::max(h[i], 0.0) * rate;
    const double a = std::sqrt(square);
    out[i] = scale * square * (1.0 / 3.0) * (1.0 + a) * std::exp(-a);
  }
}

// d/d log l = s^2 a^2 exp(-a).
TACTEX_VECTOR_CLONES
void matern32Derivative(const double* h, double* out, Eigen::Index count, double rate,
                        double scale) {
  for (Eigen::Index i = 0; i < count; ++i) {
    const double square = std::max(h[i], 0.0) * rate;
    out[i] = scale * square * std::exp(-std::sqrt(square));
  }
}

// The factor that turns h into the kernel's argument: h / l^2 for the squared exponential
// (its exponent), a^2 = 2 h nu' / l^2 for the Matern kernels (nu' = 5 or 3).
double rateOf(GpKernel kernel, double length_scale) {
  const double inverse_square = 1.0 / (length_scale * length_scale);
  switch (kernel) {
    case GpKernel::kMatern52:
      return 2.0 * kSqrt5 * kSqrt5 * inverse_square;
    case GpKernel::kMatern32:
      return 2.0 * kSqrt3 * kSqrt3 * inverse_square;
    case GpKernel::kSquaredExponential:
      break;
  }
  return inverse_square;
}

}  // namespace

void kernelValues(GpKernel kernel, const double* h, double* out, Eigen::Index count,
                  double length_scale, double signal_variance) {
  const double rate = rateOf(kernel, length_scale);
  switch (kernel) {
    case GpKernel::kMatern52:
      return matern52(h, out, count, rate, signal_variance);
    case GpKernel::kMatern32:
      return matern32(h, out, count, rate, signal_variance);
    case GpKernel::kSquaredExponential:
      break;
  }
  squaredExponential(h, out, count, rate, signal_variance);
}

void kernelLengthDerivatives(GpKernel kernel, const double* h, double* out, Eigen::Index count,
                             double length_scale, double signal_variance) {
  const double rate = rateOf(kernel, length_scale);
  switch (kernel) {
    case GpKernel::kMatern52:
      return matern52Derivative(h, out, count, rate, signal_variance);
    case GpKernel::kMatern32:
      return matern32Derivative(h, out, count, rate, signal_variance);
    case GpKernel::kSquaredExponential:
      break;
  }
  squaredExponentialDerivative(h, out, count, rate, signal_variance);
}

}  // namespace tactex::estimation::detail
