// Dense Cholesky algebra of the shape belief through LAPACK/BLAS (private header). The project
// already links LAPACK and BLAS for Ipopt's MUMPS; with the optimized OpenBLAS the setup script
// installs, these run a few times faster than Eigen's portable kernels, which this build
// compiles for baseline SSE2. Matrices are column-major Eigen blocks (any outer stride); only
// their lower triangles are read or written.
#pragma once

#include <Eigen/Core>

namespace tactex::estimation::detail {

// Lower Cholesky factor of the lower triangle of `m`, in place (LAPACK dpotrf). Returns false
// when `m` is not numerically positive definite (the content is then undefined).
bool choleskyLowerInPlace(Eigen::Ref<Eigen::MatrixXd> m);

// Lower triangle of K^-1 from the lower Cholesky factor of K, in place (LAPACK dpotri).
// Returns false for a singular factor.
bool inverseFromCholeskyLowerInPlace(Eigen::Ref<Eigen::MatrixXd> factor);

// rhs := L^-1 rhs for the lower triangular `factor` L (BLAS dtrsm).
void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                       Eigen::Ref<Eigen::MatrixXd> rhs);

// rhs := L^-T rhs for the lower triangular `factor` L (BLAS dtrsm).
void solveLowerTransposedInPlace(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                                 Eigen::Ref<Eigen::MatrixXd> rhs);

// c += a^T b (BLAS dgemm).
void addTransposedProduct(const Eigen::Ref<const Eigen::MatrixXd>& a,
                          const Eigen::Ref<const Eigen::MatrixXd>& b,
                          Eigen::Ref<Eigen::MatrixXd> c);

// c := a b in single precision (BLAS sgemm).
void multiply(const Eigen::Ref<const Eigen::MatrixXf>& a,
              const Eigen::Ref<const Eigen::MatrixXf>& b, Eigen::Ref<Eigen::MatrixXf> c);

// Lower triangle of c := c - a^T a (BLAS dsyrk).
void subtractGramLower(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Ref<Eigen::MatrixXd> c);

}  // namespace tactex::estimation::detail
