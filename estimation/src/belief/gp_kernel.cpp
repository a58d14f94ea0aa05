#include "tactex/estimation/belief/gp_kernel.hpp"

#include <stdexcept>

#include "kernel_values.hpp"

namespace tactex::estimation {

const std::vector<std::string>& gpKernelNames() {
  static const std::vector<std::string> names{"squared_exponential", "matern52", "matern32"};
  return names;
}

const std::string& toString(GpKernel kernel) {
  return gpKernelNames()[static_cast<std::size_t>(kernel)];
}

GpKernel parseGpKernel(const std::string& name) {
  const auto& names = gpKernelNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<GpKernel>(i);
  }
  throw std::invalid_argument("GP kernel '" + name +
                              "' is unknown, expected squared_exponential, matern52 or matern32");
}

void gpCovariance(GpKernel kernel, const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                  double length_scale, double signal_variance, Eigen::Ref<Eigen::MatrixXd> out) {
  if (out.rows() != a.cols() || out.cols() != b.cols()) {
    throw std::invalid_argument("gpCovariance: output has the wrong size");
  }
  out.noalias() = a.transpose() * b;
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    auto column = out.col(j);
    column.array() = 1.0 - column.array();  // half squared chordal distances
    detail::kernelValues(kernel, column.data(), column.data(), column.size(), length_scale,
                         signal_variance);
  }
}

}  // namespace tactex::estimation
