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
  const double bin_width = kTwoPi / bins;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = tilt * directions.col(i);
    const double rho = std::hypot(q.x(), q.y());
    out.ux[i] = static_cast<float>(q.x());
    out.uy[i] = static_cast<float>(q.y());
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

TACTEX_VECTOR_CLONES
void buildOutline(const OutlineGeometry& geometry, const TiltProjection& tilt,
                  const float* inv_radius, float* inv_contour, float* contour) {
  const int bins = geometry.bins;
  std::fill(inv_contour, inv_contour + static_cast<std::size_t>(bins) * kLanes, kInfinity);
  // Vertices: 1 / (r_i |u_i|).
  const int n = static_cast<int>(tilt.bin.size());
  for (int i = 0; i < n; ++i) {
    const int k = tilt.bin[i];
    if (k < 0) continue;
    const float c = tilt.inv_rho[i];
    const float* inv_r = inv_radius + static_cast<std::size_t>(i) * kLanes;
    float* target = inv_contour + static_cast<std::size_t>(k) * kLanes;
    for (int l = 0; l < kLanes; ++l)
      target[l] = std::min(target[l], c * inv_r[l]);
  }
  // Edges: every bin boundary they cross, counted in both bins it separates.
  const int edges = static_cast<int>(geometry.edge_a.size());
  for (int e = 0; e < edges; ++e) {
    const int a = geometry.edge_a[e];
    const int b = geometry.edge_b[e];
    const int ka = tilt.bin[a];
    const int kb = tilt.bin[b];
    if (ka == kb || ka < 0 || kb < 0) continue;
    const float ax = tilt.ux[a], ay = tilt.uy[a], bx = tilt.ux[b], by = tilt.uy[b];
    const float area = ax * by - ay * bx;
    // On a line through the centre the edge has only its endpoints' two angles.
    if (std::abs(area) <= 1e-6F * std::hypot(ax, ay) * std::hypot(bx, by)) continue;
    int bin = area > 0.0F ? ka : kb;
    int crossings = (area > 0.0F ? kb - ka : ka - kb) % bins;
    if (crossings < 0) crossings += bins;
    const float* inv_ra = inv_radius + static_cast<std::size_t>(a) * kLanes;
    const float* inv_rb = inv_radius + static_cast<std::size_t>(b) * kLanes;
    const float inv_area = 1.0F / area;
    for (int c = 0; c < crossings; ++c) {
      const float ex = geometry.boundary_cos[bin];
      const float ey = geometry.boundary_sin[bin];
      const float alpha = (ex * by - ey * bx) * inv_area;
      const float beta = -(ex * ay - ey * ax) * inv_area;
      const int next = bin + 1 == bins ? 0 : bin + 1;
      float* low = inv_contour + static_cast<std::size_t>(bin) * kLanes;
      float* high = inv_contour + static_cast<std::size_t>(next) * kLanes;
      for (int l = 0; l < kLanes; ++l) {
        const float value = alpha * inv_ra[l] + beta * inv_rb[l];
        low[l] = std::min(low[l], value);
        high[l] = std::min(high[l], value);
      }
      bin = next;
    }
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
