#!/usr/bin/python3
"""scikit-learn's GaussianProcessRegressor on data written by the tactex belief tests and bench.

The tactex kernel, a squared exponential on the chordal distance of unit directions with a
constant mean, equals ConstantKernel * RBF + WhiteKernel on the 3D unit vectors once the mean
is subtracted from the radii (normalize_y=False, alpha=0); with `nu` in params.txt (1.5 or 2.5)
the Matern kernel of that smoothness takes the RBF's place.

usage: sklearn_reference.py MODE DIR
  DIR holds directions.txt (N x 3), radii.txt (N), params.txt (key value lines: length_scale,
  signal_variance, noise_variance, mean, bounds min_/max_*, restarts, repeats) and for
  prediction queries.txt (M x 3). Results go to DIR/result.txt as key value lines and
  DIR/predicted_mean.txt, DIR/predicted_variance.txt.
  Times are CPU seconds (time.process_time), steadier than wall time on a shared machine.
  MODE: fixed  - fit with fixed hyperparameters, predict mean and variance (with noise), LML
        fit    - maximize the LML over the bounds from the given start with `restarts` restarts
        time   - wall-clock seconds of fixed-hyperparameter LML with gradient, of a fit, and of
                 fit + predict on the queries
"""
import sys
import time

try:
    import numpy as np
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel
except ImportError as error:  # the C++ side turns this exit code into a test failure
    sys.stderr.write("scikit-learn is not importable by %s (%s): install python3-sklearn\n"
                     % (sys.executable, error))
    sys.exit(3)


def read_params(directory):
    params = {}
    with open(directory + "/params.txt") as handle:
        for line in handle:
            key, value = line.split()
            params[key] = float(value)
    return params


def kernel(params, fixed):
    bounds = "fixed" if fixed else None
    def b(name):
        return bounds or (params["min_" + name], params["max_" + name])
    if "nu" in params:
        shape = Matern(params["length_scale"], length_scale_bounds=b("length_scale"),
                       nu=params["nu"])
    else:
        shape = RBF(params["length_scale"], length_scale_bounds=b("length_scale"))
    return (ConstantKernel(params["signal_variance"], constant_value_bounds=b("signal_variance"))
            * shape
            + WhiteKernel(params["noise_variance"], noise_level_bounds=b("noise_variance")))


def regressor(params, fixed):
    return GaussianProcessRegressor(kernel(params, fixed), alpha=0.0, normalize_y=False,
                                    optimizer=None if fixed else "fmin_l_bfgs_b",
                                    n_restarts_optimizer=int(params.get("restarts", 0)),
                                    random_state=0)


def write_result(directory, values):
    with open(directory + "/result.txt", "w") as handle:
        for key, value in values.items():
            handle.write("%s %.17g\n" % (key, value))


def main():
    mode, directory = sys.argv[1], sys.argv[2]
    params = read_params(directory)
    x = np.loadtxt(directory + "/directions.txt", ndmin=2)
    y = np.loadtxt(directory + "/radii.txt", ndmin=1) - params["mean"]
    if mode == "fixed":
        gp = regressor(params, True).fit(x, y)
        queries = np.loadtxt(directory + "/queries.txt", ndmin=2)
        mean, std = gp.predict(queries, return_std=True)
        np.savetxt(directory + "/predicted_mean.txt", mean + params["mean"], fmt="%.17g")
        np.savetxt(directory + "/predicted_variance.txt", std ** 2, fmt="%.17g")
        write_result(directory, {"log_marginal_likelihood": gp.log_marginal_likelihood_value_})
    elif mode == "fit":
        gp = regressor(params, False).fit(x, y)
        k = gp.kernel_
        write_result(directory, {"log_marginal_likelihood": gp.log_marginal_likelihood_value_,
                                 "signal_variance": k.k1.k1.constant_value,
                                 "length_scale": k.k1.k2.length_scale,
                                 "noise_variance": k.k2.noise_level})
    elif mode == "time":
        repeats = int(params.get("repeats", 1))
        queries = np.loadtxt(directory + "/queries.txt", ndmin=2)
        fixed = regressor(params, True).fit(x, y)
        theta = fixed.kernel_.theta
        start = time.process_time()
        for _ in range(repeats):
            fixed.log_marginal_likelihood(theta, eval_gradient=True)
        lml_seconds = (time.process_time() - start) / repeats
        start = time.process_time()
        fitted = regressor(params, False).fit(x, y)
        fit_seconds = time.process_time() - start
        start = time.process_time()
        regressor(params, True).fit(x, y).predict(queries, return_std=True)
        predict_seconds = time.process_time() - start
        write_result(directory, {"lml_gradient_seconds": lml_seconds,
                                 "fit_seconds": fit_seconds,
                                 "fit_log_marginal_likelihood":
                                     fitted.log_marginal_likelihood_value_,
                                 "fit_predict_seconds": predict_seconds})
    else:
        sys.stderr.write("unknown mode %s\n" % mode)
        sys.exit(2)


if __name__ == "__main__":
    main()
