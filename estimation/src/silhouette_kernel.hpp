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

struct TiltProjection {
  std::vector<float> ux, uy;   // x, y of tilt * d_i
  std::vector<float> inv_rho;  // 1 / |(ux, uy)|; 0 for directions on the axis
  std::vector<float> rho;      // |(ux, uy)|
  std::vector<int> bin;        // polar-angle bin of each direction (-1 on the axis)
};

TiltProjection projectTilt(const Eigen::Matrix3d& tilt, const Eigen::Matrix3Xd& directions,
                           int bins);

// Geometry shared by every tilt: the grid's edges and the bin boundary directions.
struct OutlineGeometry {
  int bins = 0;
  std::vector<int> edge_a, edge_b;
  std::vector<float> boundary_cos, boundary_sin;  // at (k + 1/2) * 2 pi / bins
};

OutlineGeometry makeOutlineGeometry(const Eigen::Matrix2Xi& edges, int bins);

// The outline as a list of linear forms: term t raises bins low[t] and high[t] (-1: none)
// to the radius 1 / (alpha[t] / r[a[t]] + beta[t] / r[b[t]]). A vertex is a term with a = b.
struct OutlineTerms {
  std::vector<int> a, b, low, high;
  std::vector<float> alpha, beta;
  void clear();
  void add(int a, int b, float alpha, float beta, int low, int high);
  [[nodiscard]] std::size_t size() const { return a.size(); }
};

// Scratch for pruning, sized once per scorer.
struct PruneScratch {
  std::vector<float> lower;          // per bin: a radius every sample reaches
  std::vector<float> range_minimum;  // sparse table over `lower`, log2(bins) + 1 levels
};

// Collects the terms that can be the outermost in their bin for some radius within
// [r_min_i, r_max_i] per direction: a term whose largest possible radius stays below a radius
// every sample reaches in that bin (radius grows with r_a and r_b) is never the maximum.
void collectTerms(const OutlineGeometry& geometry, const TiltProjection& tilt, const float* r_min,
                  const float* r_max, PruneScratch& scratch, OutlineTerms& terms);

// contour[k * kLanes + l] = outline radius in bin k for lane l. inv_radius holds
// [direction][lane]; inv_contour is scratch of bins * kLanes floats.
void evaluateTerms(const OutlineTerms& terms, int bins, const float* inv_radius, float* inv_contour,
                   float* contour);

// The outline of the upside-down twin: bin k takes bin -k.
void mirrorOutline(const float* contour, int bins, float* mirrored);

// Hole data for shift comparisons, over two turns so a shift never wraps.
struct HoleShiftTable {
  int bins = 0;
  int step = 0;  // bins per axial rotation
  int axial_count = 0;
  std::vector<float> radius2;                 // 2 * bins
  std::vector<float> block_min2, block_max2;  // per block of `step` bins, 2 * bins / step
};

HoleShiftTable makeHoleShiftTable(const Eigen::VectorXd& hole_radii, int axial_count);

// scores[j * kLanes + l] = min_k (hole[k] - contour[k - j * step]) for every axial rotation j.
// block_max is scratch of (bins / step) * kLanes floats.
void compareShifts(const HoleShiftTable& hole, const float* contour, float* block_max,
                   float* scores);

}  // namespace tactex::estimation::detail
