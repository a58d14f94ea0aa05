#include "gp_lapack.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

// Reference Fortran interfaces (32-bit integers, as Debian's LAPACK, BLAS and OpenBLAS builds).
extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const float* alpha, const float* a, const int* lda, const float* b, const int* ldb,
            const float* beta, float* c, const int* ldc);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc);
}

namespace tactex::estimation::detail {
namespace {

int toFortran(Eigen::Index value, const char* what) {
  if (value > std::numeric_limits<int>::max()) {
    throw std::invalid_argument(std::string(what) + ": matrix too large for 32-bit LAPACK");
  }
  return static_cast<int>(value);
}

// LAPACK wants a leading dimension of at least 1 even for empty matrices.
int leading(Eigen::Index stride, const char* what) {
  return std::max(1, toFortran(stride, what));
}

}  // namespace

bool choleskyLowerInPlace(Eigen::Ref<Eigen::MatrixXd> m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("choleskyLowerInPlace: not square");
  const int n = toFortran(m.rows(), "choleskyLowerInPlace");
  if (n == 0) return true;
  const int lda = leading(m.outerStride(), "choleskyLowerInPlace");
  int info = 0;
  dpotrf_("L", &n, m.data(), &lda, &info);
  return info == 0;
}

bool inverseFromCholeskyLowerInPlace(Eigen::Ref<Eigen::MatrixXd> factor) {
  if (factor.rows() != factor.cols()) {
    throw std::invalid_argument("inverseFromCholeskyLowerInPlace: not square");
  }
  const int n = toFortran(factor.rows(), "inverseFromCholeskyLowerInPlace");
  if (n == 0) return true;
  const int lda = leading(factor.outerStride(), "inverseFromCholeskyLowerInPlace");
  int info = 0;
  dpotri_("L", &n, factor.data(), &lda, &info);
  return info == 0;
}

namespace {

// factor^-1 rhs ("N") or factor^-T rhs ("T") for a lower-triangular factor, by dtrsm.
void solveWithLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                           Eigen::Ref<Eigen::MatrixXd> rhs, const char* transpose,
                           const char* caller) {
  if (factor.rows() != factor.cols() || factor.rows() != rhs.rows()) {
    throw std::invalid_argument(std::string(caller) + ": sizes do not match");
  }
  const int m = toFortran(rhs.rows(), caller);
  const int n = toFortran(rhs.cols(), caller);
  if (m == 0 || n == 0) return;
  const int lda = leading(factor.outerStride(), caller);
  const int ldb = leading(rhs.outerStride(), caller);
  const double one = 1.0;
  dtrsm_("L", "L", transpose, "N", &m, &n, &one, factor.data(), &lda, rhs.data(), &ldb);
}

}  // namespace

void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                       Eigen::Ref<Eigen::MatrixXd> rhs) {
  solveWithLowerInPlace(factor, rhs, "N", "solveLowerInPlace");
}

void solveLowerTransposedInPlace(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                                 Eigen::Ref<Eigen::MatrixXd> rhs) {
  solveWithLowerInPlace(factor, rhs, "T", "solveLowerTransposedInPlace");
}

void addTransposedProduct(const Eigen::Ref<const Eigen::MatrixXd>& a,
                          const Eigen::Ref<const Eigen::MatrixXd>& b,
                          Eigen::Ref<Eigen::MatrixXd> c) {
  if (a.rows() != b.rows() || c.rows() != a.cols() || c.cols() != b.cols()) {
    throw std::invalid_argument("addTransposedProduct: sizes do not match");
  }
  const int m = toFortran(c.rows(), "addTransposedProduct");
  const int n = toFortran(c.cols(), "addTransposedProduct");
  const int k = toFortran(a.rows(), "addTransposedProduct");
  if (m == 0 || n == 0 || k == 0) return;
  const int lda = leading(a.outerStride(), "addTransposedProduct");
  const int ldb = leading(b.outerStride(), "addTransposedProduct");
  const int ldc = leading(c.outerStride(), "addTransposedProduct");
  const double one = 1.0;
  dgemm_("T", "N", &m, &n, &k, &one, a.data(), &lda, b.data(), &ldb, &one, c.data(), &ldc);
}

void multiply(const Eigen::Ref<const Eigen::MatrixXf>& a,
              const Eigen::Ref<const Eigen::MatrixXf>& b, Eigen::Ref<Eigen::MatrixXf> c) {
  if (a.cols() != b.rows() || c.rows() != a.rows() || c.cols() != b.cols()) {
    throw std::invalid_argument("multiply: sizes do not match");
  }
  const int m = toFortran(c.rows(), "multiply");
  const int n = toFortran(c.cols(), "multiply");
  const int k = toFortran(a.cols(), "multiply");
  if (m == 0 || n == 0) return;
  if (k == 0) {
    c.setZero();
    return;
  }
  const int lda = leading(a.outerStride(), "multiply");
  const int ldb = leading(b.outerStride(), "multiply");
  const int ldc = leading(c.outerStride(), "multiply");
  const float one = 1.0F;
  const float zero = 0.0F;
  sgemm_("N", "N", &m, &n, &k, &one, a.data(), &lda, b.data(), &ldb, &zero, c.data(), &ldc);
}

void subtractGramLower(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Ref<Eigen::MatrixXd> c) {
  if (c.rows() != c.cols() || c.rows() != a.cols()) {
    throw std::invalid_argument("subtractGramLower: sizes do not match");
  }
  const int n = toFortran(c.rows(), "subtractGramLower");
  const int k = toFortran(a.rows(), "subtractGramLower");
  if (n == 0 || k == 0) return;
  const int lda = leading(a.outerStride(), "subtractGramLower");
  const int ldc = leading(c.outerStride(), "subtractGramLower");
  const double minus_one = -1.0, one = 1.0;
  dsyrk_("L", "T", &n, &k, &minus_one, a.data(), &lda, &one, c.data(), &ldc);
}

}  // namespace tactex::estimation::detail
