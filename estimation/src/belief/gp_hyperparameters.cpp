#include "tactex/estimation/belief/gp_hyperparameters.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tactex::estimation {
namespace {

void requireWithin(const char* name, double value, double low, double high) {
  if (value >= low && value <= high) return;
  std::ostringstream message;
  message << "GP hyperparameter " << name << " = " << value << " is outside [" << low << ", "
          << high << "]";
  throw std::invalid_argument(message.str());
}

}  // namespace

GpHyperparameterBounds GpHyperparameterBounds::forRadii(const Eigen::VectorXd& radii) {
  if (radii.size() == 0 || !radii.allFinite() || radii.maxCoeff() <= 0.0) {
    throw std::invalid_argument("GpHyperparameterBounds::forRadii: need finite positive radii");
  }
  const double largest = radii.maxCoeff();
  const double area = largest * largest;
  GpHyperparameterBounds bounds;
  bounds.min_signal_variance = 1e-8 * area;
  bounds.max_signal_variance = area;
  bounds.min_noise_variance = 1e-10 * area;
  bounds.max_noise_variance = area;
  bounds.min_mean = 0.0;
  bounds.max_mean = 2.0 * largest;
  return bounds;
}

void GpHyperparameterBounds::require(const GpHyperparameters& h) const {
  requireWithin("length_scale", h.length_scale, min_length_scale, max_length_scale);
  requireWithin("signal_variance", h.signal_variance, min_signal_variance, max_signal_variance);
  requireWithin("noise_variance", h.noise_variance, min_noise_variance, max_noise_variance);
  requireWithin("mean", h.mean, min_mean, max_mean);
}

GpHyperparameters GpHyperparameterBounds::clamp(GpHyperparameters h) const {
  h.length_scale = std::clamp(h.length_scale, min_length_scale, max_length_scale);
  h.signal_variance = std::clamp(h.signal_variance, min_signal_variance, max_signal_variance);
  h.noise_variance = std::clamp(h.noise_variance, min_noise_variance, max_noise_variance);
  h.mean = std::clamp(h.mean, min_mean, max_mean);
  return h;
}

}  // namespace tactex::estimation
