// The hot loops of the fit scorer, over blocks of kLanes samples at once (private header).
//
// For a fixed tilt, where a grid direction projects does not depend on the sample: sample s
// only scales vertex i along its ray by r_i. So a vertex lands in a fixed bin at radius
// r_i |u_i|, and an edge (a, b) crosses the same bin boundaries in every sample, at a radius
// rho with 1 / rho = alpha / r_a + beta / r_b, where alpha and beta depend on the geometry
// only (cross products of the boundary direction e with the projected directions u_a, u_b):
//   alpha = (e x u_b) / (u_a x u_b),   beta = -(e x u_a) / (u_a x u_b).
// The outline is then a minimum of linear forms in the inverse radii, evaluated for many
// samples with the same instructions.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tactex::estimation::detail {

constexpr int kLanes = 16;

// Geometry shared by every tilt: the grid's edges and the bin boundary directions.
struct OutlineGeometry {
  int bins = 0;
  std::vector<int> edge_a, edge_b;
  std::vector<float> boundary_cos, boundary_sin;  // at (k + 1/2) * 2 pi / bins
};

OutlineGeometry makeOutlineGeometry(const Eigen::Matrix2Xi& edges, int bins);

// Where the grid projects in one tilt; none of it depends on the samples.
struct TiltProjection {
  std::vector<float> ux, uy;   // x, y of tilt * d_i
  std::vector<float> inv_rho;  // 1 / |(ux, uy)|; 0 for directions on the axis
  std::vector<float> rho;      // |(ux, uy)|
  std::vector<int> bin;        // polar-angle bin of each direction (-1 on the axis)
  // The edges that cross bin boundaries: edge index, first boundary crossed (walking
  // counter-clockwise), how many, and 1 / (u_a x u_b).
  std::vector<int> span_edge, span_first, span_count;
  std::vector<float> span_inv_area;
};

TiltProjection projectTilt(const Eigen::Matrix3d& tilt, const Eigen::Matrix3Xd& directions,
                           const OutlineGeometry& geometry);

// The outline as linear forms in the inverse radii, grouped so that each group reduces into
// one accumulator: vertex terms by bin (1 / rho = weight / r[vertex]) and edge crossings by
// bin boundary (boundary k lies between bins k and k + 1, 1 / rho = alpha / r[a] + beta / r[b]).
// A crossing point belongs to both bins it separates (bins are closed).
struct OutlineTerms {
  std::vector<int> vertex_start;  // bins + 1 offsets into vertex, vertex_weight
  std::vector<int> vertex;
  std::vector<float> vertex_weight;
  std::vector<int> crossing_start;  // bins + 1 offsets into crossing_a, crossing_b, alpha, beta
  std::vector<int> crossing_a, crossing_b;
  std::vector<float> alpha, beta;
  // Ungrouped terms while collecting (the first `pending` entries): group index, then the term.
  int pending = 0;
  std::vector<int> pending_group, pending_a, pending_b;
  std::vector<float> pending_alpha, pending_beta;
  std::vector<int> cursor;  // grouping scratch

  void clear();
  void reserve(int extra);  // room for `extra` more pending terms
  // Writes the term after the pending ones and keeps it only if `keep` (no branch on it).
  void addIf(bool keep, int group, int a, int b, float alpha, float beta) {
    pending_group[pending] = group;
    pending_a[pending] = a;
    pending_b[pending] = b;
    pending_alpha[pending] = alpha;
    pending_beta[pending] = beta;
    pending += keep ? 1 : 0;
  }
  // Sorts the pending terms into groups: vertex terms (b < 0) or crossings.
  void groupVertices(int bins);
  void groupCrossings(int bins);
  [[nodiscard]] std::size_t size() const { return vertex.size() + crossing_a.size(); }
};

// Per-direction bounds of the radius over all samples of a pass, and of its inverse.
struct RadiusBounds {
  std::vector<float> r_min, r_max;
  std::vector<float> inv_min, inv_max;      // 1 / r_max and 1 / r_min
  void set(const Eigen::MatrixXd& radius);  // radius(direction, sample)
};

// Scratch for pruning, reused across tilts.
struct PruneScratch {
  std::vector<float> inv_lower;              // per bin: 1 / (a radius every sample reaches)
  std::vector<float> lower;                  // the same as a radius (0: none known)
  std::vector<float> range_minimum;          // sparse table over `lower`, log2(bins) + 1 levels
  std::vector<float> reach_low, reach_high;  // per direction: r_min |u|, r_max |u|
  std::vector<int> edge_list;                // spans passing a test
};

// Collects the terms that can be the outermost in their bin for some radius within
// [r_min_i, r_max_i] per direction: a term whose largest possible radius stays below a radius
// every sample reaches in that bin (radius grows with r_a and r_b) is never the maximum.
void collectTerms(const OutlineGeometry& geometry, const TiltProjection& tilt,
                  const RadiusBounds& bounds, PruneScratch& scratch, OutlineTerms& terms);

// contour[k * kLanes + l] = outline radius in bin k for lane l. inv_radius holds
// [direction][lane]; inv_contour is scratch of 2 * bins * kLanes floats.
void evaluateTerms(const OutlineTerms& terms, int bins, const float* inv_radius, float* inv_contour,
                   float* contour);

// The outline of the upside-down twin: bin k takes bin -k.
void mirrorOutline(const float* contour, int bins, float* mirrored);

// Hole data for shift comparisons, over two turns (and a vector's width) so a shift never wraps.
struct HoleShiftTable {
  int bins = 0;
  int step = 0;  // bins per axial rotation
  int axial_count = 0;
  std::vector<float> radius2;     // 2 * bins
  std::vector<float> block_min2;  // per block of `step` bins, 2 * axial_count + kLanes
};

HoleShiftTable makeHoleShiftTable(const Eigen::VectorXd& hole_radii, int axial_count);

// Scratch for compareShifts, sized by resize() once per scorer.
struct ShiftScratch {
  std::vector<float> block_max;  // [block][lane]: the contour's maximum in each block
  std::vector<float> block_top;  // per block: the largest block_max over the lanes
  std::vector<float> threshold;  // per shift (padded to whole vectors)
  std::vector<int> first_block;  // per shift (padded): the block evaluated first
  void resize(int axial_count);
};

// scores[j * kLanes + l] = min_k (hole[k] - contour[k - j * step]) for every axial rotation j.
void compareShifts(const HoleShiftTable& hole, const float* contour, ShiftScratch& scratch,
                   float* scores);

}  // namespace tactex::estimation::detail
