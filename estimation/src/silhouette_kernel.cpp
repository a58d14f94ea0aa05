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

#pragma GCC diagnostic ignored "-Wpsabi"

namespace tactex::estimation::detail {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// One value per lane in a single vector (GCC/Clang vector extension): the compiler emits one
// AVX-512 register, two AVX2 registers or four SSE registers, whichever clone runs. Written
// out because the plain lane loops did not vectorize (the accumulators may alias the inputs).
using Lanes = float __attribute__((vector_size(kLanes * sizeof(float))));

// The helpers are always inlined, so passing vectors by value never crosses a call (the ABI
// note GCC gives for 64-byte vectors in the default clone does not apply).
#define TACTEX_LANES_INLINE inline __attribute__((always_inline))

TACTEX_LANES_INLINE Lanes load(const float* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof(v));
  return v;
}
TACTEX_LANES_INLINE void store(float* p, Lanes v) {
  __builtin_memcpy(p, &v, sizeof(v));
}
TACTEX_LANES_INLINE Lanes splat(float x) {
  return Lanes{} + x;
}
TACTEX_LANES_INLINE Lanes lanesMin(Lanes a, Lanes b) {
  return a < b ? a : b;
}
TACTEX_LANES_INLINE Lanes lanesMax(Lanes a, Lanes b) {
  return a > b ? a : b;
}
TACTEX_LANES_INLINE bool anyLess(Lanes a, Lanes b) {
  const auto less = a < b;
  int any = 0;
  for (int l = 0; l < kLanes; ++l)
    any |= less[l];
  return any != 0;
}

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
  pending_group.clear();
  pending_a.clear();
  pending_b.clear();
  pending_alpha.clear();
  pending_beta.clear();
}

void OutlineTerms::add(int group, int first, int second, float first_weight, float second_weight) {
  pending_group.push_back(group);
  pending_a.push_back(first);
  pending_b.push_back(second);
  pending_alpha.push_back(first_weight);
  pending_beta.push_back(second_weight);
}

namespace {

// Counting sort of the pending terms by group into start / the per-term outputs.
template <typename Place>
void groupPending(const std::vector<int>& group, int bins, std::vector<int>& start,
                  std::vector<int>& cursor, Place place) {
  start.assign(static_cast<std::size_t>(bins) + 1, 0);
  for (const int g : group)
    ++start[static_cast<std::size_t>(g) + 1];
  for (int k = 0; k < bins; ++k)
    start[k + 1] += start[k];
  cursor.assign(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < group.size(); ++t)
    place(t, cursor[group[t]]++);
}

}  // namespace

void OutlineTerms::groupVertices(int bins) {
  const std::size_t n = pending_group.size();
  vertex.resize(n);
  vertex_weight.resize(n);
  groupPending(pending_group, bins, vertex_start, cursor, [&](std::size_t t, int at) {
    vertex[at] = pending_a[t];
    vertex_weight[at] = pending_alpha[t];
  });
  clear();
}

void OutlineTerms::groupCrossings(int bins) {
  const std::size_t n = pending_group.size();
  crossing_a.resize(n);
  crossing_b.resize(n);
  alpha.resize(n);
  beta.resize(n);
  groupPending(pending_group, bins, crossing_start, cursor, [&](std::size_t t, int at) {
    crossing_a[at] = pending_a[t];
    crossing_b[at] = pending_b[t];
    alpha[at] = pending_alpha[t];
    beta[at] = pending_beta[t];
  });
  clear();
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
      terms.add(k, i, -1, tilt.inv_rho[i], 0.0F);
    }
  }
  terms.groupVertices(bins);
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
    const float inv_a = 1.0F / r_max[a];
    const float inv_b = 1.0F / r_max[b];
    forEachCrossing(geometry, tilt, a, b, [&](int bin, int next, float alpha, float beta) {
      // With both weights positive the crossing grows with r_a and r_b: its largest radius
      // is the one at r_max (tighter than the endpoint bound).
      const float crossing_reach =
          alpha >= 0.0F && beta >= 0.0F ? 1.0F / (alpha * inv_a + beta * inv_b) : reach;
      if (crossing_reach >= scratch.lower[bin] || crossing_reach >= scratch.lower[next]) {
        terms.add(bin, a, b, alpha, beta);
      }
    });
  }
  terms.groupCrossings(bins);
}

// Each group's minimum stays in a register; a bin then takes the smallest of its vertices'
// and its two boundaries' inverse radii.
TACTEX_VECTOR_CLONES
void evaluateTerms(const OutlineTerms& terms, int bins, const float* inv_radius, float* inv_contour,
                   float* contour) {
  float* vertex_min = inv_contour;
  float* boundary_min = inv_contour + static_cast<std::size_t>(bins) * kLanes;
  for (int k = 0; k < bins; ++k) {
    Lanes best = splat(kInfinity);
    for (int t = terms.vertex_start[k]; t < terms.vertex_start[k + 1]; ++t) {
      const Lanes inv_r = load(inv_radius + static_cast<std::size_t>(terms.vertex[t]) * kLanes);
      best = lanesMin(best, terms.vertex_weight[t] * inv_r);
    }
    store(vertex_min + static_cast<std::size_t>(k) * kLanes, best);
  }
  for (int k = 0; k < bins; ++k) {
    Lanes best = splat(kInfinity);
    for (int t = terms.crossing_start[k]; t < terms.crossing_start[k + 1]; ++t) {
      const Lanes inv_a = load(inv_radius + static_cast<std::size_t>(terms.crossing_a[t]) * kLanes);
      const Lanes inv_b = load(inv_radius + static_cast<std::size_t>(terms.crossing_b[t]) * kLanes);
      best = lanesMin(best, terms.alpha[t] * inv_a + terms.beta[t] * inv_b);
    }
    store(boundary_min + static_cast<std::size_t>(k) * kLanes, best);
  }
  const Lanes infinity = splat(kInfinity);
  const Lanes one = splat(1.0F);
  for (int k = 0; k < bins; ++k) {
    const int below = k == 0 ? bins - 1 : k - 1;
    const Lanes inv =
        lanesMin(load(vertex_min + static_cast<std::size_t>(k) * kLanes),
                 lanesMin(load(boundary_min + static_cast<std::size_t>(k) * kLanes),
                          load(boundary_min + static_cast<std::size_t>(below) * kLanes)));
    // An empty bin (no surface point) has contour 0.
    store(contour + static_cast<std::size_t>(k) * kLanes, inv == infinity ? Lanes{} : one / inv);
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
  t.block_min2.resize(2 * static_cast<std::size_t>(axial_count) + kLanes);
  for (std::size_t b = 0; b < t.block_min2.size(); ++b) {
    const auto first = t.radius2.begin() + static_cast<std::ptrdiff_t>(b % axial_count) * t.step;
    t.block_min2[b] = *std::min_element(first, first + t.step);
  }
  return t;
}

void ShiftScratch::resize(int axial_count) {
  const std::size_t padded = (static_cast<std::size_t>(axial_count) + kLanes - 1) / kLanes * kLanes;
  block_max.resize(static_cast<std::size_t>(axial_count) * kLanes);
  block_top.resize(axial_count);
  threshold.resize(padded);
  first_block.resize(padded);
}

namespace {

using BlockIndex = int __attribute__((vector_size(kLanes * sizeof(int))));

// score[j] = min(score[j], min over block b's bins of hole(k + j step) - contour(k)).
TACTEX_LANES_INLINE void scoreBlock(const HoleShiftTable& hole, const float* contour, int b, int j,
                                    float* scores) {
  float* score = scores + static_cast<std::size_t>(j) * kLanes;
  Lanes best = load(score);
  for (int k = b * hole.step; k < (b + 1) * hole.step; ++k) {
    best = lanesMin(best, hole.radius2[k + j * hole.step] -
                              load(contour + static_cast<std::size_t>(k) * kLanes));
  }
  store(score, best);
}

}  // namespace

// Blocks of `step` bins move as a whole under a shift, and block b turned by j blocks meets
// hole radii no smaller than hmin(b + j), so no sample scores below hmin(b + j) - top(b) there
// (top: the block's largest contour over all lanes). Per shift, the block where that bound is
// lowest is scored first; its worst lane gives a threshold, and then only the (block, shift)
// pairs whose bound is below the threshold are scored bin by bin. The bounds are computed for
// 16 shifts at once.
TACTEX_VECTOR_CLONES
void compareShifts(const HoleShiftTable& hole, const float* contour, ShiftScratch& scratch,
                   float* scores) {
  const int step = hole.step;
  const int blocks = hole.axial_count;
  const int shift_vectors = (blocks + kLanes - 1) / kLanes;
  for (int b = 0; b < blocks; ++b) {
    Lanes m = Lanes{};
    for (int k = b * step; k < (b + 1) * step; ++k)
      m = lanesMax(m, load(contour + static_cast<std::size_t>(k) * kLanes));
    store(scratch.block_max.data() + static_cast<std::size_t>(b) * kLanes, m);
    float top = m[0];
    for (int l = 1; l < kLanes; ++l)
      top = std::max(top, m[l]);
    scratch.block_top[b] = top;
  }
  const float* hole_min = hole.block_min2.data();
  for (int v = 0; v < shift_vectors; ++v) {
    Lanes lowest = splat(kInfinity);
    BlockIndex first = BlockIndex{};
    for (int b = 0; b < blocks; ++b) {
      const Lanes bound = load(hole_min + b + v * kLanes) - scratch.block_top[b];
      const auto lower = bound < lowest;
      lowest = lower ? bound : lowest;
      first = lower ? (BlockIndex{} + b) : first;
    }
    __builtin_memcpy(scratch.first_block.data() + v * kLanes, &first, sizeof(first));
  }
  const Lanes infinity = splat(kInfinity);
  for (int j = 0; j < blocks; ++j) {
    store(scores + static_cast<std::size_t>(j) * kLanes, infinity);
    scoreBlock(hole, contour, scratch.first_block[j], j, scores);
    const Lanes best = load(scores + static_cast<std::size_t>(j) * kLanes);
    float worst = best[0];
    for (int l = 1; l < kLanes; ++l)
      worst = std::max(worst, best[l]);
    scratch.threshold[j] = worst;
  }
  for (int j = blocks; j < shift_vectors * kLanes; ++j) {
    scratch.threshold[j] = -kInfinity;  // padding: never scored
    scratch.first_block[j] = -1;
  }
  for (int b = 0; b < blocks; ++b) {
    for (int v = 0; v < shift_vectors; ++v) {
      const Lanes bound = load(hole_min + b + v * kLanes) - scratch.block_top[b];
      if (!anyLess(bound, load(scratch.threshold.data() + v * kLanes))) continue;
      for (int j = v * kLanes; j < std::min(blocks, (v + 1) * kLanes); ++j) {
        if (hole_min[b + j] - scratch.block_top[b] < scratch.threshold[j] &&
            b != scratch.first_block[j]) {
          scoreBlock(hole, contour, b, j, scores);
        }
      }
    }
  }
}

}  // namespace tactex::estimation::detail
