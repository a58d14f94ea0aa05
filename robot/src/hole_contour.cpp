// The hole contour and its text file. Validation happens once, here, so everything that holds
// a HoleContour can rely on a closed, star-shaped, positive contour.
#include "tactex/robot/hole_contour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tactex::robot {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::string sampleName(std::size_t index) {
  return "sample " + std::to_string(index + 1);
}

void validateSamples(const std::vector<double>& theta, const std::vector<double>& radius) {
  if (theta.size() != radius.size()) {
    throw std::invalid_argument("hole contour: " + std::to_string(theta.size()) + " angles but " +
                                std::to_string(radius.size()) + " radii");
  }
  if (theta.size() < static_cast<std::size_t>(HoleContour::kMinSamples)) {
    throw std::invalid_argument("hole contour: " + std::to_string(theta.size()) +
                                " samples, expected at least " +
                                std::to_string(HoleContour::kMinSamples));
  }
  for (std::size_t i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta[i]) || !std::isfinite(radius[i])) {
      throw std::invalid_argument("hole contour: " + sampleName(i) + " is not finite");
    }
    if (!(radius[i] > 0.0)) {
      throw std::invalid_argument("hole contour: " + sampleName(i) + " has radius " +
                                  std::to_string(radius[i]) + ", expected > 0");
    }
    if (i > 0 && !(theta[i] > theta[i - 1])) {
      throw std::invalid_argument("hole contour: " + sampleName(i) + " angle " +
                                  std::to_string(theta[i]) +
                                  " does not increase (a polar contour must be star-shaped "
                                  "about its centre: one radius per angle)");
    }
  }
  const double span = theta.back() - theta.front();
  if (span >= kTwoPi) {
    throw std::invalid_argument("hole contour: angles span " + std::to_string(span) +
                                " rad, expected less than one turn (2 pi)");
  }
  double widest_gap = kTwoPi - span;
  for (std::size_t i = 1; i < theta.size(); ++i) {
    widest_gap = std::max(widest_gap, theta[i] - theta[i - 1]);
  }
  if (widest_gap > kTwoPi / 4.0) {
    throw std::invalid_argument("hole contour: a gap of " + std::to_string(widest_gap) +
                                " rad between samples; the contour does not close (expected "
                                "gaps below a quarter turn)");
  }
}

// Whole-token conversion that, unlike operator>>, also reads "nan" and "inf", so such samples
// reach validation and get its precise message.
bool parseReal(const std::string& token, double& value) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

double wrapToTurn(double angle, double start) {
  double wrapped = std::fmod(angle - start, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return start + wrapped;
}

}  // namespace

HoleContour::HoleContour(std::vector<double> theta, std::vector<double> radius, double clearance)
    : theta_(std::move(theta)), radius_(std::move(radius)), clearance_(clearance) {
  validateSamples(theta_, radius_);
  if (!std::isfinite(clearance_) || clearance_ < 0.0) {
    throw std::invalid_argument("hole contour: clearance " + std::to_string(clearance_) +
                                " m, expected a finite value >= 0");
  }
}

HoleContour HoleContour::fromUniformRadii(const Eigen::VectorXd& radius, double clearance) {
  const auto n = static_cast<std::size_t>(radius.size());
  std::vector<double> theta(n);
  std::vector<double> radii(n);
  for (std::size_t k = 0; k < n; ++k) {
    theta[k] = kTwoPi * static_cast<double>(k) / static_cast<double>(n);
    radii[k] = radius[static_cast<Eigen::Index>(k)];
  }
  return HoleContour(std::move(theta), std::move(radii), clearance);
}

HoleContour HoleContour::circle(double radius, int samples) {
  return fromUniformRadii(Eigen::VectorXd::Constant(samples, radius));
}

double HoleContour::radiusAt(double angle) const {
  const double start = theta_.front();
  const double t = wrapToTurn(angle, start);
  const auto upper = std::upper_bound(theta_.begin(), theta_.end(), t);
  const std::size_t hi = static_cast<std::size_t>(upper - theta_.begin()) % theta_.size();
  const std::size_t lo = (hi + theta_.size() - 1) % theta_.size();
  double theta_lo = theta_[lo];
  double theta_hi = theta_[hi];
  if (theta_hi <= theta_lo) theta_hi += kTwoPi;  // the closing segment
  double t_local = t;
  if (t_local < theta_lo) t_local += kTwoPi;
  const double weight = (t_local - theta_lo) / (theta_hi - theta_lo);
  return (1.0 - weight) * radius_[lo] + weight * radius_[hi];
}

Eigen::VectorXd HoleContour::resampleUniform(int n) const {
  if (n < 1) throw std::invalid_argument("hole contour: resample count must be positive");
  Eigen::VectorXd out(n);
  for (int k = 0; k < n; ++k)
    out[k] = radiusAt(kTwoPi * k / n);
  return out;
}

HoleContour parseHoleText(const std::string& text, const std::string& source_name) {
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  bool seen_header = false;
  double clearance = 0.0;
  std::vector<double> theta;
  std::vector<double> radius;
  auto fail = [&](const std::string& what) -> void {
    throw std::invalid_argument(source_name + ":" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(lines, line)) {
    ++line_number;
    const auto comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;
    if (!seen_header) {
      int version = 0;
      if (first != "tactex-hole" || !(fields >> version) || version != 1) {
        fail("expected the header 'tactex-hole 1', got '" + line + "'");
      }
      seen_header = true;
    } else if (first == "clearance") {
      if (!(fields >> clearance) || !theta.empty()) {
        fail("expected 'clearance <metres>' before the samples");
      }
    } else {
      std::string second;
      std::string extra;
      double t = 0.0;
      double r = 0.0;
      if (!(fields >> second) || !parseReal(first, t) || !parseReal(second, r)) {
        fail("expected a sample 'theta radius', got '" + line + "'");
      }
      if (fields >> extra) fail("unexpected text '" + extra + "' after the sample");
      theta.push_back(t);
      radius.push_back(r);
    }
    std::string extra;
    if (first == "clearance" && (fields >> extra)) fail("unexpected text after the clearance");
  }
  if (!seen_header) {
    throw std::invalid_argument(source_name + ": empty, expected the header 'tactex-hole 1'");
  }
  try {
    return HoleContour(std::move(theta), std::move(radius), clearance);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source_name + ": " + e.what());
  }
}

HoleContour readHoleFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot open the hole file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseHoleText(text.str(), path);
}

void writeHoleFile(const std::string& path, const HoleContour& hole) {
  std::ofstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot write the hole file");
  file << "tactex-hole 1\n# polar contour about the hole centre: theta (rad) radius (m)\n";
  file << "clearance " << std::setprecision(17) << hole.clearance() << "\n";
  for (int k = 0; k < hole.size(); ++k) {
    file << hole.theta()[k] << ' ' << hole.radius()[k] << '\n';
  }
  if (!file) throw std::invalid_argument(path + ": writing the hole file failed");
}

}  // namespace tactex::robot
