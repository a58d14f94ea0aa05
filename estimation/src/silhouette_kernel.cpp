#include "silhouette_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

// The lane loops are written for the auto-vectorizer; the clones let one binary use the
// widest vector unit the machine has.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TACTEX_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define TACTEX_VECTOR_CLONES
#endif

namespace tactex::estimation::detail {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

}  // namespace

TiltProjection projectTilt(const Eigen::Matrix3d& tilt, const Eigen::Matrix3Xd& directions,
                           int bins) {
  const Eigen::Index n = directions.cols();
  TiltProjection out;
  out.ux.resize(n);
  out.uy.resize(n);
  out.inv_rho.resize(n);
  out.bin.resize(n);
  out.rho.resize(n);
  const double bin_width = kTwoPi / bins;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = tilt * directions.col(i);
    const double rho = std::hypot(q.x(), q.y());
    out.ux[i] = static_cast<float>(q.x());
    out.uy[i] = static_cast<float>(q.y());
    out.rho[i] = static_cast<float>(rho);
    if (rho < 1e-9) {
      out.inv_rho[i] = 0.0F;
      out.bin[i] = -1;
      continue;
    }
    out.inv_rho[i] = static_cast<float>(1.0 / rho);
    int k = static_cast<int>(std::floor(std::atan2(q.y(), q.x()) / bin_width + 0.5)) % bins;
    out.bin[i] = k < 0 ? k + bins : k;
  }
  return out;
}

OutlineGeometry makeOutlineGeometry(const Eigen::Matrix2Xi& edges, int bins) {
  OutlineGeometry g;
  g.bins = bins;
  g.edge_a.resize(edges.cols());
  g.edge_b.resize(edges.cols());
  for (Eigen::Index e = 0; e < edges.cols(); ++e) {
    g.edge_a[e] = edges(0, e);
    g.edge_b[e] = edges(1, e);
  }
  g.boundary_cos.resize(bins);
  g.boundary_sin.resize(bins);
  for (int k = 0; k < bins; ++k) {
    const double angle = (k + 0.5) * kTwoPi / bins;
    g.boundary_cos[k] = static_cast<float>(std::cos(angle));
    g.boundary_sin[k] = static_cast<float>(std::sin(angle));
  }
  return g;
}

void OutlineTerms::clear() {
  a.clear();
  b.clear();
  low.clear();
  high.clear();
  alpha.clear();
  beta.clear();
}

void OutlineTerms::add(int first, int second, float first_weight, float second_weight, int low_bin,
                       int high_bin) {
  a.push_back(first);
  b.push_back(second);
  alpha.push_back(first_weight);
  beta.push_back(second_weight);
  low.push_back(low_bin);
  high.push_back(high_bin);
}

namespace {

// Walks the bin boundaries edge (a, b) crosses: calls visit(bin, next, alpha, beta) with the
// weights of 1 / rho = alpha / r_a + beta / r_b at each crossing; nothing for an edge that
// stays in one bin or lies on a line through the centre.
template <typename Visit>
void forEachCrossing(const OutlineGeometry& geometry, const TiltProjection& tilt, int a, int b,
                     Visit visit) {
  const int bins = geometry.bins;
  const int ka = tilt.bin[a];
  const int kb = tilt.bin[b];
  if (ka == kb || ka < 0 || kb < 0) return;
  const float ax = tilt.ux[a], ay = tilt.uy[a], bx = tilt.ux[b], by = tilt.uy[b];
  const float area = ax * by - ay * bx;
  // On a line through the centre the edge only has its endpoints' two angles.
  if (std::abs(area) * tilt.inv_rho[a] * tilt.inv_rho[b] <= 1e-6F) return;
  int bin = area > 0.0F ? ka : kb;
  int crossings = (area > 0.0F ? kb - ka : ka - kb) % bins;
  if (crossings < 0) crossings += bins;
  const float inv_area = 1.0F / area;
  for (int c = 0; c < crossings; ++c) {
    const float ex = geometry.boundary_cos[bin];
    const float ey = geometry.boundary_sin[bin];
    const int next = bin + 1 == bins ? 0 : bin + 1;
    visit(bin, next, (ex * by - ey * bx) * inv_area, -(ex * ay - ey * ax) * inv_area);
    bin = next;
  }
}

// Sparse table for the minimum of `lower` over cyclic bin ranges.
void buildRangeMinimum(PruneScratch& s, int bins) {
  int levels = 1;
  while ((1 << levels) <= bins)
    ++levels;
  s.range_minimum.resize(static_cast<std::size_t>(levels) * bins);
  std::copy(s.lower.begin(), s.lower.end(), s.range_minimum.begin());
  for (int l = 1; l < levels; ++l) {
    const float* previous = s.range_minimum.data() + static_cast<std::size_t>(l - 1) * bins;
    float* current = s.range_minimum.data() + static_cast<std::size_t>(l) * bins;
    const int half = 1 << (l - 1);
    for (int k = 0; k < bins; ++k)
      current[k] = std::min(previous[k], previous[(k + half) % bins]);
  }
}

// Minimum of `lower` over the `count` bins starting at `first` (cyclic), count <= bins.
float rangeMinimum(const PruneScratch& s, int bins, int first, int count) {
  int level = 0;
  while ((2 << level) <= count)
    ++level;
  const float* row = s.range_minimum.data() + static_cast<std::size_t>(level) * bins;
  return std::min(row[first], row[(first + count - (1 << level)) % bins]);
}

}  // namespace

void collectTerms(const OutlineGeometry& geometry, const TiltProjection& tilt, const float* r_min,
                  const float* r_max, PruneScratch& scratch, OutlineTerms& terms) {
  const int bins = geometry.bins;
  const int n = static_cast<int>(tilt.bin.size());
  scratch.lower.assign(bins, 0.0F);
  float widest = 0.0F;
  for (int i = 0; i < n; ++i) {
    if (tilt.bin[i] < 0) continue;
    const float reach = r_min[i] * tilt.rho[i];
    scratch.lower[tilt.bin[i]] = std::max(scratch.lower[tilt.bin[i]], reach);
    widest = std::max(widest, reach);
  }
  // Bins without a vertex get their lower bound from the crossings of edges near the rim.
  const int edges = static_cast<int>(geometry.edge_a.size());
  for (int e = 0; e < edges; ++e) {
    const int a = geometry.edge_a[e];
    const int b = geometry.edge_b[e];
    if (std::min(r_min[a] * tilt.rho[a], r_min[b] * tilt.rho[b]) < 0.6F * widest) continue;
    const float inv_a = 1.0F / r_min[a];
    const float inv_b = 1.0F / r_min[b];
    forEachCrossing(geometry, tilt, a, b, [&](int bin, int next, float alpha, float beta) {
      const float reach = 1.0F / (alpha * inv_a + beta * inv_b);
      scratch.lower[bin] = std::max(scratch.lower[bin], reach);
      scratch.lower[next] = std::max(scratch.lower[next], reach);
    });
  }
  buildRangeMinimum(scratch, bins);
  const float lowest = rangeMinimum(scratch, bins, 0, bins);

  terms.clear();
  for (int i = 0; i < n; ++i) {
    const int k = tilt.bin[i];
    if (k >= 0 && r_max[i] * tilt.rho[i] >= scratch.lower[k]) {
      terms.add(i, i, tilt.inv_rho[i], 0.0F, k, -1);
    }
  }
  for (int e = 0; e < edges; ++e) {
    const int a = geometry.edge_a[e];
    const int b = geometry.edge_b[e];
    // Along a segment the radius never exceeds the farther endpoint's.
    const float reach = std::max(r_max[a] * tilt.rho[a], r_max[b] * tilt.rho[b]);
    if (reach < lowest) continue;
    const int ka = tilt.bin[a];
    const int kb = tilt.bin[b];
    if (ka == kb || ka < 0 || kb < 0) continue;
    // The bins swept, in the same direction as forEachCrossing walks them.
    const bool counter_clockwise = tilt.ux[a] * tilt.uy[b] - tilt.uy[a] * tilt.ux[b] > 0.0F;
    const int first = counter_clockwise ? ka : kb;
    int span = (counter_clockwise ? kb - ka : ka - kb) % bins;
    if (span < 0) span += bins;
    span = std::min(span + 1, bins);
    if (reach < rangeMinimum(scratch, bins, first, span)) continue;
    forEachCrossing(geometry, tilt, a, b, [&](int bin, int next, float alpha, float beta) {
      const bool low = reach >= scratch.lower[bin];
      const bool high = reach >= scratch.lower[next];
      if (low || high) terms.add(a, b, alpha, beta, low ? bin : next, low && high ? next : -1);
    });
  }
}

TACTEX_VECTOR_CLONES
void evaluateTerms(const OutlineTerms& terms, int bins, const float* inv_radius, float* inv_contour,
                   float* contour) {
  std::fill(inv_contour, inv_contour + static_cast<std::size_t>(bins) * kLanes, kInfinity);
  const std::size_t count = terms.size();
  for (std::size_t t = 0; t < count; ++t) {
    const float alpha = terms.alpha[t];
    const float beta = terms.beta[t];
    const float* inv_ra = inv_radius + static_cast<std::size_t>(terms.a[t]) * kLanes;
    const float* inv_rb = inv_radius + static_cast<std::size_t>(terms.b[t]) * kLanes;
    float value[kLanes];
    for (int l = 0; l < kLanes; ++l)
      value[l] = alpha * inv_ra[l] + beta * inv_rb[l];
    float* low = inv_contour + static_cast<std::size_t>(terms.low[t]) * kLanes;
    for (int l = 0; l < kLanes; ++l)
      low[l] = std::min(low[l], value[l]);
    if (terms.high[t] < 0) continue;
    float* high = inv_contour + static_cast<std::size_t>(terms.high[t]) * kLanes;
    for (int l = 0; l < kLanes; ++l)
      high[l] = std::min(high[l], value[l]);
  }
  for (int i = 0; i < bins * kLanes; ++i) {
    contour[i] = inv_contour[i] == kInfinity ? 0.0F : 1.0F / inv_contour[i];
  }
}

void mirrorOutline(const float* contour, int bins, float* mirrored) {
  for (int k = 0; k < bins; ++k) {
    const int source = k == 0 ? 0 : bins - k;
    std::copy(contour + static_cast<std::size_t>(source) * kLanes,
              contour + static_cast<std::size_t>(source + 1) * kLanes,
              mirrored + static_cast<std::size_t>(k) * kLanes);
  }
}

HoleShiftTable makeHoleShiftTable(const Eigen::VectorXd& hole_radii, int axial_count) {
  HoleShiftTable t;
  t.bins = static_cast<int>(hole_radii.size());
  t.axial_count = axial_count;
  t.step = t.bins / axial_count;
  t.radius2.resize(2 * static_cast<std::size_t>(t.bins));
  for (int k = 0; k < 2 * t.bins; ++k)
    t.radius2[k] = static_cast<float>(hole_radii[k % t.bins]);
  const int blocks2 = 2 * axial_count;
  t.block_min2.resize(blocks2);
  t.block_max2.resize(blocks2);
  for (int b = 0; b < blocks2; ++b) {
    const auto first = t.radius2.begin() + static_cast<std::ptrdiff_t>(b) * t.step;
    t.block_min2[b] = *std::min_element(first, first + t.step);
    t.block_max2[b] = *std::max_element(first, first + t.step);
  }
  return t;
}

// Blocks of `step` bins move as a whole under a shift, so block bounds prune exactly: block B
// (contour maximum M_B) turned by j blocks meets hole values within [min, max] of block B + j.
// Every score is at most min_B (max - M_B) and block B cannot go below min - M_B, so only
// blocks whose lower bound beats the running minimum are evaluated bin by bin.
TACTEX_VECTOR_CLONES
void compareShifts(const HoleShiftTable& hole, const float* contour, float* block_max,
                   float* scores) {
  const int step = hole.step;
  const int blocks = hole.axial_count;
  for (int b = 0; b < blocks; ++b) {
    float* m = block_max + static_cast<std::size_t>(b) * kLanes;
    std::fill(m, m + kLanes, 0.0F);
    for (int k = b * step; k < (b + 1) * step; ++k) {
      const float* c = contour + static_cast<std::size_t>(k) * kLanes;
      for (int l = 0; l < kLanes; ++l)
        m[l] = std::max(m[l], c[l]);
    }
  }
  for (int j = 0; j < blocks; ++j) {
    float best[kLanes];
    std::fill(best, best + kLanes, kInfinity);
    for (int b = 0; b < blocks; ++b) {
      const float top = hole.block_max2[b + j];
      const float* m = block_max + static_cast<std::size_t>(b) * kLanes;
      for (int l = 0; l < kLanes; ++l)
        best[l] = std::min(best[l], top - m[l]);
    }
    for (int b = 0; b < blocks; ++b) {
      const float bottom = hole.block_min2[b + j];
      const float* m = block_max + static_cast<std::size_t>(b) * kLanes;
      bool needed = false;
      for (int l = 0; l < kLanes; ++l)
        needed |= (bottom - m[l] < best[l]);
      if (!needed) continue;
      for (int k = b * step; k < (b + 1) * step; ++k) {
        const float h = hole.radius2[k + j * step];
        const float* c = contour + static_cast<std::size_t>(k) * kLanes;
        for (int l = 0; l < kLanes; ++l)
          best[l] = std::min(best[l], h - c[l]);
      }
    }
    std::copy(best, best + kLanes, scores + static_cast<std::size_t>(j) * kLanes);
  }
}

}  // namespace tactex::estimation::detail
