#include "silhouette_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../vector_clones.hpp"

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
// Bit l set where a[l] < b[l].
TACTEX_LANES_INLINE unsigned lessMask(Lanes a, Lanes b) {
  const auto less = a < b;
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l)
    bits |= static_cast<unsigned>(less[l] & 1) << l;
  return bits;
}

// Offsets of buckets holding count[k] entries plus one spare each.
std::vector<int> bucketStarts(const std::vector<int>& count) {
  std::vector<int> start(count.size() + 1, 0);
  for (std::size_t k = 0; k < count.size(); ++k)
    start[k + 1] = start[k] + count[k] + 1;
  return start;
}

}  // namespace

TiltProjection projectTilt(const Eigen::Matrix3d& tilt, const Eigen::Matrix3Xd& directions,
                           const OutlineGeometry& geometry) {
  const int bins = geometry.bins;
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
  // An edge in one bin, touching the axis or on a line through the centre only has its
  // endpoints' two angles: no crossings.
  const std::size_t edges = geometry.edge_a.size();
  for (auto* v : {&out.span_a, &out.span_b, &out.span_first, &out.span_count, &out.span_range_first,
                  &out.span_range_last})
    v->reserve(edges);
  out.span_inv_area.reserve(edges);
  for (std::size_t e = 0; e < edges; ++e) {
    const int a = geometry.edge_a[e];
    const int b = geometry.edge_b[e];
    const int ka = out.bin[a];
    const int kb = out.bin[b];
    if (ka == kb || ka < 0 || kb < 0) continue;
    const float area = out.ux[a] * out.uy[b] - out.uy[a] * out.ux[b];
    if (std::abs(area) * out.inv_rho[a] * out.inv_rho[b] <= 1e-6F) continue;
    int crossings = area > 0.0F ? kb - ka : ka - kb;
    if (crossings < 0) crossings += bins;
    const int first = area > 0.0F ? ka : kb;
    out.span_a.push_back(a);
    out.span_b.push_back(b);
    out.span_first.push_back(first);
    out.span_count.push_back(crossings);
    out.span_inv_area.push_back(1.0F / area);
    // Two overlapping power-of-two windows cover the swept bins.
    const int swept = std::min(crossings + 1, bins);
    const int level = 31 - __builtin_clz(static_cast<unsigned>(swept));
    int last = first + swept - (1 << level);
    if (last >= bins) last -= bins;
    out.span_range_first.push_back(level * bins + first);
    out.span_range_last.push_back(level * bins + last);
  }
  std::vector<int> per_bin(static_cast<std::size_t>(bins), 0);
  for (const int k : out.bin) {
    if (k >= 0) ++per_bin[k];
  }
  out.vertex_start = bucketStarts(per_bin);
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
  g.boundary_cos.resize(2 * static_cast<std::size_t>(bins));
  g.boundary_sin.resize(2 * static_cast<std::size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    const double angle = (k + 0.5) * kTwoPi / bins;
    g.boundary_cos[k] = g.boundary_cos[k + bins] = static_cast<float>(std::cos(angle));
    g.boundary_sin[k] = g.boundary_sin[k + bins] = static_cast<float>(std::sin(angle));
  }
  return g;
}

void OutlineTerms::reset(const TiltProjection& tilt) {
  const std::size_t bins = tilt.vertex_start.size() - 1;
  vertex_start = tilt.vertex_start.data();
  vertex_end.assign(tilt.vertex_start.begin(), tilt.vertex_start.end() - 1);
  const std::size_t vertices = static_cast<std::size_t>(tilt.vertex_start[bins]);
  if (vertex.size() < vertices) {
    vertex.resize(vertices);
    vertex_weight.resize(vertices);
  }
  spans.resize(tilt.span_a.size());
  span_count = 0;
}

std::size_t OutlineTerms::size(const TiltProjection& tilt) const {
  std::size_t count = 0;
  for (std::size_t k = 0; k < vertex_end.size(); ++k)
    count += static_cast<std::size_t>(vertex_end[k] - vertex_start[k]);
  for (int i = 0; i < span_count; ++i)
    count += static_cast<std::size_t>(tilt.span_count[spans[i]]);
  return count;
}

namespace {

// A product the compiler cannot fuse into a multiply-add: the crossing weights round the same
// in every clone (the vector clones could contract them into FMAs, the default one cannot).
TACTEX_LANES_INLINE float unfused(float product) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  asm("" : "+x"(product));
#endif
  return product;
}

// The weights of a crossing of boundary direction (ex, ey) by the edge from u_a to u_b (one
// expression for collecting and evaluating, so both see the same rounding).
TACTEX_LANES_INLINE float crossingAlpha(float ex, float ey, float bx, float by, float inv_area) {
  return (unfused(ex * by) - unfused(ey * bx)) * inv_area;
}
TACTEX_LANES_INLINE float crossingBeta(float ex, float ey, float ax, float ay, float inv_area) {
  return -(unfused(ex * ay) - unfused(ey * ax)) * inv_area;
}

// Walks the bin boundaries span p crosses: calls visit(bin, next, alpha, beta) with the
// weights of 1 / rho = alpha / r_a + beta / r_b at each crossing.
template <typename Visit>
void forEachCrossing(const OutlineGeometry& geometry, const TiltProjection& tilt, int p,
                     Visit visit) {
  const int bins = geometry.bins;
  const int a = tilt.span_a[p];
  const int b = tilt.span_b[p];
  const float ax = tilt.ux[a], ay = tilt.uy[a], bx = tilt.ux[b], by = tilt.uy[b];
  const float inv_area = tilt.span_inv_area[p];
  int bin = tilt.span_first[p];
  for (int c = tilt.span_count[p]; c > 0; --c) {
    const float ex = geometry.boundary_cos[bin];
    const float ey = geometry.boundary_sin[bin];
    const int next = bin + 1 == bins ? 0 : bin + 1;
    visit(bin, next, crossingAlpha(ex, ey, bx, by, inv_area),
          crossingBeta(ex, ey, ax, ay, inv_area));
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
    for (int k = 0; k < bins; ++k) {
      const int other = k + half < bins ? k + half : k + half - bins;
      current[k] = std::min(previous[k], previous[other]);
    }
  }
}

// The largest inverse radius alpha / r_a + beta / r_b of a crossing over the samples, from the
// per-direction bounds of 1 / r (either weight may be slightly negative from rounding).
float largestInverse(float alpha, float beta, const RadiusBounds& r, int a, int b) {
  return alpha * (alpha >= 0.0F ? r.inv_max[a] : r.inv_min[a]) +
         beta * (beta >= 0.0F ? r.inv_max[b] : r.inv_min[b]);
}

// Writes the indices p with keep[p] to list; returns how many.
int compact(const unsigned char* keep, int count, int* list) {
  int listed = 0;
  for (int p = 0; p < count; ++p) {
    list[listed] = p;
    listed += keep[p];
  }
  return listed;
}

}  // namespace

void RadiusBounds::set(const Eigen::MatrixXd& radius) {
  const Eigen::Index n = radius.rows();
  r_min.resize(n);
  r_max.resize(n);
  inv_min.resize(n);
  inv_max.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    r_min[i] = static_cast<float>(radius.row(i).minCoeff());
    r_max[i] = static_cast<float>(radius.row(i).maxCoeff());
    inv_min[i] = 1.0F / r_max[i];
    inv_max[i] = 1.0F / r_min[i];
  }
}

// Lower bounds are kept as inverse radii while collecting (no division per crossing; a larger
// inverse is a smaller radius). Which edges pass a test is irregular, so the tests write
// compact lists without branching on the outcome.
void collectTerms(const OutlineGeometry& geometry, const TiltProjection& tilt,
                  const RadiusBounds& r, PruneScratch& scratch, OutlineTerms& terms) {
  const int bins = geometry.bins;
  const int n = static_cast<int>(tilt.bin.size());
  std::vector<float>& inv_lower = scratch.inv_lower;
  inv_lower.assign(bins, kInfinity);
  scratch.reach_low.resize(n);
  scratch.reach_high.resize(n);
  float widest = 0.0F;
  for (int i = 0; i < n; ++i) {
    scratch.reach_low[i] = r.r_min[i] * tilt.rho[i];
    scratch.reach_high[i] = r.r_max[i] * tilt.rho[i];
    if (tilt.bin[i] < 0) continue;
    inv_lower[tilt.bin[i]] = std::min(inv_lower[tilt.bin[i]], tilt.inv_rho[i] * r.inv_max[i]);
    widest = std::max(widest, scratch.reach_low[i]);
  }
  // Bins without a vertex get their lower bound from the crossings of edges near the rim.
  const int spans = static_cast<int>(tilt.span_a.size());
  const int* span_a = tilt.span_a.data();
  const int* span_b = tilt.span_b.data();
  const float* reach_low = scratch.reach_low.data();
  const float* reach_high = scratch.reach_high.data();
  scratch.edge_list.resize(spans);
  scratch.span_keep.resize(spans);
  unsigned char* keep = scratch.span_keep.data();
  const float rim = 0.6F * widest;
  for (int p = 0; p < spans; ++p)
    keep[p] = std::min(reach_low[span_a[p]], reach_low[span_b[p]]) >= rim;
  int listed = compact(keep, spans, scratch.edge_list.data());
  for (int i = 0; i < listed; ++i) {
    const int p = scratch.edge_list[i];
    const int a = span_a[p];
    const int b = span_b[p];
    forEachCrossing(geometry, tilt, p, [&](int bin, int next, float alpha, float beta) {
      const float inv = largestInverse(alpha, beta, r, a, b);
      const float bound = inv > 0.0F ? inv : kInfinity;
      inv_lower[bin] = std::min(inv_lower[bin], bound);
      inv_lower[next] = std::min(inv_lower[next], bound);
    });
  }
  // The bounds are loosened by far more than float rounding, so that the term a bound came
  // from (equal to it in exact arithmetic, e.g. with one sample r_min = r_max) always passes.
  scratch.lower.resize(bins);
  for (int k = 0; k < bins; ++k) {
    inv_lower[k] *= 1.0F + 1e-5F;
    scratch.lower[k] = inv_lower[k] == kInfinity ? 0.0F : 1.0F / inv_lower[k];
  }
  buildRangeMinimum(scratch, bins);

  terms.reset(tilt);
  for (int i = 0; i < n; ++i) {
    const int k = tilt.bin[i];
    if (k < 0) continue;
    terms.addVertexIf(scratch.reach_high[i] >= scratch.lower[k], k, i, tilt.inv_rho[i]);
  }
  // Along a segment the radius never exceeds the farther endpoint's: a span whose endpoints
  // stay below the lower bound of every bin it sweeps is never outermost.
  const float* table = scratch.range_minimum.data();
  const int* range_first = tilt.span_range_first.data();
  const int* range_last = tilt.span_range_last.data();
  for (int p = 0; p < spans; ++p) {
    keep[p] = std::max(reach_high[span_a[p]], reach_high[span_b[p]]) >=
              std::min(table[range_first[p]], table[range_last[p]]);
  }
  terms.span_count = compact(keep, spans, terms.spans.data());
}

namespace {

// V vectors of kLanes samples side by side: rows of V * kLanes floats.
template <int V>
struct Wide {
  Lanes v[V];
};

template <int V>
TACTEX_LANES_INLINE Wide<V> loadWide(const float* p) {
  Wide<V> w;
  for (int q = 0; q < V; ++q)
    w.v[q] = load(p + q * kLanes);
  return w;
}

template <int V>
TACTEX_LANES_INLINE void storeWide(float* p, const Wide<V>& w) {
  for (int q = 0; q < V; ++q)
    store(p + q * kLanes, w.v[q]);
}

template <int V>
TACTEX_LANES_INLINE Wide<V> splatWide(float x) {
  Wide<V> w;
  for (int q = 0; q < V; ++q)
    w.v[q] = splat(x);
  return w;
}

// A span's crossings go to consecutive boundaries, each into its accumulator in memory, with
// both endpoints' inverse radii loaded once. Then bin by bin, the vertex minimum is taken in
// registers and combined with the bin's two boundaries.
template <int V>
TACTEX_LANES_INLINE void evaluateWide(const OutlineGeometry& geometry, const TiltProjection& tilt,
                                      const OutlineTerms& terms, const float* inv_radius,
                                      float* inv_contour, float* contour) {
  constexpr std::size_t kRow = static_cast<std::size_t>(V) * kLanes;
  const int bins = geometry.bins;
  float* boundary_min = inv_contour;
  for (int k = 0; k < bins; ++k)
    storeWide(boundary_min + k * kRow, splatWide<V>(kInfinity));
  const float* cosines = geometry.boundary_cos.data();
  const float* sines = geometry.boundary_sin.data();
  for (int i = 0; i < terms.span_count; ++i) {
    const int p = terms.spans[i];
    const int a = tilt.span_a[p];
    const int b = tilt.span_b[p];
    const float ax = tilt.ux[a], ay = tilt.uy[a], bx = tilt.ux[b], by = tilt.uy[b];
    const float inv_area = tilt.span_inv_area[p];
    const Wide<V> inv_a = loadWide<V>(inv_radius + a * kRow);
    const Wide<V> inv_b = loadWide<V>(inv_radius + b * kRow);
    const int first = tilt.span_first[p];
    const int end = first + tilt.span_count[p];
    for (int at = first; at < end; ++at) {
      const float alpha = crossingAlpha(cosines[at], sines[at], bx, by, inv_area);
      const float beta = crossingBeta(cosines[at], sines[at], ax, ay, inv_area);
      float* best = boundary_min + (at < bins ? at : at - bins) * kRow;
      for (int q = 0; q < V; ++q) {
        store(best + q * kLanes,
              lanesMin(load(best + q * kLanes), alpha * inv_a.v[q] + beta * inv_b.v[q]));
      }
    }
  }
  const Lanes infinity = splat(kInfinity);
  const Lanes one = splat(1.0F);
  for (int k = 0; k < bins; ++k) {
    Wide<V> best = splatWide<V>(kInfinity);
    for (int t = terms.vertex_start[k]; t < terms.vertex_end[k]; ++t) {
      const float* inv_r = inv_radius + terms.vertex[t] * kRow;
      const float weight = terms.vertex_weight[t];
      for (int q = 0; q < V; ++q)
        best.v[q] = lanesMin(best.v[q], weight * load(inv_r + q * kLanes));
    }
    const std::size_t below = (k == 0 ? bins - 1 : k - 1) * kRow;
    for (int q = 0; q < V; ++q) {
      const std::size_t at = k * kRow + q * kLanes;
      const Lanes inv = lanesMin(
          best.v[q], lanesMin(load(boundary_min + at), load(boundary_min + below + q * kLanes)));
      // An empty bin (no surface point) has contour 0.
      store(contour + at, inv == infinity ? Lanes{} : one / inv);
    }
  }
}

}  // namespace

TACTEX_VECTOR_CLONES
void evaluateTerms(const OutlineGeometry& geometry, const TiltProjection& tilt,
                   const OutlineTerms& terms, int vectors, const float* inv_radius,
                   float* inv_contour, float* contour) {
  switch (vectors) {
    case 1:
      return evaluateWide<1>(geometry, tilt, terms, inv_radius, inv_contour, contour);
    case 2:
      return evaluateWide<2>(geometry, tilt, terms, inv_radius, inv_contour, contour);
    case 3:
      return evaluateWide<3>(geometry, tilt, terms, inv_radius, inv_contour, contour);
    default:
      return evaluateWide<4>(geometry, tilt, terms, inv_radius, inv_contour, contour);
  }
}

void mirrorOutline(const float* contour, int bins, int vectors, float* mirrored) {
  const std::size_t row = static_cast<std::size_t>(vectors) * kLanes;
  for (int k = 0; k < bins; ++k) {
    const int source = k == 0 ? 0 : bins - k;
    std::copy(contour + source * row, contour + (source + 1) * row, mirrored + k * row);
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
  block_top.resize(axial_count);
  threshold.resize(padded);
  first_block.resize(padded);
}

namespace {

using BlockIndex = int __attribute__((vector_size(kLanes * sizeof(int))));

// score[j] = min(score[j], min over block b's bins of hole(k + j step) - contour(k)).
template <int V>
TACTEX_LANES_INLINE void scoreBlock(const HoleShiftTable& hole, const float* contour, int b, int j,
                                    float* scores) {
  constexpr std::size_t kRow = static_cast<std::size_t>(V) * kLanes;
  float* score = scores + j * kRow;
  Wide<V> best = loadWide<V>(score);
  for (int k = b * hole.step; k < (b + 1) * hole.step; ++k) {
    const float h = hole.radius2[k + j * hole.step];
    for (int q = 0; q < V; ++q)
      best.v[q] = lanesMin(best.v[q], h - load(contour + k * kRow + q * kLanes));
  }
  storeWide(score, best);
}

template <int V>
TACTEX_LANES_INLINE float largest(const Wide<V>& w) {
  Lanes m = w.v[0];
  for (int q = 1; q < V; ++q)
    m = lanesMax(m, w.v[q]);
  float top = m[0];
  for (int l = 1; l < kLanes; ++l)
    top = std::max(top, m[l]);
  return top;
}

// Blocks of `step` bins move as a whole under a shift, and block b turned by j blocks meets
// hole radii no smaller than hmin(b + j), so no sample scores below hmin(b + j) - top(b) there
// (top: the block's largest contour over all lanes). Per shift, the block where that bound is
// lowest is scored first; its worst lane gives a threshold, and then only the (block, shift)
// pairs whose bound is below the threshold are scored bin by bin. The bounds are computed for
// kLanes shifts at once.
template <int V>
TACTEX_LANES_INLINE void compareWide(const HoleShiftTable& hole, const float* contour,
                                     ShiftScratch& scratch, float* scores) {
  constexpr std::size_t kRow = static_cast<std::size_t>(V) * kLanes;
  const int step = hole.step;
  const int blocks = hole.axial_count;
  const int shift_vectors = (blocks + kLanes - 1) / kLanes;
  for (int b = 0; b < blocks; ++b) {
    Wide<V> m = splatWide<V>(0.0F);
    for (int k = b * step; k < (b + 1) * step; ++k) {
      for (int q = 0; q < V; ++q)
        m.v[q] = lanesMax(m.v[q], load(contour + k * kRow + q * kLanes));
    }
    scratch.block_top[b] = largest(m);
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
  for (int j = 0; j < blocks; ++j) {
    storeWide(scores + j * kRow, splatWide<V>(kInfinity));
    scoreBlock<V>(hole, contour, scratch.first_block[j], j, scores);
    scratch.threshold[j] = largest(loadWide<V>(scores + j * kRow));
  }
  for (int j = blocks; j < shift_vectors * kLanes; ++j) {
    scratch.threshold[j] = -kInfinity;  // padding: never scored
    scratch.first_block[j] = -1;
  }
  for (int b = 0; b < blocks; ++b) {
    for (int v = 0; v < shift_vectors; ++v) {
      const Lanes bound = load(hole_min + b + v * kLanes) - scratch.block_top[b];
      unsigned pending = lessMask(bound, load(scratch.threshold.data() + v * kLanes));
      while (pending != 0) {
        const int j = v * kLanes + __builtin_ctz(pending);
        pending &= pending - 1;
        if (b != scratch.first_block[j]) scoreBlock<V>(hole, contour, b, j, scores);
      }
    }
  }
}

}  // namespace

TACTEX_VECTOR_CLONES
void compareShifts(const HoleShiftTable& hole, const float* contour, int vectors,
                   ShiftScratch& scratch, float* scores) {
  switch (vectors) {
    case 1:
      return compareWide<1>(hole, contour, scratch, scores);
    case 2:
      return compareWide<2>(hole, contour, scratch, scores);
    case 3:
      return compareWide<3>(hole, contour, scratch, scores);
    default:
      return compareWide<4>(hole, contour, scratch, scores);
  }
}

}  // namespace tactex::estimation::detail
