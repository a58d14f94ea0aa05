// `tactex score`: how likely each orientation of a belief fits a hole, by Monte-Carlo sampling
// of the shape belief, with a heat map over the tilt grid.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "orientation_score_map.hpp"
#include "parameter_flags.hpp"
#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/point_cloud_io.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {

const char* const kScoreHelp =
    "usage: tactex score --belief DIR --hole FILE [options]\n"
    "\n"
    "Refits the belief in DIR (cloud.ply and hyperparameters.json, as `tactex reconstruct`\n"
    "writes them) with its stored hyperparameters, draws joint samples of the surface, and\n"
    "scores every candidate orientation against the hole (tactex-hole file). Prints the best\n"
    "orientations with their mean score, its standard deviation and the probability that the\n"
    "insertion error is below 3 mm, one JSON line each, and writes score_map.png: per tilt of\n"
    "the insertion axis (azimuth across, polar angle down), the best mean score over the\n"
    "rotations about the axis (top) and its standard deviation (below), in mm, with the best\n"
    "orientation marked.\n"
    "  --samples N       joint samples (default 64)\n"
    "  --top N           orientations to print (default 5)\n"
    "  --tilt-step DEG   tilt grid spacing (default 9)\n"
    "  --axial-step DEG  rotation about the insertion axis (default 5)\n"
    "  --out DIR         where score_map.png goes (default: the belief DIR)\n"
    "  --seed S          seed of the samples (default 1)\n"
    "  --theta-bins N  --slab-width M  --success-error M\n"
    "                    scoring options (ScoringOptions); a value out of range is refused\n"
    "                    with its unit and range\n"
    "  --policy NAME     also print, as one JSON line, the section the acquisition policy\n"
    "                    NAME (ucb, exploit, explore, random) would explore next\n"
    "  --lambda L        UCB's weight on the spread (default 1; implies --policy ucb)\n";

namespace {

constexpr double kDegree = 3.141592653589793 / 180.0;

double jsonNumber(const std::string& text, const std::string& key, const std::string& file) {
  const std::regex pattern("\"" + key + "\"\\s*:\\s*([-+0-9.eE]+)");
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) {
    throw std::invalid_argument(file + ": no numeric \"" + key + "\" entry");
  }
  return std::stod(match[1].str());
}

estimation::GpHyperparameters readHyperparameters(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": cannot open the hyperparameter file");
  std::stringstream text;
  text << in.rdbuf();
  estimation::GpHyperparameters h;
  h.length_scale = jsonNumber(text.str(), "length_scale", file);
  h.signal_variance = jsonNumber(text.str(), "signal_variance_m2", file);
  h.noise_variance = jsonNumber(text.str(), "noise_variance_m2", file);
  h.mean = jsonNumber(text.str(), "mean_radius_m", file);
  return h;
}

// The kernel the belief was fitted with; files from before the kernel was chosen by name
// describe the squared exponential in words.
std::string readKernel(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string content = text.str();
  if (!std::regex_search(content, match, std::regex("\"kernel\"\\s*:\\s*\"([^\"]*)\""))) {
    throw std::invalid_argument(file + ": no \"kernel\" entry");
  }
  const std::string name = match[1].str();
  if (name.rfind("squared exponential", 0) == 0) return "squared_exponential";
  try {
    return estimation::toString(estimation::parseGpKernel(name));
  } catch (const std::invalid_argument& unknown) {
    throw std::invalid_argument(file + ": " + unknown.what());
  }
}

double parseDegrees(const ParsedArgs& parsed, const std::string& flag, double fallback) {
  const auto text = parsed.value(flag);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !(value > 0.0) || !std::isfinite(value)) {
    throw UsageError(flag + " expects a positive number of degrees, got '" + *text + "'");
  }
  return value;
}

void printNextSection(const estimation::SectionChoice& next) {
  std::cout << std::setprecision(6)
            << "{\"next_section\": {\"policy\": " << bt::jsonQuote(next.policy)
            << ", \"lambda\": " << next.lambda << ", \"orientation\": " << next.orientation_index
            << ", \"section_height_m\": " << next.section_height
            << ", \"section_width_m\": " << next.section_width
            << ", \"section_mean_score_m\": " << next.section_mean
            << ", \"section_std_score_m\": " << next.section_stddev << "}}\n";
}

}  // namespace

int runScore(const std::vector<std::string>& args) {
  std::set<std::string> flags{"--belief",    "--hole",       "--samples", "--top",
                              "--tilt-step", "--axial-step", "--out",     "--seed"};
  addFlags(estimation::ScoringOptions::parameters(), flags);
  addFlags(estimation::AcquisitionSettings::parameters(), flags);
  const ParsedArgs parsed = parseArgs(args, flags, {});
  if (!parsed.positional.empty()) throw UsageError("unexpected argument " + parsed.positional[0]);
  const auto belief_dir = parsed.value("--belief");
  const auto hole_file = parsed.value("--hole");
  if (!belief_dir || !hole_file) throw UsageError("--belief and --hole are required");
  const auto samples = static_cast<int>(parsed.count("--samples", 64));
  if (samples < 1) throw UsageError("--samples expects at least 1");
  const auto top = static_cast<int>(parsed.count("--top", 5));
  const auto scoring = optionsFrom(parsed, estimation::ScoringOptions::parameters());
  const auto acquisition = optionsFrom(parsed, estimation::AcquisitionSettings::parameters());
  const bool print_next = parsed.has("--policy") || parsed.has("--lambda");

  const robot::HoleContour hole = robot::readHoleFile(*hole_file);
  const std::filesystem::path dir(*belief_dir);
  const Eigen::Matrix3Xd cloud = estimation::readPointCloud((dir / "cloud.ply").string());
  estimation::ShapeBeliefOptions belief_options;
  belief_options.kernel = readKernel((dir / "hyperparameters.json").string());
  estimation::ShapeBelief belief(belief_options);
  belief.fit(cloud, readHyperparameters((dir / "hyperparameters.json").string()));

  auto grid =
      std::make_shared<const estimation::DirectionGrid>(estimation::DirectionGrid::latLong(64, 32));
  std::mt19937_64 rng(parsed.count("--seed", 1));
  estimation::SurfaceSamples surface = belief.sample(grid, samples, rng);
  surface.holdRadiiAtLeast();
  estimation::FitScorer scorer(
      hole, grid,
      estimation::OrientationGrid::tiltGrid(parseDegrees(parsed, "--tilt-step", 9.0),
                                            parseDegrees(parsed, "--axial-step", 5.0)),
      scoring);
  const estimation::OrientationScores scores = scorer.scoreOrientations(surface);

  std::vector<int> order(static_cast<std::size_t>(scores.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return scores.mean[a] > scores.mean[b]; });
  for (int rank = 0; rank < std::min(top, scores.size()); ++rank) {
    const int o = order[static_cast<std::size_t>(rank)];
    const estimation::OrientationAngles angles = scorer.orientations().angles(o);
    const Eigen::Quaterniond q = scorer.orientations().quaternion(o);
    std::cout << std::setprecision(6) << "{\"rank\": " << rank + 1 << ", \"orientation\": " << o
              << ", \"tilt_polar_deg\": " << angles.tilt_polar / kDegree
              << ", \"tilt_azimuth_deg\": " << angles.tilt_azimuth / kDegree
              << ", \"axial_deg\": " << angles.axial / kDegree << ", \"quaternion_wxyz\": ["
              << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
              << "], \"mean_score_m\": " << scores.mean[o]
              << ", \"std_score_m\": " << scores.stddev[o]
              << ", \"fit_probability\": " << scores.fit_probability[o] << "}\n";
  }
  if (print_next) printNextSection(estimation::acquire(scorer, scores, surface, acquisition, rng));
  const std::filesystem::path out = parsed.value("--out").value_or(*belief_dir);
  std::filesystem::create_directories(out);
  writeOrientationScoreMap(scorer.orientations(), scores, order.front(),
                           "Orientation scores against " +
                               std::filesystem::path(*hole_file).filename().string() + " (" +
                               std::to_string(samples) + " belief samples)",
                           (out / "score_map.png").string());
  std::cout << "{\"heat_map\": " << bt::jsonQuote((out / "score_map.png").string()) << "}\n";
  return 0;
}

}  // namespace tactex::cli
