// The exponential at the heart of the squared-exponential kernel, vectorized: building the
// covariance for a likelihood evaluation at N = 1000 takes half a million of them, which in
// the baseline x86-64 build (two doubles per SSE register, Eigen's packet exp) cost about a
// tenth of a factorization.
#pragma once

#include <Eigen/Core>

namespace tactex::estimation::detail {

// out[i] = scale * exp(rate * (in[i] + shift)) for i < count; `in` and `out` may be the same.
void scaledExponential(const double* in, double* out, Eigen::Index count, double scale, double rate,
                       double shift = 0.0);

}  // namespace tactex::estimation::detail
