#include "tactex/estimation/belief/gp_hyperparameter_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "../options_check.hpp"
#include "tactex/estimation/belief/gp_likelihood.hpp"

namespace tactex::estimation {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// A search level extrapolates its curvature and optimum to at most this many times its points.
constexpr int kMaxLevelRatio = 4;

// The two coordinates Ipopt searches, and the likelihood at a point of them. With the noise
// fitted: log length scale and log noise-to-signal ratio, the mean and the common scale of the
// variances maximized in closed form at every point (evaluateProfiled). Besides halving the
// dimension this removes the worst conditioning: in metres the mean's curvature is ~N / noise
// variance, orders of magnitude above that of the log coordinates. With the noise known: log
// length scale and log signal variance, the mean in closed form (evaluateKnownNoise).
class SearchSpace {
 public:
  explicit SearchSpace(std::optional<double> known_noise) : known_noise_(known_noise) {}

  [[nodiscard]] Eigen::Vector2d lower(const GpHyperparameterBounds& b) const {
    if (known_noise_) return {std::log(b.min_length_scale), std::log(b.min_signal_variance)};
    return {std::log(b.min_length_scale), std::log(b.min_noise_variance / b.max_signal_variance)};
  }
  [[nodiscard]] Eigen::Vector2d upper(const GpHyperparameterBounds& b) const {
    if (known_noise_) return {std::log(b.max_length_scale), std::log(b.max_signal_variance)};
    return {std::log(b.max_length_scale), std::log(b.max_noise_variance / b.min_signal_variance)};
  }
  [[nodiscard]] Eigen::Vector2d coordinates(const GpHyperparameters& h) const {
    if (known_noise_) return {std::log(h.length_scale), std::log(h.signal_variance)};
    return {std::log(h.length_scale), std::log(h.noise_variance / h.signal_variance)};
  }

  // The likelihood at `x` (and its gradient by the two coordinates when asked); `best`
  // receives the hyperparameters with the profiled ones filled in.
  bool evaluate(GpLikelihoodWorkspace& workspace, const GpHyperparameterBounds& bounds,
                const Eigen::Vector2d& x, bool with_gradient, double& value,
                Eigen::Vector2d& gradient, GpHyperparameters& best) const {
    GpLikelihood result;
    if (known_noise_) {
      if (!workspace.evaluateKnownNoise(std::exp(x(0)), std::exp(x(1)), *known_noise_, bounds,
                                        with_gradient, result, best)) {
        return false;
      }
      gradient = {result.gradient(0), result.gradient(1)};
    } else {
      if (!workspace.evaluateProfiled(std::exp(x(0)), std::exp(x(1)), bounds, with_gradient, result,
                                      best)) {
        return false;
      }
      gradient = {result.gradient(0), result.gradient(2)};
    }
    value = result.value;
    return true;
  }

 private:
  std::optional<double> known_noise_;
};

class NegativeLikelihood : public Ipopt::TNLP {
 public:
  // `curvature` (optional, positive definite): the negative likelihood's Hessian in these
  // coordinates near the start. Ipopt then searches y with x = start + T y, T = L^-T for
  // H = L L^T, where the Hessian is close to the identity its limited-memory approximation
  // starts from, so the first steps are nearly Newton steps even along the curved valley in
  // which length scale and noise trade off. The box bounds on x become two linear constraints.
  NegativeLikelihood(GpLikelihoodWorkspace& workspace, const SearchSpace& space,
                     const GpHyperparameterBounds& bounds, const GpHyperparameters& start,
                     const std::optional<Eigen::Matrix2d>& curvature = std::nullopt)
      : workspace_(workspace), space_(space), bounds_(bounds) {
    lower_ = space.lower(bounds);
    upper_ = space.upper(bounds);
    start_ = space.coordinates(bounds.clamp(start));
    if (curvature) {
      const Eigen::Matrix2d lower_factor = curvature->llt().matrixL();
      transform_ = lower_factor.transpose().inverse();
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = transform_ ? 2 : 0;
    nnz_jac_g = transform_ ? 4 : 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = transform_ ? -kNoBound : lower_(i);
      x_u[i] = transform_ ? kNoBound : upper_(i);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = lower_(i);
      g_u[i] = upper_(i);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool /*init_z*/, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool /*init_lambda*/,
                          Number* /*lambda*/) override {
    if (init_x) {
      for (Index i = 0; i < n; ++i)
        x[i] = transform_ ? 0.0 : start_(i);
    }
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    double value = 0.0;
    Eigen::Vector2d gradient;
    if (!evaluate(x, false, value, gradient)) return false;
    obj_value = -value;
    return true;
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    double value = 0.0;
    Eigen::Vector2d gradient;
    if (!evaluate(x, true, value, gradient)) return false;
    gradient = -gradient;
    if (transform_) gradient = transform_->transpose() * gradient;
    grad_f[0] = gradient(0);
    grad_f[1] = gradient(1);
    return true;
  }

  bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index m, Number* g) override {
    if (m == 0) return true;
    const Eigen::Vector2d point = toSearch(x);
    g[0] = point(0);
    g[1] = point(1);
    return true;
  }

  bool eval_jac_g(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Index m, Index /*nele_jac*/,
                  Index* rows, Index* cols, Number* values) override {
    if (m == 0) return true;
    for (Index k = 0; k < 4; ++k) {
      if (values == nullptr) {
        rows[k] = k / 2;
        cols[k] = k % 2;
      } else {
        values[k] = (*transform_)(k / 2, k % 2);
      }
    }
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
  static constexpr double kNoBound = 1e20;  // beyond Ipopt's default infinity, 1e19

  // (log length scale, log noise ratio) of Ipopt's variables.
  [[nodiscard]] Eigen::Vector2d toSearch(const Number* x) const {
    const Eigen::Vector2d variables(x[0], x[1]);
    return transform_ ? Eigen::Vector2d(start_ + *transform_ * variables) : variables;
  }

  bool evaluate(const Number* x, bool with_gradient, double& value, Eigen::Vector2d& gradient) {
    const Eigen::Vector2d point = toSearch(x);
    // Ipopt keeps the linear constraints within their bounds only up to its tolerances.
    const Eigen::Vector2d clamped = point.cwiseMax(lower_).cwiseMin(upper_);
    GpHyperparameters h;
    ++evaluations_;
    if (!space_.evaluate(workspace_, bounds_, clamped, with_gradient, value, gradient, h)) {
      return false;
    }
    if (value > best_value_) {
      best_value_ = value;
      best_ = h;
    }
    return true;
  }

  GpLikelihoodWorkspace& workspace_;
  SearchSpace space_;
  GpHyperparameterBounds bounds_;
  std::optional<Eigen::Matrix2d> transform_;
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

// One Ipopt application for all runs of a fit: creating and initializing one registers and
// parses every Ipopt option, which costs more than a small subset run itself.
Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // MUMPS by default reserves ten times its workspace estimate and touches it at every
  // factorization; for these 2 x 2 (whitened: 4 x 4) KKT systems that costs more than the
  // solve. Ipopt enlarges the workspace and refactors if it runs short.
  app->Options()->SetIntegerValue("mumps_mem_percent", 5);
  // No options file: an ipopt.opt in the working directory must not change the fit.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("fitGpHyperparameters: Ipopt failed to initialize");
  }
  return app;
}

RunResult runIpopt(Ipopt::IpoptApplication& app, GpLikelihoodWorkspace& workspace,
                   const SearchSpace& space, const GpHyperparameterBounds& bounds,
                   const GpHyperparameters& start, int max_iterations, double tolerance,
                   const std::optional<Eigen::Matrix2d>& curvature = std::nullopt) {
  Ipopt::SmartPtr<NegativeLikelihood> problem =
      new NegativeLikelihood(workspace, space, bounds, start, curvature);
  app.Options()->SetIntegerValue("max_iter", max_iterations);
  app.Options()->SetNumericValue("tol", tolerance);
  app.Options()->SetNumericValue("acceptable_tol", 10.0 * tolerance);
  // Whitened variables (curvature given) need no gradient scaling and start from a unit
  // Hessian; otherwise Ipopt's defaults.
  app.Options()->SetStringValue("nlp_scaling_method", curvature ? "none" : "gradient-based");
  app.Options()->SetStringValue("limited_memory_initialization",
                                curvature ? "constant" : "scalar1");
  app.Options()->SetNumericValue("limited_memory_init_val", 1.0);
  app.Options()->SetStringValue("jac_d_constant", curvature ? "yes" : "no");
  app.OptimizeTNLP(Ipopt::GetRawPtr(problem));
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
  const double spread =
      std::max(variance(radii), 1e-6 * radii.squaredNorm() / static_cast<double>(radii.size()));
  return b.clamp({0.5, spread, 0.1 * spread, mean(radii)});
}

// Restart box: a data-scaled region inside the bounds, so random starts are plausible shapes.
GpHyperparameters randomStart(const Eigen::VectorXd& radii, const GpHyperparameterBounds& b,
                              std::mt19937_64& rng) {
  const double spread =
      std::max(variance(radii), 1e-6 * radii.squaredNorm() / static_cast<double>(radii.size()));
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

// The negative profiled likelihood's Hessian at h in Ipopt's coordinates (SearchSpace), by
// forward differences of the analytic gradient on `workspace`, multiplied by `growth` (a
// likelihood's curvature grows about with the number of points). Empty when it is not positive
// definite there (at a bound, or outside the basin's convex part).
std::optional<Eigen::Matrix2d> curvatureAt(GpLikelihoodWorkspace& workspace,
                                           const SearchSpace& space,
                                           const GpHyperparameterBounds& bounds,
                                           const GpHyperparameters& h, double growth) {
  constexpr double kStep = 1e-2;
  const Eigen::Vector2d at_point = space.coordinates(h);
  GpHyperparameters ignored;
  auto gradient = [&](double dl, double dr, Eigen::Vector2d& g) {
    double value = 0.0;
    if (!space.evaluate(workspace, bounds, at_point + Eigen::Vector2d(dl, dr), true, value, g,
                        ignored)) {
      return false;
    }
    g = -g;
    return true;
  };
  Eigen::Vector2d at, length_step, ratio_step;
  if (!gradient(0.0, 0.0, at) || !gradient(kStep, 0.0, length_step) ||
      !gradient(0.0, kStep, ratio_step)) {
    return std::nullopt;
  }
  Eigen::Matrix2d hessian;
  hessian << (length_step - at) / kStep, (ratio_step - at) / kStep;
  hessian = growth * 0.5 * (hessian + hessian.transpose()).eval();
  const bool positive = hessian(0, 0) > 0.0 && hessian.determinant() > 0.0;
  if (!positive || !hessian.allFinite()) return std::nullopt;
  return hessian;
}

// The curvature on all n points, extrapolated from the subset's and from that of its first half
// (a random half too): curvature ~ count^p, with p from the two (clamped to [0, 1]: more points
// never lower it, and their information grows at most linearly; close data points on a sphere
// add less than independent ones, so p is often well below 1).
std::optional<Eigen::Matrix2d> extrapolatedCurvature(GpLikelihoodWorkspace& subset,
                                                     GpLikelihoodWorkspace& halved,
                                                     const SearchSpace& space,
                                                     const GpHyperparameterBounds& bounds,
                                                     const GpHyperparameters& at, double n) {
  const auto whole = curvatureAt(subset, space, bounds, at, 1.0);
  const auto part = curvatureAt(halved, space, bounds, at, 1.0);
  if (!whole) return std::nullopt;
  double exponent = 1.0;
  if (part) {
    const double ratio = std::sqrt(whole->determinant() / part->determinant());
    const double sizes = static_cast<double>(subset.size()) / static_cast<double>(halved.size());
    exponent = std::clamp(std::log(ratio) / std::log(sizes), 0.0, 1.0);
  }
  return std::pow(n / static_cast<double>(subset.size()), exponent) * *whole;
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

// The bounds with a known noise variance pinned: every start and result then carries it.
GpHyperparameterBounds boundsFor(const GpModel& model, GpHyperparameterBounds bounds) {
  if (!model.known_noise_variance) return bounds;
  const double noise = *model.known_noise_variance;
  if (!(noise > 0.0) || !std::isfinite(noise)) {
    std::ostringstream message;
    message << "fitGpHyperparameters: known noise variance " << noise
            << " m^2, expected a positive finite value (add a jitter to a zero noise)";
    throw std::invalid_argument(message.str());
  }
  bounds.min_noise_variance = noise;
  bounds.max_noise_variance = noise;
  return bounds;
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

const robot::ParameterList<GpFitOptions>& GpFitOptions::parameters() {
  using robot::ValueRange;
  static const robot::ParameterList<GpFitOptions> list = [] {
    robot::ParameterList<GpFitOptions> built("GpFitOptions");
    built
        .integer("restarts", &GpFitOptions::restarts, "", ValueRange::atLeast(0),
                 "random starts besides the warm or default start")
        .integer("subset_size", &GpFitOptions::subset_size, "", ValueRange::atLeast(8),
                 "points above which the search runs on a random subset of this size first")
        .integer("max_iterations", &GpFitOptions::max_iterations, "", ValueRange::atLeast(1),
                 "Ipopt iterations per run")
        .integer("final_max_iterations", &GpFitOptions::final_max_iterations, "",
                 ValueRange::atLeast(1), "Ipopt iterations of the polish on all points")
        .real("tolerance", &GpFitOptions::tolerance, "", ValueRange::positive(),
              "Ipopt's relative convergence tolerance for runs on all points")
        .real("restart_tolerance", &GpFitOptions::restart_tolerance, "", ValueRange::positive(),
              "convergence tolerance of the restarts on half the subset")
        .integer("restart_max_iterations", &GpFitOptions::restart_max_iterations, "",
                 ValueRange::atLeast(1), "Ipopt iterations per restart on half the subset")
        .real("subset_tolerance", &GpFitOptions::subset_tolerance, "", ValueRange::positive(),
              "convergence tolerance on the whole subset")
        .real("final_tolerance", &GpFitOptions::final_tolerance, "", ValueRange::positive(),
              "convergence tolerance of the polish on all points, in whitened coordinates");
    return built;
  }();
  return list;
}

void GpFitOptions::validate() const {
  parameters().validate(*this);
}

GpFitResult fitGpHyperparameters(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                                 const GpHyperparameterBounds& given_bounds,
                                 const std::optional<GpHyperparameters>& warm_start,
                                 const GpFitOptions& options, std::mt19937_64& rng,
                                 const GpModel& model) {
  detail::requireValidOptions("fitGpHyperparameters", options);
  requireInput(directions, radii);
  const GpHyperparameterBounds bounds = boundsFor(model, given_bounds);
  const SearchSpace space(model.known_noise_variance);
  const GpKernel kernel = model.kernel;
  std::vector<GpHyperparameters> starts{warm_start ? bounds.clamp(*warm_start)
                                                   : defaultStart(radii, bounds)};
  for (int i = 0; i < options.restarts; ++i)
    starts.push_back(randomStart(radii, bounds, rng));

  GpFitResult result;
  const Eigen::Index n = radii.size();
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = makeApplication();
  if (n <= options.subset_size) {
    RunResult best_run;
    GpLikelihoodWorkspace full(directions, radii, kernel);
    for (const auto& start : starts) {
      const RunResult run =
          runIpopt(*app, full, space, bounds, start, options.max_iterations, options.tolerance);
      result.evaluations += run.evaluations;
      if (run.found && run.value > best_run.value) best_run = run;
    }
    return finish(best_run, result);
  }
  // Many points: restarts on half a random subset pick the basin (loosely converged), the
  // subset refines the winner, both measure the curvature, and one Ipopt run on all points in
  // whitened coordinates polishes it (with a middle level first for n > 4 x subset):
  // typically 5 factorizations of the full covariance.
  const auto subset = randomSubset(n, options.subset_size, rng);
  Eigen::Matrix3Xd sub_directions(3, options.subset_size);
  Eigen::VectorXd sub_radii(options.subset_size);
  for (int i = 0; i < options.subset_size; ++i) {
    sub_directions.col(i) = directions.col(subset[static_cast<size_t>(i)]);
    sub_radii(i) = radii(subset[static_cast<size_t>(i)]);
  }
  GpLikelihoodWorkspace partial(sub_directions, sub_radii, kernel);
  const Eigen::Index half = options.subset_size / 2;
  GpLikelihoodWorkspace halved(sub_directions.leftCols(half), sub_radii.head(half), kernel);
  GpHyperparameters polish_start = starts.front();
  if (starts.size() > 1) {
    // Restarts on half the subset pick the basin; the subset refines the winner. A few
    // iterations can leave the warm or default start behind a restart that landed in a
    // degenerate basin (all signal taken for noise), which the short runs cannot tell from a
    // good one: the first start is refined too, and the better subset optimum goes on.
    double best = -std::numeric_limits<double>::infinity();
    std::vector<GpHyperparameters> finalists;
    for (const auto& start : starts) {
      const RunResult run = runIpopt(*app, halved, space, bounds, start,
                                     options.restart_max_iterations, options.restart_tolerance);
      result.subset_evaluations += run.evaluations;
      if (finalists.empty()) finalists.push_back(run.found ? run.best : start);
      if (run.found && run.value > best) {
        best = run.value;
        polish_start = run.best;
      }
    }
    if (best > -std::numeric_limits<double>::infinity()) finalists.push_back(polish_start);
    double refined_best = -std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < finalists.size(); ++f) {
      if (f > 0 && finalists[f].length_scale == finalists[0].length_scale &&
          finalists[f].noise_variance == finalists[0].noise_variance &&
          finalists[f].signal_variance == finalists[0].signal_variance) {
        continue;  // the first start won: refined already
      }
      // Curvature grows sublinearly with the count (extrapolatedCurvature estimates the
      // exponent; README "Performance" for what it is on scanned spheres): sqrt(2) for twice
      // the points.
      const auto half_curvature = curvatureAt(halved, space, bounds, finalists[f], std::sqrt(2.0));
      result.subset_evaluations += 3;
      const RunResult refined =
          runIpopt(*app, partial, space, bounds, finalists[f], options.max_iterations,
                   options.subset_tolerance, half_curvature);
      result.subset_evaluations += refined.evaluations;
      if (refined.found && refined.value > refined_best) {
        refined_best = refined.value;
        polish_start = refined.best;
      }
    }
  }
  auto curvature =
      extrapolatedCurvature(partial, halved, space, bounds, polish_start, static_cast<double>(n));
  result.subset_evaluations += 6;
  if (n > static_cast<Eigen::Index>(kMaxLevelRatio) * options.subset_size) {
    // Far more points than the subset: its optimum may lie far from theirs. A middle level of
    // sqrt(subset x n) random points, polished the same way, brings the start closer for a
    // small fraction of a full factorization per step.
    const auto middle_size = static_cast<Eigen::Index>(
        std::sqrt(static_cast<double>(options.subset_size) * static_cast<double>(n)));
    const auto middle_subset = randomSubset(n, middle_size, rng);
    Eigen::Matrix3Xd middle_directions(3, middle_size);
    Eigen::VectorXd middle_radii(middle_size);
    for (Eigen::Index i = 0; i < middle_size; ++i) {
      middle_directions.col(i) = directions.col(middle_subset[static_cast<size_t>(i)]);
      middle_radii(i) = radii(middle_subset[static_cast<size_t>(i)]);
    }
    GpLikelihoodWorkspace middle(middle_directions, middle_radii, kernel);
    const auto middle_curvature = extrapolatedCurvature(
        partial, halved, space, bounds, polish_start, static_cast<double>(middle_size));
    const RunResult run =
        runIpopt(*app, middle, space, bounds, polish_start, options.max_iterations,
                 options.subset_tolerance, middle_curvature);
    result.subset_evaluations += run.evaluations + 6;
    if (run.found) {
      polish_start = run.best;
      curvature = extrapolatedCurvature(middle, partial, space, bounds, polish_start,
                                        static_cast<double>(n));
    }
  }
  GpLikelihoodWorkspace full(directions, radii, kernel);
  const RunResult best_run =
      runIpopt(*app, full, space, bounds, polish_start, options.final_max_iterations,
               options.final_tolerance, curvature);
  result.evaluations += best_run.evaluations;
  return finish(best_run, result);
}

}  // namespace tactex::estimation
