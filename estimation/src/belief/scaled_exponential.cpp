// Compiled with -ffast-math (estimation/CMakeLists.txt), the only way GCC maps std::exp onto
// glibc's vector exponentials (libmvec: 8 doubles per call in the AVX-512 clone, accurate to
// 4 ulp). The flag stays in this file: the loop sees only finite kernel arguments, and the
// callers check what comes out (a Cholesky fails on anything not positive definite).
#include "scaled_exponential.hpp"

#include <cmath>

#include "../vector_clones.hpp"

namespace tactex::estimation::detail {

TACTEX_VECTOR_CLONES
void scaledExponential(const double* in, double* out, Eigen::Index count, double scale, double rate,
                       double shift) {
  for (Eigen::Index i = 0; i < count; ++i)
    out[i] = scale * std::exp(rate * (in[i] + shift));
}

}  // namespace tactex::estimation::detail
