// Candidate search by patch footprints: cheap (a few numbers per keyframe), so every pair can
// be compared; the expensive check (ICP against the earlier keyframes) runs only on the winners.
#include "tactex/estimation/reconstruction/loop_closure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tactex::estimation {
namespace {

// Closest centre distance over the four roller pairings with compatible normals.
double footprintDistance(const KeyframeFootprint& a, const KeyframeFootprint& b,
                         double min_normal_cosine) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      if (!a.touching[i] || !b.touching[j]) continue;
      if (a.normal[i].dot(b.normal[j]) < min_normal_cosine) continue;
      best = std::min(best, (a.centre[i] - b.centre[j]).norm());
    }
  }
  return best;
}

// RMS contact displacement over the sides touching in both keyframes; infinite without one.
double fullTurnDistance(const ContactSignature& later, const ContactSignature& earlier) {
  double sum = 0.0;
  int sides = 0;
  for (int s = 0; s < 2; ++s) {
    if (!later.touching[s] || !earlier.touching[s]) continue;
    sum += (later.contact[s] - earlier.contact[s]).squaredNorm();
    ++sides;
  }
  return sides > 0 ? std::sqrt(sum / sides) : std::numeric_limits<double>::infinity();
}

double span(const std::vector<ContactSignature>& signatures, const LoopCandidate& candidate) {
  return signatures[candidate.later].turned - signatures[candidate.earlier].turned;
}

// The matches whose odometric span lies within `max_deviation` (a share) of their median span.
std::vector<LoopCandidate> withConsistentSpans(const std::vector<ContactSignature>& signatures,
                                               std::vector<LoopCandidate> candidates,
                                               double max_deviation) {
  if (max_deviation <= 0.0 || candidates.size() < 3) return candidates;
  std::vector<double> spans;
  spans.reserve(candidates.size());
  for (const LoopCandidate& candidate : candidates)
    spans.push_back(span(signatures, candidate));
  const auto middle = spans.begin() + static_cast<std::ptrdiff_t>(spans.size() / 2);
  std::nth_element(spans.begin(), middle, spans.end());
  const double median = *middle;
  const auto inconsistent = [&](const LoopCandidate& candidate) {
    return std::abs(span(signatures, candidate) - median) > max_deviation * median;
  };
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(), inconsistent),
                   candidates.end());
  return candidates;
}

}  // namespace

bool matchFullTurn(const std::vector<ContactSignature>& signatures, int first, int later,
                   const RevolutionClosureOptions& options, LoopCandidate& match) {
  const int count = static_cast<int>(signatures.size());
  if (first < 0 || later >= count || later <= first) return false;
  const double shortest = 2.0 * M_PI;
  const double longest = shortest / std::max(options.min_transmission, 1e-3);
  const double turned = signatures[later].turned;
  if (turned - signatures[first].turned < shortest) return false;
  const auto in_window = [&](int earlier) {
    for (int s = 0; s < 2; ++s) {
      if (std::abs(signatures[earlier].pitch[s] - signatures[later].pitch[s]) >
          options.max_pitch_change) {
        return false;
      }
    }
    const double apart = turned - signatures[earlier].turned;
    return apart >= shortest && apart <= longest;
  };
  const auto distance = [&](int earlier) {
    return fullTurnDistance(signatures[later], signatures[earlier]);
  };
  LoopCandidate best;
  best.later = later;
  best.distance = std::numeric_limits<double>::infinity();
  for (int earlier = first; earlier < later; ++earlier) {
    if (!in_window(earlier)) continue;
    const double d = distance(earlier);
    if (d < best.distance) {
      best.distance = d;
      best.earlier = earlier;
    }
  }
  if (!(best.distance <= options.max_distance)) return false;
  // Unique: some keyframe of the window away from the best must be compared, and all of them
  // must be clearly worse (a shape round about the roll axis matches everywhere).
  int compared = 0;
  for (int earlier = first; earlier < later; ++earlier) {
    if (!in_window(earlier)) continue;
    if (std::abs(signatures[earlier].turned - signatures[best.earlier].turned) <
        options.exclusion) {
      continue;
    }
    if (distance(earlier) <= options.min_contrast * best.distance) return false;
    ++compared;
  }
  if (compared == 0) return false;
  match = best;
  return true;
}

std::vector<LoopCandidate> findRevolutionCandidates(const std::vector<ContactSignature>& signatures,
                                                    int first,
                                                    const RevolutionClosureOptions& options) {
  std::vector<LoopCandidate> candidates;
  const int count = static_cast<int>(signatures.size());
  if (first < 0 || first >= count) return candidates;
  const int stride = std::max(1, options.stride);
  int eligible = 0;
  for (int later = first; later < count; ++later) {
    if (signatures[later].turned - signatures[first].turned < 2.0 * M_PI) continue;
    if (eligible++ % stride != 0) continue;
    LoopCandidate match;
    if (matchFullTurn(signatures, first, later, options, match)) candidates.push_back(match);
  }
  const bool cross_checked =
      static_cast<int>(candidates.size()) >= std::max(options.min_matches_unconfirmed, 1);
  for (LoopCandidate& candidate : candidates)
    candidate.cross_checked = cross_checked;
  return withConsistentSpans(signatures, std::move(candidates), options.max_span_deviation);
}

std::vector<LoopCandidate> findLoopCandidates(const std::vector<KeyframeFootprint>& footprints,
                                              const LoopClosureOptions& options, int first_later) {
  std::vector<LoopCandidate> candidates;
  const int count = static_cast<int>(footprints.size());
  const int stride = std::max(1, options.stride);
  int eligible = 0;
  for (int later = std::max(0, first_later); later < count; ++later) {
    const double turned = footprints[later].turned;
    if (footprints[0].turned > turned - options.min_turn) continue;  // nothing far enough back
    if (eligible++ % stride != 0) continue;
    LoopCandidate best;
    best.later = later;
    best.distance = std::numeric_limits<double>::infinity();
    for (int earlier = 0; earlier < later; ++earlier) {
      if (turned - footprints[earlier].turned < options.min_turn) continue;
      const double distance =
          footprintDistance(footprints[later], footprints[earlier], options.min_normal_cosine);
      if (distance < best.distance) {
        best.distance = distance;
        best.earlier = earlier;
      }
    }
    if (best.distance <= options.max_centre_distance) candidates.push_back(best);
  }
  return candidates;
}

}  // namespace tactex::estimation
