// `tactex campaign`: many insertion missions (objects x initial grasps x noise levels x
// policies) on worker processes into one resumable SQLite database; `merge` joins shard
// databases, `report` writes the summary and the paper's figures.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_report.hpp"
#include "cli_args.hpp"
#include "shipped_trees.hpp"
#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/campaign_runner.hpp"
#include "tactex/evaluation/campaign_store.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {

const char* const kCampaignHelp =
    "usage: tactex campaign [options] --out DIR\n"
    "       tactex campaign merge OUT DIR...\n"
    "       tactex campaign report DIR [--reference NAME] [--out REPORT_DIR]\n"
    "\n"
    "Runs every mission of objects x initial grasps x depth noise x cloud noise x policies,\n"
    "each with its own seed derived from what it is, on --jobs worker processes, into\n"
    "DIR/campaign.sqlite (tables configuration, missions, exploration_steps, runs). Each\n"
    "mission is written in one transaction: run the same command again after a kill and it\n"
    "continues where it stopped; a different configuration into the same DIR is refused with\n"
    "the field that differs. A mission's exception, timeout or dead worker is its outcome.\n"
    "  --trees NAME=TREE,...  the policies, each a tree (default: bo, random, exploit and\n"
    "                      explore, the shipped trees; under --protocol paper their\n"
    "                      trees/paper_protocol/ variants)\n"
    "  --objects LIST      canonical objects, e.g. 0-14 or 0,3,5-7 (default 0-14)\n"
    "  --seeds LIST        insertion tasks generated from these seeds instead, e.g. 1000-1023\n"
    "  --grasps K          K of the paper's 72 initial grasps (12 x 6), spread evenly\n"
    "                      (default 72)\n"
    "  --sim MODE          ideal (default), kinematic or dynamic (tactex run --help)\n"
    "  --noise-depth LIST  tactile depth noise levels (m, default 0), e.g. 0,0.002,0.004\n"
    "  --noise-cloud LIST  noise levels on the ideal mode's points (m, default 0)\n"
    "  --slip F            share of the roll not transmitted (default 0)\n"
    "  --protocol RULE     deployable (default: the trees stop on the belief) or paper (stop\n"
    "                      at the first step whose best orientation truly fits: TrulyFits,\n"
    "                      registered only here)\n"
    "  --budget N          the trees' exploration budget, which a failure counts in the\n"
    "                      report (default 10)\n"
    "  --timeout S         wall seconds a mission may run (default 600; 0: no limit)\n"
    "  --seed S            the campaign's seed, from which every mission's derives (default 1)\n"
    "  --jobs N            worker processes (default 1)\n"
    "  --shard K/N         run the missions whose index is K-1 modulo N (for job arrays)\n"
    "  --out DIR           the campaign folder (required)\n"
    "\n"
    "merge: writes OUT/campaign.sqlite with the missions of every DIR; refuses databases of\n"
    "different configurations and a mission found twice.\n"
    "report: writes report.md and PNG figures (steps per policy, success against each noise\n"
    "with more than one level) into REPORT_DIR (default DIR), paired t-tests against NAME\n"
    "(default bo).\n";

namespace {

namespace ev = evaluation;

std::string duration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  std::ostringstream text;
  if (s >= 3600)
    text << s / 3600 << " h " << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << " min";
  else if (s >= 60)
    text << s / 60 << " min " << std::setw(2) << std::setfill('0') << s % 60 << " s";
  else
    text << s << " s";
  return text.str();
}

// Missions done, failures, rate and time left: one updating line on a terminal, a plain line
// per mission otherwise (a batch system's log).
class ProgressLine {
 public:
  explicit ProgressLine(bool terminal) : terminal_(terminal) {}
  void show(const ev::CampaignProgress& p) {
    std::ostringstream line;
    line << "[" << duration(p.elapsed_seconds) << "] " << p.done << "/" << p.total << " missions, "
         << p.failures << " failed (" << p.errors << " errors), " << std::fixed
         << std::setprecision(p.missions_per_second < 1.0 ? 3 : 2) << p.missions_per_second
         << "/s, " << duration(p.seconds_left) << " left | " << p.last;
    if (terminal_) {
      std::cerr << "\r\033[K" << line.str().substr(0, 160) << std::flush;
      shown_ = true;
    } else {
      std::cerr << line.str() << "\n";
    }
  }
  void finish() {
    if (shown_) std::cerr << "\n";
  }

 private:
  bool terminal_;
  bool shown_ = false;
};

std::vector<ev::CampaignPolicy> parseTrees(const std::string& text) {
  std::vector<ev::CampaignPolicy> policies;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == item.size()) {
      throw UsageError("--trees '" + item + "': expected NAME=TREE.xml");
    }
    policies.push_back({item.substr(0, equals), item.substr(equals + 1)});
  }
  if (policies.empty()) throw UsageError("--trees: no policy");
  return policies;
}

std::vector<ev::CampaignPolicy> defaultTrees(ev::StoppingProtocol protocol) {
  const std::filesystem::path trees = shippedTreesDirectory();
  if (protocol == ev::StoppingProtocol::kPaper) {
    const std::filesystem::path paper = trees / "paper_protocol";
    return {{"bo", (paper / "insert_unknown_object.xml").string()},
            {"random", (paper / "random.xml").string()},
            {"exploit", (paper / "exploit_only.xml").string()},
            {"explore", (paper / "explore_only.xml").string()}};
  }
  return {{"bo", (trees / "insert_unknown_object.xml").string()},
          {"random", (trees / "baselines/random.xml").string()},
          {"exploit", (trees / "baselines/exploit_only.xml").string()},
          {"explore", (trees / "baselines/explore_only.xml").string()}};
}

// A library refusal of a value the command line gave, as a usage error naming the flag.
template <typename Parse>
auto flagValue(const std::string& flag, const std::string& text, Parse parse) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& error) {
    throw UsageError(flag + ": " + error.what());
  }
}

int runMerge(const std::vector<std::string>& args) {
  if (args.size() < 3) throw UsageError("merge needs OUT and at least one DIR");
  const std::vector<std::filesystem::path> inputs(args.begin() + 2, args.end());
  const int copied = ev::mergeCampaigns(args[1], inputs);
  std::cout << "merged " << copied << " missions from " << inputs.size()
            << " campaign folders into " << ev::CampaignStore::databasePath(args[1]).string()
            << "\n";
  return 0;
}

int runReport(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(std::vector<std::string>(args.begin() + 1, args.end()),
                                      {"--reference", "--out"}, {});
  if (parsed.positional.size() != 1) throw UsageError("report needs exactly one DIR");
  const std::filesystem::path dir = parsed.positional[0];
  const std::filesystem::path out = parsed.value("--out").value_or(dir.string());
  const CampaignReportFiles files =
      writeCampaignReport(dir, out, parsed.value("--reference").value_or(""));
  std::cout << "wrote " << files.markdown.string();
  for (const auto& figure : files.figures)
    std::cout << " " << figure.string();
  std::cout << "\n";
  return 0;
}

}  // namespace

int runCampaign(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") return runMerge(args);
  if (!args.empty() && args[0] == "report") return runReport(args);
  const ParsedArgs parsed = parseArgs(
      args,
      {"--trees", "--objects", "--seeds", "--grasps", "--sim", "--noise-depth", "--noise-cloud",
       "--slip", "--protocol", "--budget", "--timeout", "--seed", "--jobs", "--shard", "--out"},
      {});
  if (!parsed.positional.empty()) {
    throw UsageError("unexpected '" + parsed.positional[0] + "' (merge and report come first)");
  }
  if (!parsed.has("--out")) throw UsageError("--out DIR is required");
  ev::CampaignConfig config;
  config.protocol = flagValue("--protocol", parsed.value("--protocol").value_or("deployable"),
                              ev::parseStoppingProtocol);
  config.policies =
      parsed.has("--trees") ? parseTrees(*parsed.value("--trees")) : defaultTrees(config.protocol);
  if (parsed.has("--objects") && parsed.has("--seeds")) {
    throw UsageError("--objects or --seeds, not both");
  }
  if (parsed.has("--seeds")) {
    config.tasks = ev::TaskSource::kGenerated;
    config.objects = flagValue("--seeds", *parsed.value("--seeds"), ev::parseIndexList);
  } else {
    config.objects =
        flagValue("--objects", parsed.value("--objects").value_or("0-14"), ev::parseIndexList);
  }
  config.grasps = static_cast<int>(parsed.count("--grasps", 72));
  config.mode = flagValue("--sim", parsed.value("--sim").value_or("ideal"), ev::parseSensingMode);
  const auto noise = [&](const std::string& flag) {
    return flagValue(flag, parsed.value(flag).value_or("0"),
                     [&](const std::string& text) { return ev::parseNumberList(text, flag); });
  };
  config.depth_noise = noise("--noise-depth");
  config.cloud_noise = noise("--noise-cloud");
  config.slip = parsed.real("--slip", 0.0);
  config.budget = static_cast<int>(parsed.count("--budget", 10));
  config.mission_timeout = parsed.real("--timeout", 600.0);
  config.seed = parsed.count("--seed", 1);
  config.program = "tactex " + ev::fileDigest("/proc/self/exe");

  ev::CampaignRunOptions options;
  options.jobs = static_cast<int>(parsed.count("--jobs", 1));
  if (options.jobs < 1) throw UsageError("--jobs: expected at least 1");
  if (parsed.has("--shard")) {
    options.shard = flagValue("--shard", *parsed.value("--shard"), ev::parseShard);
  }
  ProgressLine line(isatty(STDERR_FILENO) != 0);
  options.progress = [&line](const ev::CampaignProgress& progress) { line.show(progress); };
  const std::filesystem::path out = *parsed.value("--out");
  const ev::CampaignRunSummary summary = ev::runCampaign(config, out, options);
  line.finish();
  std::cout << "campaign: " << summary.planned << " missions";
  if (options.shard.count > 1) std::cout << " in shard " << options.shard.text();
  std::cout << ", " << summary.already_recorded << " already recorded, " << summary.ran
            << " run in " << std::fixed << std::setprecision(1) << summary.wall_seconds << " s";
  if (summary.ran > 0) {
    std::cout << " (" << std::setprecision(3) << summary.ran / summary.wall_seconds
              << " missions/s)";
  }
  std::cout << ", " << summary.failures << " failed (" << summary.errors << " errors or timeouts); "
            << ev::CampaignStore::databasePath(out).string() << "\n";
  return 0;
}

}  // namespace tactex::cli
