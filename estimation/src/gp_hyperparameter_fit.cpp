#include "tactex/estimation/gp_hyperparameter_fit.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tactex/estimation/gp_likelihood.hpp"

namespace tactex::estimation {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt searches log length scale and log noise-to-signal ratio; the mean and the common scale
// of the variances are maximized in closed form at every point (evaluateProfiled). Besides
// halving the dimension this removes the worst conditioning: in metres the mean's curvature is
// ~N / noise variance, orders of magnitude above that of the log coordinates.
class NegativeLikelihood : public Ipopt::TNLP {
 public:
  // `curvature` (optional, both entries positive): the diagonal of the negative likelihood's
  // Hessian in these coordinates near the start; Ipopt then works in coordinates scaled by
  // its square root, where the Hessian is close to the identity its limited-memory
  // approximation starts from, so the first steps are nearly Newton steps.
  NegativeLikelihood(GpLikelihoodWorkspace& workspace, const GpHyperparameterBounds& bounds,
                     const GpHyperparameters& start,
                     const std::optional<Eigen::Vector2d>& curvature = std::nullopt)
      : workspace_(workspace), bounds_(bounds), curvature_(curvature) {
    const GpHyperparameters s = bounds.clamp(start);
    lower_ = {std::log(bounds.min_length_scale),
              std::log(bounds.min_noise_variance / bounds.max_signal_variance)};
    upper_ = {std::log(bounds.max_length_scale),
              std::log(bounds.max_noise_variance / bounds.min_signal_variance)};
    start_ = {std::log(s.length_scale), std::log(s.noise_variance / s.signal_variance)};
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index /*m*/, Number* /*g_l*/,
                       Number* /*g_u*/) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lower_(i);
      x_u[i] = upper_(i);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool /*init_z*/, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool /*init_lambda*/,
                          Number* /*lambda*/) override {
    if (init_x) {
      for (Index i = 0; i < n; ++i)
        x[i] = start_(i);
    }
    return true;
  }

  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index /*m*/, Number* /*g_scaling*/) override {
    obj_scaling = 1.0;
    use_g_scaling = false;
    use_x_scaling = curvature_.has_value();
    if (use_x_scaling) {
      for (Index i = 0; i < n; ++i)
        x_scaling[i] = std::sqrt((*curvature_)(i));
    }
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    GpLikelihood result;
    if (!evaluate(x, false, result)) return false;
    obj_value = -result.value;
    return true;
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    GpLikelihood result;
    if (!evaluate(x, true, result)) return false;
    // Profiled derivatives: by log length scale and by log noise-to-signal ratio.
    grad_f[0] = -result.gradient(0);
    grad_f[1] = -result.gradient(2);
    return true;
  }

  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

  [[nodiscard]] bool found() const {
    return best_value_ > -std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] const GpHyperparameters& best() const { return best_; }
  [[nodiscard]] double bestValue() const { return best_value_; }
  [[nodiscard]] int evaluations() const { return evaluations_; }

 private:
  bool evaluate(const Number* x, bool with_gradient, GpLikelihood& result) {
    GpHyperparameters h;
    ++evaluations_;
    if (!workspace_.evaluateProfiled(std::exp(x[0]), std::exp(x[1]), bounds_, with_gradient, result,
                                     h)) {
      return false;
    }
    if (result.value > best_value_) {
      best_value_ = result.value;
      best_ = h;
    }
    return true;
  }

  GpLikelihoodWorkspace& workspace_;
  GpHyperparameterBounds bounds_;
  std::optional<Eigen::Vector2d> curvature_;
  Eigen::Vector2d lower_, upper_, start_;
  GpHyperparameters best_;
  double best_value_ = -std::numeric_limits<double>::infinity();
  int evaluations_ = 0;
};

struct RunResult {
  bool found = false;
  GpHyperparameters best;
  double value = -std::numeric_limits<double>::infinity();
  int evaluations = 0;
};

RunResult runIpopt(GpLikelihoodWorkspace& workspace, const GpHyperparameterBounds& bounds,
                   const GpHyperparameters& start, int max_iterations, double tolerance,
                   const std::optional<Eigen::Vector2d>& curvature = std::nullopt) {
  Ipopt::SmartPtr<NegativeLikelihood> problem =
      new NegativeLikelihood(workspace, bounds, start, curvature);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetNumericValue("acceptable_tol", 10.0 * tolerance);
  app->Options()->SetIntegerValue("print_level", 0);
  if (curvature) {
    app->Options()->SetStringValue("nlp_scaling_method", "user-scaling");
    app->Options()->SetStringValue("limited_memory_initialization", "constant");
    app->Options()->SetNumericValue("limited_memory_init_val", 1.0);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("fitGpHyperparameters: Ipopt failed to initialize");
  }
  app->OptimizeTNLP(Ipopt::GetRawPtr(problem));
  return {problem->found(), problem->best(), problem->bestValue(), problem->evaluations()};
}

double logUniform(double low, double high, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(std::log(low), std::log(high));
  return std::exp(unit(rng));
}

double mean(const Eigen::VectorXd& v) {
  return v.mean();
}

double variance(const Eigen::VectorXd& v) {
  return (v.array() - v.mean()).square().sum() / static_cast<double>(v.size());
}

GpHyperparameters defaultStart(const Eigen::VectorXd& radii, const GpHyperparameterBounds& b) {
  const double spread = std::max(variance(radii), 1e-6 * radii.squaredNorm() / radii.size());
  return b.clamp({0.5, spread, 0.1 * spread, mean(radii)});
}

// Restart box: a data-scaled region inside the bounds, so random starts are plausible shapes.
GpHyperparameters randomStart(const Eigen::VectorXd& radii, const GpHyperparameterBounds& b,
                              std::mt19937_64& rng) {
  const double spread = std::max(variance(radii), 1e-6 * radii.squaredNorm() / radii.size());
  GpHyperparameters h;
  h.length_scale =
      logUniform(std::max(b.min_length_scale, 0.1), std::min(b.max_length_scale, 2.0), rng);
  h.signal_variance = logUniform(std::max(b.min_signal_variance, 0.01 * spread),
                                 std::min(b.max_signal_variance, 10.0 * spread), rng);
  h.noise_variance = logUniform(std::max(b.min_noise_variance, 1e-4 * spread),
                                std::min(b.max_noise_variance, spread), rng);
  h.mean = mean(radii);
  return b.clamp(h);
}

std::vector<Eigen::Index> randomSubset(Eigen::Index n, Eigen::Index count, std::mt19937_64& rng) {
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  for (Eigen::Index i = 0; i < count; ++i) {
    std::uniform_int_distribution<Eigen::Index> pick(i, n - 1);
    std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(pick(rng))]);
  }
  order.resize(static_cast<size_t>(count));
  return order;
}

// Diagonal of the negative profiled likelihood's Hessian at h in Ipopt's coordinates (log length
// scale, log noise ratio), by forward differences of the analytic gradient on `workspace`,
// multiplied by `growth` (the curvature of a likelihood of independent-ish points grows with
// their count). Empty when a difference is not positive (at a bound, or not yet convex there).
std::optional<Eigen::Vector2d> curvatureAt(GpLikelihoodWorkspace& workspace,
                                           const GpHyperparameterBounds& bounds,
                                           const GpHyperparameters& h, double growth) {
  constexpr double kStep = 1e-2;
  const double log_length = std::log(h.length_scale);
  const double log_ratio = std::log(h.noise_variance / h.signal_variance);
  GpHyperparameters ignored;
  auto gradient = [&](double dl, double dr, Eigen::Vector2d& g) {
    GpLikelihood out;
    if (!workspace.evaluateProfiled(std::exp(log_length + dl), std::exp(log_ratio + dr), bounds,
                                    true, out, ignored)) {
      return false;
    }
    g = {-out.gradient(0), -out.gradient(2)};
    return true;
  };
  Eigen::Vector2d at, length_step, ratio_step;
  if (!gradient(0.0, 0.0, at) || !gradient(kStep, 0.0, length_step) ||
      !gradient(0.0, kStep, ratio_step)) {
    return std::nullopt;
  }
  const Eigen::Vector2d diagonal((length_step(0) - at(0)) / kStep, (ratio_step(1) - at(1)) / kStep);
  if (!(diagonal.array() > 0.0).all() || !diagonal.allFinite()) return std::nullopt;
  return growth * diagonal;
}

void requireInput(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii) {
  if (directions.cols() != radii.size()) {
    throw std::invalid_argument("fitGpHyperparameters: directions and radii differ in count");
  }
  if (radii.size() < 4) {
    std::ostringstream message;
    message << "fitGpHyperparameters: " << radii.size()
            << " points, need at least 4 (one per hyperparameter)";
    throw std::invalid_argument(message.str());
  }
  if (!directions.allFinite() || !radii.allFinite()) {
    throw std::invalid_argument("fitGpHyperparameters: non-finite direction or radius");
  }
}

GpFitResult finish(const RunResult& best_run, GpFitResult result) {
  if (!best_run.found) {
    throw std::runtime_error("fitGpHyperparameters: no start gave a positive-definite covariance");
  }
  result.hyperparameters = best_run.best;
  result.log_marginal_likelihood = best_run.value;
  return result;
}

}  // namespace

GpFitResult fitGpHyperparameters(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                                 const GpHyperparameterBounds& bounds,
                                 const std::optional<GpHyperparameters>& warm_start,
                                 const GpFitOptions& options, std::mt19937_64& rng) {
  requireInput(directions, radii);
  std::vector<GpHyperparameters> starts{warm_start ? bounds.clamp(*warm_start)
                                                   : defaultStart(radii, bounds)};
  for (int i = 0; i < options.restarts; ++i)
    starts.push_back(randomStart(radii, bounds, rng));

  GpFitResult result;
  const Eigen::Index n = radii.size();
  if (n <= options.subset_size) {
    RunResult best_run;
    GpLikelihoodWorkspace full(directions, radii);
    for (const auto& start : starts) {
      const RunResult run =
          runIpopt(full, bounds, start, options.max_iterations, options.tolerance);
      result.evaluations += run.evaluations;
      if (run.found && run.value > best_run.value) best_run = run;
    }
    return finish(best_run, result);
  }
  // Many points: the subset picks the basin (restarts run there, loosely converged) and
  // measures the curvature; one scaled Ipopt run on all points polishes the best start.
  const auto subset = randomSubset(n, options.subset_size, rng);
  Eigen::Matrix3Xd sub_directions(3, options.subset_size);
  Eigen::VectorXd sub_radii(options.subset_size);
  for (int i = 0; i < options.subset_size; ++i) {
    sub_directions.col(i) = directions.col(subset[static_cast<size_t>(i)]);
    sub_radii(i) = radii(subset[static_cast<size_t>(i)]);
  }
  GpLikelihoodWorkspace partial(sub_directions, sub_radii);
  GpHyperparameters polish_start = starts.front();
  if (starts.size() > 1) {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& start : starts) {
      const RunResult run =
          runIpopt(partial, bounds, start, options.max_iterations, options.subset_tolerance);
      result.subset_evaluations += run.evaluations;
      if (run.found && run.value > best) {
        best = run.value;
        polish_start = run.best;
      }
    }
  }
  const auto curvature =
      curvatureAt(partial, bounds, polish_start, static_cast<double>(n) / options.subset_size);
  result.subset_evaluations += 3;
  GpLikelihoodWorkspace full(directions, radii);
  const RunResult best_run = runIpopt(full, bounds, polish_start, options.final_max_iterations,
                                      options.final_tolerance, curvature);
  result.evaluations += best_run.evaluations;
  return finish(best_run, result);
}

}  // namespace tactex::estimation
