// The belief's kernels entry by entry, vectorized (private header). Inputs are half squared
// chordal distances h = 1 - u . v = |u - v|^2 / 2, which the callers get from one dot product
// per pair; building one covariance for a likelihood evaluation at N = 1000 takes half a
// million of these.
#pragma once

#include <Eigen/Core>

#include "tactex/estimation/belief/gp_kernel.hpp"

namespace tactex::estimation::detail {

// out[i] = k(h[i]) for i < count; `h` and `out` may be the same array.
void kernelValues(GpKernel kernel, const double* h, double* out, Eigen::Index count,
                  double length_scale, double signal_variance);

// out[i] = d k(h[i]) / d log(length_scale); `h` and `out` may be the same array.
void kernelLengthDerivatives(GpKernel kernel, const double* h, double* out, Eigen::Index count,
                             double length_scale, double signal_variance);

}  // namespace tactex::estimation::detail
