// The hot loops of the fit scorer, over groups of up to kGroupLanes samples at once (private
// header; GCC/Clang vector extensions).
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

constexpr int kLanes = 16;        // samples per vector
constexpr int kGroupVectors = 4;  // vectors evaluated together (shares the term loads)
constexpr int kGroupLanes = kLanes * kGroupVectors;

// Geometry shared by every tilt: the grid's edges and the bin boundary directions.
struct OutlineGeometry {
  int bins = 0;
  std::vector<int> edge_a, edge_b;
  // At (k + 1/2) * 2 pi / bins, over two turns so that a walk from any boundary never wraps.
  std::vector<float> boundary_cos, boundary_sin;
};

OutlineGeometry makeOutlineGeometry(const Eigen::Matrix2Xi& edges, int bins);

// Where the grid projects in one tilt; none of it depends on the samples.
struct TiltProjection {
  std::vector<float> ux, uy;   // x, y of tilt * d_i
  std::vector<float> inv_rho;  // 1 / |(ux, uy)|; 0 for directions on the axis
  std::vector<float> rho;      // |(ux, uy)|
  std::vector<int> bin;        // polar-angle bin of each direction (-1 on the axis)
  // The edges that cross bin boundaries: endpoints, first boundary crossed (walking
  // counter-clockwise), how many, and 1 / (u_a x u_b); and where the range minimum over the
  // bins swept (span_count + 1 from span_first) reads the sparse table (see PruneScratch).
  std::vector<int> span_a, span_b, span_first, span_count;
  std::vector<float> span_inv_area;
  std::vector<int> span_range_first, span_range_last;
  // Bucket layout for OutlineTerms: bins + 1 offsets, room for every vertex in its bin plus
  // one spare slot per bucket (a write that is not kept).
  std::vector<int> vertex_start;
};

TiltProjection projectTilt(const Eigen::Matrix3d& tilt, const Eigen::Matrix3Xd& directions,
                           const OutlineGeometry& geometry);

// The outline as linear forms in the inverse radii. Vertex terms sit in buckets by bin
// (1 / rho = weight / r[vertex]), so that each bucket reduces into one accumulator; bucket k
// holds entries [start[k], end[k]), the starts come from the tilt (room for every vertex), so
// collecting writes each kept term straight into its bucket. Edges are kept whole, as spans
// of the tilt: their crossings (boundary k lies between bins k and k + 1, 1 / rho =
// alpha / r[a] + beta / r[b]; a crossing point belongs to both bins it separates, bins are
// closed) are walked while evaluating, where both endpoints' inverse radii are loaded once for
// all of a span's crossings.
struct OutlineTerms {
  const int* vertex_start = nullptr;
  std::vector<int> vertex_end;
  std::vector<int> vertex;
  std::vector<float> vertex_weight;
  std::vector<int> spans;  // indices into the tilt's spans; the first span_count are kept
  int span_count = 0;

  // Empty buckets laid out as in the tilt, no spans.
  void reset(const TiltProjection& tilt);
  // Write the term at its bucket's end and keep it only if `keep` (no branch on it).
  void addVertexIf(bool keep, int bin, int direction, float weight) {
    const int at = vertex_end[bin];
    vertex[at] = direction;
    vertex_weight[at] = weight;
    vertex_end[bin] = at + (keep ? 1 : 0);
  }
  // Vertex terms plus crossings of the kept spans.
  [[nodiscard]] std::size_t size(const TiltProjection& tilt) const;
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
  std::vector<unsigned char> span_keep;      // per span: passes the current test
  std::vector<int> edge_list;                // spans passing a test
};

// Collects the terms that can be the outermost in their bin for some radius within
// [r_min_i, r_max_i] per direction: a term whose largest possible radius stays below a radius
// every sample reaches in that bin (radius grows with r_a and r_b) is never the maximum. Terms
// kept beyond those (a span's other crossings) never change the outline: the pruned ones are
// never the maximum, and a minimum does not depend on the order it is taken in.
void collectTerms(const OutlineGeometry& geometry, const TiltProjection& tilt,
                  const RadiusBounds& bounds, PruneScratch& scratch, OutlineTerms& terms);

// For a group of `vectors` (1..kGroupVectors) vectors of samples, rows of R = vectors * kLanes
// lanes: contour[k * R + l] = outline radius in bin k for lane l. inv_radius holds
// [direction][lane]; inv_contour is scratch of bins * R floats.
void evaluateTerms(const OutlineGeometry& geometry, const TiltProjection& tilt,
                   const OutlineTerms& terms, int vectors, const float* inv_radius,
                   float* inv_contour, float* contour);

// The outline of the upside-down twin: bin k takes bin -k.
void mirrorOutline(const float* contour, int bins, int vectors, float* mirrored);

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
  std::vector<float> block_top;  // per block: the largest contour in it over all lanes
  std::vector<float> threshold;  // per shift (padded to whole vectors)
  std::vector<int> first_block;  // per shift (padded): the block evaluated first
  void resize(int axial_count);
};

// scores[j * R + l] = min_k (hole[k] - contour[k - j * step]) for every axial rotation j, rows
// of R = vectors * kLanes lanes as in evaluateTerms.
void compareShifts(const HoleShiftTable& hole, const float* contour, int vectors,
                   ShiftScratch& scratch, float* scores);

}  // namespace tactex::estimation::detail
