// `tactex campaign report`: a campaign database as a Markdown summary with PNG figures (the
// paper's Fig. 6 and 7), the statistics beside the paper's claims.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tactex::cli {

struct CampaignReportFiles {
  std::filesystem::path markdown;
  std::vector<std::filesystem::path> figures;
};

// Reads DIR/campaign.sqlite and writes into `out`: report.md, steps_per_policy.png (box plot
// of exploration steps, failures counted as the budget) and, for each noise with more than one
// level, success_vs_depth_noise.png / success_vs_cloud_noise.png. The paired t-tests are
// against `reference` (a policy of the campaign; empty: "bo"). Throws std::runtime_error for a
// folder without a campaign database or with no recorded mission, std::invalid_argument for
// a reference that is not a policy of the campaign.
CampaignReportFiles writeCampaignReport(const std::filesystem::path& dir,
                                        const std::filesystem::path& out,
                                        const std::string& reference);

}  // namespace tactex::cli
