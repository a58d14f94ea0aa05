#include "campaign_report.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "number_text.hpp"
#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/campaign_statistics.hpp"
#include "tactex/evaluation/campaign_store.hpp"
#include "tactex/evaluation/mission_diagnosis.hpp"
#include "tactex/figures/box_plot.hpp"
#include "tactex/figures/line_plot.hpp"

namespace tactex::cli {
namespace {

namespace ev = evaluation;

std::string fixed(double value, int digits) {
  if (std::isinf(value)) return value > 0 ? "+inf" : "-inf";
  return fixedText(value, digits, "-");
}

std::string percent(double fraction) {
  return fixed(100.0 * fraction, 1) + " %";
}

// p-values span many decades: three significant digits, and a floor where the double ends.
std::string pValue(double p) {
  if (std::isnan(p)) return "-";
  if (p < 1e-300) return "< 1e-300";
  std::ostringstream text;
  text << std::setprecision(3) << p;
  return text.str();
}

std::string field(const ev::CampaignFields& fields, const std::string& name) {
  for (const auto& [key, value] : fields) {
    if (key == name) return value;
  }
  throw std::runtime_error("the campaign database has no '" + name + "' field");
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    items.push_back(item);
  return items;
}

// The paper's own numbers (Sec. IV, Fig. 6 and 7) for the methods it compared, by the names
// the default campaign gives them.
struct PaperMethod {
  const char* policy;
  const char* method;
  const char* mean_steps;  // DESIGN.md: the authors' preliminary runs
};
constexpr PaperMethod kPaperMethods[] = {{"bo", "BO (UCB)", "2.7-3.7"},
                                         {"exploit", "exploit-only", "3.5-5.0"},
                                         {"explore", "explore-only", "3.1-4.7"},
                                         {"random", "random", "4.3-7.5"}};
const PaperMethod* paperMethod(const std::string& policy) {
  for (const PaperMethod& method : kPaperMethods) {
    if (policy == method.policy) return &method;
  }
  return nullptr;
}
const char* paperSignificance(const std::string& policy) {
  if (policy == "exploit" || policy == "explore") return "BO fewer steps, p < 0.01";
  if (policy == "random") return "BO fewer steps, p < 0.001";
  return "-";
}

void writeNoiseFigure(const std::vector<ev::NoiseCurve>& curves, const std::string& title,
                      const std::string& x_label, const std::filesystem::path& png) {
  figures::LinePlotFigure figure;
  figure.title = title;
  figure.x_label = x_label;
  figure.y_label = "success rate (%)";
  figure.y_range = std::array<double, 2>{0.0, 100.0};
  for (const ev::NoiseCurve& curve : curves) {
    if (curve.noise.empty()) continue;
    figures::LineSeries series;
    series.name = curve.policy;
    for (std::size_t i = 0; i < curve.noise.size(); ++i) {
      series.x.push_back(curve.noise[i] * 1e3);
      series.y.push_back(100.0 * curve.success_rate[i]);
    }
    figure.series.push_back(series);
  }
  figures::writeLinePlot(figure, png.string());
}

void noiseTable(std::ostream& md, const std::vector<ev::NoiseCurve>& curves,
                const std::string& what) {
  md << "| policy |";
  for (const double level : curves.front().noise)
    md << " " << what << " " << fixed(level * 1e3, 2) << " mm |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < curves.front().noise.size(); ++i)
    md << " --- |";
  md << "\n";
  for (const ev::NoiseCurve& curve : curves) {
    md << "| " << curve.policy << " |";
    for (std::size_t i = 0; i < curve.noise.size(); ++i) {
      md << " " << percent(curve.success_rate[i]) << " (" << curve.missions[i] << ") |";
    }
    md << "\n";
  }
}

// What the deployable stop trusts: per bin of the belief's fit probability for its best
// orientation, how often that orientation truly fitted.
void calibrationTable(std::ostream& md, const std::vector<ev::FitCalibrationBin>& bins) {
  md << "## The fit probability against the truth\n\n"
     << "Every exploration step of every mission, by the fit probability the belief gave its "
        "best orientation, and how often that orientation truly fitted (true error below the "
        "success threshold). A calibrated belief's share truly fitting lies within its bin; "
        "the deployable stop trusts the bins at and above the tree's threshold.\n\n"
     << "| fit probability | steps | mean fit probability | truly fitted |\n"
     << "| --- | --- | --- | --- |\n";
  for (const ev::FitCalibrationBin& bin : bins) {
    md << "| " << fixed(bin.low, 1) << "-" << fixed(bin.high, 1) << " | " << bin.steps << " | "
       << (bin.steps > 0 ? fixed(bin.mean_fit_probability, 3) : std::string("-")) << " | "
       << (bin.steps > 0 ? percent(static_cast<double>(bin.truly_fit) / bin.steps) + " (" +
                               std::to_string(bin.truly_fit) + ")"
                         : std::string("-"))
       << " |\n";
  }
  md << "\n";
}

// Where the failed missions were lost (evaluation::diagnoseMission), per policy: the stages in
// the order a mission passes them, then any other the database holds.
void lostInTable(std::ostream& md, const std::vector<ev::MissionRecord>& records,
                 const std::vector<std::string>& policies) {
  std::vector<std::string> stages = ev::diagnosisStages();
  std::map<std::string, std::map<std::string, int>> counts;  // policy -> stage -> missions
  for (const ev::MissionRecord& r : records) {
    if (r.success || r.lost_in.empty()) continue;
    ++counts[r.policy][r.lost_in];
    if (std::find(stages.begin(), stages.end(), r.lost_in) == stages.end()) {
      stages.push_back(r.lost_in);
    }
  }
  if (counts.empty()) return;
  md << "## Where the failed missions were lost\n\n"
     << "The first broken link of each failed mission, judged by the truth after its tree "
        "finished: the tree's own motion failing (time, grasp, exploration, reorientation), a "
        "sensed cloud that does not hold against the true surface (median over 1.5 mm or more "
        "than 10% of its points beyond 3 mm), a belief whose best orientation truly misses, "
        "an object that ended in another orientation than the fitting one it chose, or "
        "insertion nodes that refused or failed a fitting one. The database's `diagnosis` "
        "column gives each mission's numbers.\n\n"
     << "| policy |";
  for (const std::string& stage : stages)
    md << " " << stage << " |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < stages.size(); ++i)
    md << " --- |";
  md << "\n";
  for (const std::string& policy : policies) {
    md << "| " << policy << " |";
    std::map<std::string, int>& lost = counts[policy];
    for (const std::string& stage : stages)
      md << " " << lost[stage] << " |";
    md << "\n";
  }
  md << "\n";
}

}  // namespace

CampaignReportFiles writeCampaignReport(const std::filesystem::path& dir,
                                        const std::filesystem::path& out,
                                        const std::string& reference_in) {
  const ev::CampaignStore store = ev::CampaignStore::open(dir);
  const ev::CampaignFields fields = store.fields();
  const std::vector<ev::MissionRecord> records = store.missions();
  if (records.empty()) {
    throw std::runtime_error(store.path().string() + " holds no recorded mission yet");
  }
  const std::vector<std::string> policies = splitList(field(fields, "policies"));
  const std::string reference = reference_in.empty() ? "bo" : reference_in;
  const int budget = std::stoi(field(fields, "budget"));
  const std::vector<std::string> depth_levels = splitList(field(fields, "noise_depth"));
  const std::vector<std::string> cloud_levels = splitList(field(fields, "noise_cloud"));
  const std::size_t planned = policies.size() *
                              ev::parseIndexList(field(fields, "objects")).size() *
                              static_cast<std::size_t>(std::stoi(field(fields, "grasps"))) *
                              depth_levels.size() * cloud_levels.size();

  const auto summaries = ev::summarizePolicies(records, policies, budget);
  std::vector<ev::PairedTest> tests;
  const bool has_reference =
      std::find(policies.begin(), policies.end(), reference) != policies.end();
  if (!reference_in.empty() || has_reference) {
    tests = ev::pairedTests(records, policies, reference, budget);
  }

  std::filesystem::create_directories(out);
  CampaignReportFiles files;
  files.markdown = out / "report.md";

  figures::BoxPlotFigure box;
  box.title = "Exploration steps per policy (" + field(fields, "sim") + ", " +
              field(fields, "protocol") + " protocol; failures count " + std::to_string(budget) +
              ")";
  box.group_label = "policy";
  box.value_label = "exploration steps";
  for (const std::string& policy : policies) {
    figures::BoxGroup group{policy, {}};
    for (const ev::MissionRecord& r : records) {
      if (r.policy == policy) group.values.push_back(ev::stepsFailuresAsBudget(r, budget));
    }
    if (!group.values.empty()) box.groups.push_back(group);
  }
  files.figures.push_back(out / "steps_per_policy.png");
  figures::writeBoxPlot(box, files.figures.back().string());

  std::vector<ev::NoiseCurve> depth_curves;
  std::vector<ev::NoiseCurve> cloud_curves;
  if (depth_levels.size() > 1) {
    depth_curves = ev::successAgainstNoise(records, policies, ev::NoiseKind::kDepth);
    files.figures.push_back(out / "success_vs_depth_noise.png");
    writeNoiseFigure(depth_curves,
                     "Success against tactile depth noise (" + field(fields, "sim") + ")",
                     "depth noise σ (mm)", files.figures.back());
  }
  if (cloud_levels.size() > 1) {
    cloud_curves = ev::successAgainstNoise(records, policies, ev::NoiseKind::kCloud);
    files.figures.push_back(out / "success_vs_cloud_noise.png");
    writeNoiseFigure(cloud_curves,
                     "Success against point-cloud noise (" + field(fields, "sim") + ")",
                     "point-cloud noise σ (mm)", files.figures.back());
  }

  std::map<std::string, int> outcomes;
  std::map<std::string, double> stage_seconds;
  double wall = 0.0;
  for (const ev::MissionRecord& r : records) {
    ++outcomes[r.outcome];
    wall += r.wall_seconds;
    for (const auto& [stage, seconds] : r.stage_wall_seconds)
      stage_seconds[stage] += seconds;
  }

  std::ofstream md(files.markdown);
  if (!md) throw std::runtime_error("cannot write " + files.markdown.string());
  md << "# Campaign report\n\n"
     << "From `" << store.path().string() << "`: " << records.size() << " of " << planned
     << " missions recorded" << (records.size() < planned ? " (incomplete)" : "") << "; "
     << "outcomes:";
  for (const auto& [outcome, n] : outcomes)
    md << " " << outcome << " " << n;
  md << ". Mission wall time: " << fixed(wall, 0) << " s in all, "
     << fixed(wall / static_cast<double>(records.size()), 2) << " s per mission (one worker's "
     << "time; the campaign ran on as many workers as each run's `jobs`).\n\n"
     << "Success: the tree succeeded and the simulator's true insertion error is below "
     << fixed(std::stod(field(fields, "success_error")) * 1e3, 1)
     << " mm. Steps are exploration steps; a failed mission counts the budget (" << budget
     << ") where the statistic says so. Stopping rule: `" << field(fields, "protocol") << "` ("
     << (field(fields, "protocol") == "paper"
             ? "the paper's: the first step whose best orientation truly fits"
             : "the shipped trees': the belief's fit probability")
     << ").\n\n";

  md << "## Per policy\n\n"
     << "| policy | missions | success | step-1 successes | median steps [quartiles] | mean "
        "steps, successes | mean steps, failures as "
     << budget << " | errors / timeouts | stops the truth disagreed with |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const ev::PolicySummary& s : summaries) {
    md << "| " << s.policy << " | " << s.missions << " | " << percent(s.success_rate) << " | "
       << s.step1_successes << " | " << fixed(s.median_steps, 1) << " ["
       << fixed(s.lower_quartile_steps, 1) << ", " << fixed(s.upper_quartile_steps, 1) << "] | "
       << fixed(s.mean_steps_successes, 2) << " | " << fixed(s.mean_steps_failures_as_budget, 2)
       << " | " << s.errors << " / " << s.timeouts << " | " << s.stops_truth_disagreed << " of "
       << s.stops << " |\n";
  }
  md << "\n![Exploration steps per policy](steps_per_policy.png)\n\n";
  lostInTable(md, records, policies);
  calibrationTable(
      md, ev::fitProbabilityCalibration(records, std::stod(field(fields, "success_error")), 10));

  md << "## Paired t-tests against `" << reference << "`\n\n";
  if (tests.empty()) {
    md << "No policy named `" << reference
       << "` in this campaign; `tactex campaign report --reference NAME` names another.\n\n";
  } else {
    md << "On steps with failures counted as the budget, paired by (object, grasp, noise); "
          "two-sided p from Student's t (Boost.Math) with pairs - 1 degrees of freedom. A "
          "positive difference: the policy needs more steps than "
       << reference << ".\n\n"
       << "| policy | pairs | mean difference (steps) | t | p | the paper |\n"
       << "| --- | --- | --- | --- | --- | --- |\n";
    for (const ev::PairedTest& t : tests) {
      md << "| " << t.policy << " | " << t.pairs << " | " << fixed(t.mean_difference, 3) << " | "
         << fixed(t.t, 2) << " | " << pValue(t.p_two_sided) << " | "
         << (reference == "bo" ? paperSignificance(t.policy) : "-") << " |\n";
    }
    md << "\n";
  }

  if (!depth_curves.empty() || !cloud_curves.empty()) {
    md << "## Success against noise\n\n"
       << "Success rate (missions) per level, over every object, grasp and the other noise.\n\n";
    if (!depth_curves.empty()) {
      noiseTable(md, depth_curves, "depth");
      md << "\n![Success against depth noise](success_vs_depth_noise.png)\n\n";
    }
    if (!cloud_curves.empty()) {
      noiseTable(md, cloud_curves, "cloud");
      md << "\n![Success against point-cloud noise](success_vs_cloud_noise.png)\n\n";
    }
  }

  md << "## Beside the paper's claims\n\n"
     << "The paper (Sec. IV) evaluated 15 objects x 72 initial grasps with a budget of 10 "
        "steps, stopping at the first step whose best orientation truly fits.\n\n"
     << "| method | the paper: mean steps (Fig. 6) | the paper: success | here: mean steps, "
        "failures as budget | here: success |\n"
     << "| --- | --- | --- | --- | --- |\n";
  for (const ev::PolicySummary& s : summaries) {
    const PaperMethod* method = paperMethod(s.policy);
    md << "| " << (method ? method->method : s.policy.c_str()) << " (`" << s.policy << "`) | "
       << (method ? method->mean_steps : "-") << " | " << (method ? "> 98 %" : "-") << " | "
       << fixed(s.mean_steps_failures_as_budget, 2) << " | " << percent(s.success_rate) << " |\n";
  }
  md << "\n- Paired t-tests (Sec. IV-A): BO needs fewer steps than exploit-only (p < 0.01), "
        "explore-only (p < 0.01) and random (p < 0.001); here, see the t-tests above.\n"
     << "- Noise (Fig. 7, 5 objects x 72 grasps): success falls with point-cloud and depth-map "
        "noise for every method, BO ahead at low to medium noise and above 80 % below 4 mm of "
        "depth noise, like exploit-only at high noise.\n"
     << "- The mean steps of the paper are the authors' preliminary runs as DESIGN.md records "
        "them; the paper's Fig. 6 shows their quartiles over the 15 objects, here the box plot "
        "is over missions.\n\n";

  md << "## Where the time goes\n\n"
     << "Wall seconds per mission by stage, over all missions (a stage's time is that of its "
        "nodes' ticks; the rest of a mission is building the world and reading the truth).\n\n"
     << "| stage | seconds per mission | share of the mission's wall time |\n| --- | --- | --- |\n";
  for (const auto& [stage, seconds] : stage_seconds) {
    md << "| " << stage << " | " << fixed(seconds / static_cast<double>(records.size()), 3) << " | "
       << percent(seconds / wall) << " |\n";
  }
  md << "\n";

  md << "## Configuration\n\n| field | value |\n| --- | --- |\n";
  for (const auto& [key, value] : fields)
    md << "| " << key << " | `" << value << "` |\n";
  md << "\nRuns into this database (started, shard, jobs, host):\n\n";
  for (const auto& run : store.runs()) {
    md << "- " << run[0] << ", shard " << run[1] << ", " << run[2] << " jobs, " << run[3] << "\n";
  }
  return files;
}

}  // namespace tactex::cli
