// Shapes with known radius functions and random star-shaped beliefs for the scoring tests.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"

namespace tactex::estimation::testing {

// Distance from the centre to an axis-aligned box of half extents h along unit direction d.
inline double boxRadius(const Eigen::Vector3d& h, const Eigen::Vector3d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) > 1e-15) t = std::min(t, h[k] / std::abs(d[k]));
  }
  return t;
}

// Distance to a z-aligned cylinder of radius r and half height h.
inline double cylinderRadius(double r, double h, const Eigen::Vector3d& d) {
  const double side = std::hypot(d.x(), d.y());
  double t = std::numeric_limits<double>::infinity();
  if (side > 1e-15) t = r / side;
  if (std::abs(d.z()) > 1e-15) t = std::min(t, h / std::abs(d.z()));
  return t;
}

// `count` identical samples of the radius function f: an exactly known belief.
template <typename F>
SurfaceSamples exactSamples(const std::shared_ptr<const DirectionGrid>& grid, F f, int count) {
  SurfaceSamples s;
  s.grid = grid;
  s.radius.resize(grid->size(), count);
  for (int i = 0; i < grid->size(); ++i) {
    const double r = f(Eigen::Vector3d(grid->directions().col(i)));
    s.radius.row(i).setConstant(r);
  }
  return s;
}

// A smooth random star-shaped surface: mean radius times exp of a few random low-order
// harmonics, one draw per call.
class SmoothStarShape {
 public:
  SmoothStarShape(double mean_radius, double relative_amplitude, int terms, std::mt19937_64& rng)
      : mean_radius_(mean_radius) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int t = 0; t < terms; ++t) {
      Term term;
      term.axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      term.frequency = 1.0 + t % 3;
      term.phase = normal(rng);
      term.amplitude = relative_amplitude * normal(rng) / std::sqrt(static_cast<double>(terms));
      terms_.push_back(term);
    }
  }
  double operator()(const Eigen::Vector3d& d) const {
    double exponent = 0.0;
    for (const Term& t : terms_) {
      exponent += t.amplitude * std::cos(t.frequency * M_PI * t.axis.dot(d) + t.phase);
    }
    return mean_radius_ * std::exp(exponent);
  }

 private:
  struct Term {
    Eigen::Vector3d axis;
    double frequency, phase, amplitude;
  };
  double mean_radius_;
  std::vector<Term> terms_;
};

// Joint samples: the base shape times smooth random perturbations of relative size `spread`
// (correlated across neighbouring directions, as a GP posterior's draws are).
template <typename F>
SurfaceSamples perturbedSamples(const std::shared_ptr<const DirectionGrid>& grid, F base,
                                double spread, int count, std::mt19937_64& rng) {
  SurfaceSamples s;
  s.grid = grid;
  s.radius.resize(grid->size(), count);
  for (int c = 0; c < count; ++c) {
    const SmoothStarShape bump(1.0, spread, 6, rng);
    for (int i = 0; i < grid->size(); ++i) {
      const Eigen::Vector3d d = grid->directions().col(i);
      s.radius(i, c) = base(d) * bump(d);
    }
  }
  return s;
}

}  // namespace tactex::estimation::testing
