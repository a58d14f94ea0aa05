// `tactex evaluate belief`: the shape belief's calibration and outline error against the true
// outline, over generated tasks and point counts (evaluation/belief_calibration.hpp).
// Evaluation tooling: it holds the truth, and reads it only after each fit.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "number_text.hpp"
#include "parameter_flags.hpp"
#include "tactex/evaluation/belief_calibration.hpp"
#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/campaign_statistics.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {
namespace {

const char* const kFitPrefix = "fit";

std::string buildHelp() {
  std::string text =
      "usage: tactex evaluate belief --out DIR [options]\n"
      "\n"
      "Fits the shape belief to true surface points of generated insertion tasks and compares\n"
      "it with the true outline (the outermost crossing of the surface along each ray from the\n"
      "object's volume centroid, where the belief is centred) over a Fibonacci set of\n"
      "directions: calibration is the share of true radii inside the posterior mean +- 2\n"
      "standard deviations of the latent radius (noise-free, what the scorer samples; the\n"
      "share with the fitted noise added is reported too), the error is |mean - true|.\n"
      "Progress goes to stderr, one line per task and point count.\n"
      "  --seeds LIST      generated tasks by seed (default 1000-1023, the held-out tasks;\n"
      "                    never tune on the canonical 15)\n"
      "  --points LIST     point counts per task (default 150,600,1500)\n"
      "  --from WHAT       surface: uniform by area over the whole true surface (default);\n"
      "                    outline: only points that are the outermost crossing of their ray\n"
      "  --directions N    directions compared (default 10000)\n"
      "  --seed S          seed of the points and the fit's restarts (default 1)\n"
      "  --score           also score every candidate orientation against the task's hole\n"
      "                    (64 joint samples, as the missions do) and judge the best one by\n"
      "                    the truth: does it fit within 2 mm? (the belief's ceiling)\n"
      "  --out DIR         results.csv (one row per task and count) and summary.json\n"
      "\n"
      "Belief (ShapeBeliefOptions):\n";
  text += flagHelp(estimation::ShapeBeliefOptions::parameters());
  text += "Hyperparameter fit (GpFitOptions):\n";
  text += flagHelp(estimation::GpFitOptions::parameters(), kFitPrefix);
  return text;
}

std::vector<int> parseCounts(const std::string& text) {
  std::vector<int> counts;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty() || item.size() > 6 ||
        item.find_first_not_of("0123456789") != std::string::npos) {
      throw UsageError("--points '" + text + "': '" + item +
                       "' is not a count; expected a list such as 150,600,1500");
    }
    counts.push_back(std::stoi(item));
  }
  if (counts.empty() || text.back() == ',') {
    throw UsageError("--points '" + text + "': expected a list such as 150,600,1500");
  }
  return counts;
}

std::string fixed(double value, int decimals) {
  return fixedText(value, decimals, "nan");
}

std::string progressLine(const evaluation::BeliefCalibrationRow& row, std::size_t done,
                         std::size_t total) {
  std::ostringstream line;
  line << "[" << done << "/" << total << "] task " << row.task_seed << ", " << row.points
       << " points: ";
  if (!row.error.empty()) return line.str() + "FAILED: " + row.error;
  const evaluation::BeliefCalibration& c = row.calibration;
  const estimation::GpHyperparameters& h = row.hyperparameters;
  line << "calibration " << fixed(c.coverage, 3) << " (with noise " << fixed(c.coverage_noisy, 3)
       << "), error median " << fixed(c.median_error * 1e3, 2) << " mm, p90 "
       << fixed(c.p90_error * 1e3, 2) << " mm, sd median " << fixed(c.median_sd * 1e3, 2)
       << " mm, confidently wrong " << fixed(c.confidently_wrong, 3) << "; length scale "
       << fixed(h.length_scale, 3) << ", noise sd " << fixed(std::sqrt(h.noise_variance) * 1e3, 3)
       << " mm, fit " << fixed(row.fit_seconds, 2) << " s";
  if (std::isfinite(row.best_true_error)) {
    line << "; best orientation misses by " << fixed(row.best_true_error * 1e3, 2)
         << " mm, fit probability " << fixed(row.best_fit_probability, 2);
  }
  return line.str();
}

// A scored figure of a run without --score is an empty CSV cell.
std::string optionalFixed(double value, int decimals) {
  return fixedText(value, decimals, "");
}

void writeResults(const std::filesystem::path& file,
                  const std::vector<evaluation::BeliefCalibrationRow>& rows) {
  std::ofstream out(file);
  out << "task_seed,points,directions,missed,coverage,coverage_noisy,median_error_mm,"
         "p90_error_mm,max_error_mm,p90_overshoot_mm,median_sd_mm,p90_sd_mm,confidently_wrong,"
         "length_scale,signal_sd_mm,noise_sd_mm,mean_mm,fit_seconds,best_true_error_mm,"
         "best_fit_probability,error\n";
  for (const auto& row : rows) {
    const evaluation::BeliefCalibration& c = row.calibration;
    const estimation::GpHyperparameters& h = row.hyperparameters;
    out << row.task_seed << "," << row.points << "," << c.directions << "," << c.missed << ","
        << fixed(c.coverage, 4) << "," << fixed(c.coverage_noisy, 4) << ","
        << fixed(c.median_error * 1e3, 3) << "," << fixed(c.p90_error * 1e3, 3) << ","
        << fixed(c.max_error * 1e3, 3) << "," << fixed(c.p90_overshoot * 1e3, 3) << ","
        << fixed(c.median_sd * 1e3, 3) << "," << fixed(c.p90_sd * 1e3, 3) << ","
        << fixed(c.confidently_wrong, 4) << "," << fixed(h.length_scale, 4) << ","
        << fixed(std::sqrt(h.signal_variance) * 1e3, 3) << ","
        << fixed(std::sqrt(h.noise_variance) * 1e3, 4) << "," << fixed(h.mean * 1e3, 3) << ","
        << fixed(row.fit_seconds, 3) << "," << optionalFixed(row.best_true_error * 1e3, 3) << ","
        << optionalFixed(row.best_fit_probability, 3) << "," << bt::jsonQuote(row.error) << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

double median(const std::vector<double>& values) {
  return values.empty() ? 0.0 : evaluation::quantile(values, 0.5);
}

// Per point count: the mean and the smallest calibration over the tasks, and the medians over
// the tasks of the per-task error figures.
nlohmann::json summarize(const std::vector<evaluation::BeliefCalibrationRow>& rows,
                         const std::vector<int>& counts) {
  nlohmann::json per_count = nlohmann::json::array();
  for (int count : counts) {
    std::vector<double> coverage, noisy, median_error, p90_error, median_sd, wrong, seconds;
    int failed = 0, scored = 0, best_fits = 0;
    for (const auto& row : rows) {
      if (row.points != count) continue;
      if (!row.error.empty()) {
        ++failed;
        continue;
      }
      coverage.push_back(row.calibration.coverage);
      noisy.push_back(row.calibration.coverage_noisy);
      median_error.push_back(row.calibration.median_error);
      p90_error.push_back(row.calibration.p90_error);
      median_sd.push_back(row.calibration.median_sd);
      wrong.push_back(row.calibration.confidently_wrong);
      seconds.push_back(row.fit_seconds);
      if (std::isfinite(row.best_true_error)) {
        ++scored;
        if (row.best_true_error < robot::kInsertionTolerance) ++best_fits;
      }
    }
    const auto mean = [](const std::vector<double>& v) {
      double sum = 0.0;
      for (double x : v)
        sum += x;
      return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
    };
    per_count.push_back(
        {{"points", count},
         {"tasks", coverage.size()},
         {"failed", failed},
         {"coverage_mean", mean(coverage)},
         {"coverage_min",
          coverage.empty() ? 0.0 : *std::min_element(coverage.begin(), coverage.end())},
         {"coverage_noisy_mean", mean(noisy)},
         {"median_error_mm_median", median(median_error) * 1e3},
         {"p90_error_mm_median", median(p90_error) * 1e3},
         {"p90_error_mm_max",
          p90_error.empty() ? 0.0 : *std::max_element(p90_error.begin(), p90_error.end()) * 1e3},
         {"median_sd_mm_median", median(median_sd) * 1e3},
         {"confidently_wrong_mean", mean(wrong)},
         {"fit_seconds_median", median(seconds)},
         {"scored_tasks", scored},
         {"best_orientation_truly_fits", best_fits}});
  }
  return per_count;
}

int runBeliefEvaluationCommand(const std::vector<std::string>& args) {
  std::set<std::string> generic;
  addFlags(estimation::ShapeBeliefOptions::parameters(), generic);
  addFlags(estimation::GpFitOptions::parameters(), generic, kFitPrefix);
  std::set<std::string> flags{"--seeds", "--points", "--from", "--directions", "--seed", "--out"};
  flags.insert(generic.begin(), generic.end());
  const ParsedArgs parsed = parseArgs(args, flags, {"--score"});
  if (!parsed.positional.empty()) throw UsageError("unexpected argument " + parsed.positional[0]);
  const auto out_text = parsed.value("--out");
  if (!out_text) throw UsageError("--out is required");
  const std::filesystem::path out(*out_text);

  evaluation::BeliefCalibrationSettings settings;
  try {
    settings.seeds = evaluation::parseIndexList(parsed.value("--seeds").value_or("1000-1023"));
    settings.points =
        evaluation::parseCalibrationPoints(parsed.value("--from").value_or("surface"));
  } catch (const std::invalid_argument& refusal) {
    throw UsageError(refusal.what());
  }
  settings.point_counts = parseCounts(parsed.value("--points").value_or("150,600,1500"));
  for (int count : settings.point_counts) {
    if (count < 8) throw UsageError("--points: " + std::to_string(count) + ", expected >= 8");
  }
  const std::uint64_t directions = parsed.count("--directions", 10000);
  if (directions < 100 || directions > 1000000) {
    throw UsageError("--directions " + std::to_string(directions) + ": expected 100..1000000");
  }
  settings.directions = static_cast<int>(directions);
  settings.seed = parsed.count("--seed", 1);
  if (parsed.has("--score")) settings.score_samples = 64;
  setFromFlags(parsed, estimation::ShapeBeliefOptions::parameters(), settings.belief);
  setFromFlags(parsed, estimation::GpFitOptions::parameters(), settings.belief.fit, kFitPrefix);
  try {
    settings.belief.validate();
  } catch (const std::invalid_argument& refusal) {
    throw UsageError(refusal.what());
  }
  std::filesystem::create_directories(out);

  const std::size_t total = settings.seeds.size() * settings.point_counts.size();
  std::size_t done = 0;
  const auto rows = evaluation::evaluateBeliefCalibration(
      settings, [&](const evaluation::BeliefCalibrationRow& row) {
        std::cerr << progressLine(row, ++done, total) << std::endl;
      });
  writeResults(out / "results.csv", rows);

  nlohmann::json summary;
  summary["command"] = "evaluate belief";
  summary["per_point_count"] = summarize(rows, settings.point_counts);
  nlohmann::json belief = nlohmann::json::object();
  for (const robot::ParameterInfo& info : estimation::ShapeBeliefOptions::parameters().describe())
    belief[info.name] =
        estimation::ShapeBeliefOptions::parameters().get(settings.belief, info.name);
  summary["config"] = {{"seeds", evaluation::formatIndexList(settings.seeds)},
                       {"points", settings.point_counts},
                       {"from", evaluation::toString(settings.points)},
                       {"directions", settings.directions},
                       {"seed", settings.seed},
                       {"score_samples", settings.score_samples},
                       {"belief", belief}};
  summary["calibration_note"] =
      "coverage: share of true outline radii within the belief's mean +- 2 latent sd (no noise); "
      "coverage_noisy adds the fitted noise variance";
  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary["per_point_count"].dump() << "\n";
  return 0;
}

}  // namespace

const std::string& evaluateBeliefHelp() {
  static const std::string text = buildHelp();
  return text;
}

int runBeliefEvaluation(const std::vector<std::string>& args) {
  return runBeliefEvaluationCommand(args);
}

}  // namespace tactex::cli
