#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

namespace {

constexpr double kInvTwoPi = 0.15915494309189533577;  // 1 / (2 pi)
constexpr double kMinNormal = std::numeric_limits<double>::min();
constexpr double kMaxFinite = std::numeric_limits<double>::max();

template <typename T>
void requireRange(bool ok, const char* field, T value, const char* range) {
  if (!ok) {
    std::ostringstream os;
    os << "LaplaceBemConfig." << field << " = " << value << " is outside the allowed range "
       << range;
    throw std::invalid_argument(os.str());
  }
}

// Power-form span polynomials (docs/bem.md §10): on span e = [a, b] with u = c + h tau,
// c = (a + b) / 2, h = (b - a) / 2, tau in [-1, 1], each of the k basis functions and the curve
// are polynomials of degree k - 1 in tau. Their coefficients come from interpolation at k
// Chebyshev points (inverse Vandermonde, well conditioned for k <= 8), after which a point of the
// span (basis values, position, tangent) costs a few Horner steps instead of the Cox-de Boor
// recurrence with its divisions.
struct ChebyshevVandermonde {
  double tau[kMaxBsplineOrder];
  Eigen::Matrix<double, kMaxBsplineOrder, kMaxBsplineOrder> inv;
};

const ChebyshevVandermonde& chebyshevVandermonde(int k) {
  static const std::array<ChebyshevVandermonde, kMaxBsplineOrder + 1> table = [] {
    std::array<ChebyshevVandermonde, kMaxBsplineOrder + 1> t{};
    for (int kk = 1; kk <= kMaxBsplineOrder; ++kk) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBsplineOrder, kMaxBsplineOrder>
          v(kk, kk);
      for (int i = 0; i < kk; ++i) {
        t[kk].tau[i] = std::cos(kPi * (2 * i + 1) / (2.0 * kk));
        double p = 1.0;
        for (int m = 0; m < kk; ++m, p *= t[kk].tau[i]) v(i, m) = p;
      }
      t[kk].inv.setZero();
      t[kk].inv.topLeftCorner(kk, kk) = v.inverse();
    }
    return t;
  }();
  return table[k];
}

// One span as seen by the integrators.
struct SpanView {
  const double* poly = nullptr;  // k*k basis coefficients, then 2k curve coefficients
  int k = 0;                     // order
  double centre = 0.0;           // parameter of tau = 0
  double half = 0.0;             // (b - a) / 2
  int first = 0;                 // first coefficient index of the span within its segment
};

// Basis values, position, unit outward normal and speed |dx/du| at parameter u.
inline void evalSpan(const SpanView& sv, double u, double* basis, double* y, double* z,
                     double* ny, double* nz, double* speed) {
  const double tau = (u - sv.centre) / sv.half;
  const int k = sv.k;
  for (int j = 0; j < k; ++j) {
    const double* c = sv.poly + j * k;
    double v = c[k - 1];
    for (int m = k - 2; m >= 0; --m) v = v * tau + c[m];
    basis[j] = v;
  }
  const double* py = sv.poly + k * k;
  const double* pz = py + k;
  double vy = py[k - 1], vz = pz[k - 1], dy = 0.0, dz = 0.0;
  for (int m = k - 2; m >= 0; --m) {
    dy = dy * tau + vy;
    vy = vy * tau + py[m];
    dz = dz * tau + vz;
    vz = vz * tau + pz[m];
  }
  const double dnorm = std::sqrt(dy * dy + dz * dz);  // |dx/dtau|
  *y = vy;
  *z = vz;
  *ny = dz / dnorm;
  *nz = -dy / dnorm;
  *speed = dnorm / sv.half;
}

inline void evalSpanPoint(const SpanView& sv, double u, double* y, double* z) {
  const double tau = (u - sv.centre) / sv.half;
  const int k = sv.k;
  const double* py = sv.poly + k * k;
  const double* pz = py + k;
  double vy = py[k - 1], vz = pz[k - 1];
  for (int m = k - 2; m >= 0; --m) {
    vy = vy * tau + py[m];
    vz = vz * tau + pz[m];
  }
  *y = vy;
  *z = vz;
}

// Natural logarithm for positive normal finite x, written so that the compiler can inline and
// vectorise it (the libm call is not vectorised without -ffast-math). Algorithm and constants of
// FreeBSD/musl e_log.c (Sun fdlibm): x = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2),
// log(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)), s = f / (2 + f); error < 1 ulp.
#if defined(__GNUC__)
#define SVS_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SVS_ALWAYS_INLINE inline
#endif

SVS_ALWAYS_INLINE double logPositive(double x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double lg1 = 6.666666666666735130e-01;
  constexpr double lg2 = 3.999999999940941908e-01;
  constexpr double lg3 = 2.857142874366239149e-01;
  constexpr double lg4 = 2.222219843214978396e-01;
  constexpr double lg5 = 1.818357216161805012e-01;
  constexpr double lg6 = 1.531383769920937332e-01;
  constexpr double lg7 = 1.479819860511658591e-01;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof(bits));
  std::uint64_t hx = (bits >> 32) + (0x3ff00000u - 0x3fe6a09eu);
  const int k = static_cast<int>(hx >> 20) - 0x3ff;
  hx = (hx & 0x000fffffu) + 0x3fe6a09eu;
  bits = (hx << 32) | (bits & 0xffffffffu);
  double m;
  std::memcpy(&m, &bits, sizeof(m));
  const double f = m - 1.0;
  const double hfsq = 0.5 * f * f;
  const double s = f / (2.0 + f);
  const double z = s * s;
  const double w = z * z;
  const double t1 = w * (lg2 + w * (lg4 + w * lg6));
  const double t2 = z * (lg1 + w * (lg3 + w * (lg5 + w * lg7)));
  const double dk = k;
  return s * (hfsq + (t1 + t2)) + dk * ln2_lo - hfsq + f + dk * ln2_hi;
}

// Everything the panel integrators need for one collocation point (docs/bem.md §4).
struct RowContext {
  double x = 0.0, z = 0.0;  // collocation point
  double* row_g = nullptr;  // coefficient-space row accumulators (numQ)
  double* row_h = nullptr;
  BemRowScratch* scratch = nullptr;  // this thread's Gauss blocks
  const LaplaceBemConfig* config = nullptr;
  const QuadratureRule* gl = nullptr;    // gauss_points
  const QuadratureRule* glog = nullptr;  // log_gauss_points
  BemAssemblyReport* report = nullptr;
};

// Regular Gauss rule on one (sub)panel given as structure of arrays (y, z, n_y, n_z, w; then the
// basis values point-major, B[q * k + j]), n points, k basis functions; adds to the row
// accumulators g[j], h[j] (already offset to the span's first coefficient). Kernels (eq. 2):
// G = -(1/2pi) ln r, dG/dn_y = -(1/2pi) (r.n)/r^2. Every loop has independent iterations (no
// reassociation needed), so the compiler vectorises them; N, K fixed for the common cases.
template <int N, int K>
SVS_ALWAYS_INLINE void accumulateFixed(double x, double z, const double* blk, int n_rt, int k_rt, double* g,
                            double* h) {
  const int n = N > 0 ? N : n_rt;
  const int k = K > 0 ? K : k_rt;
  const double* Y = blk;
  const double* Z = blk + n;
  const double* NY = blk + 2 * n;
  const double* NZ = blk + 3 * n;
  const double* W = blk + 4 * n;
  const double* B = blk + 5 * n;
  double gk[kMaxQuadraturePoints];
  double hk[kMaxQuadraturePoints];
  double r2[kMaxQuadraturePoints];
  bool plain = true;
  for (int q = 0; q < n; ++q) {
    const double dy = Y[q] - x;
    const double dz = Z[q] - z;
    r2[q] = dy * dy + dz * dz;
    hk[q] = (dy * NY[q] + dz * NZ[q]) / r2[q] * W[q];
    plain &= (r2[q] >= kMinNormal) & (r2[q] <= kMaxFinite);
  }
  if (plain) {
    for (int q = 0; q < n; ++q) gk[q] = logPositive(r2[q]) * W[q];
  } else {
    for (int q = 0; q < n; ++q) gk[q] = std::log(r2[q]) * W[q];
  }
  double sg[kMaxBsplineOrder] = {};
  double sh[kMaxBsplineOrder] = {};
  for (int q = 0; q < n; ++q) {
    const double* bq = B + q * k;
    for (int j = 0; j < k; ++j) {
      sg[j] += gk[q] * bq[j];
      sh[j] += hk[q] * bq[j];
    }
  }
  for (int j = 0; j < k; ++j) {
    g[j] += -0.5 * kInvTwoPi * sg[j];
    h[j] += -kInvTwoPi * sh[j];
  }
}

template <int K>
inline void accumulateOrder(double x, double z, const double* blk, int n, int k, double* g,
                            double* h) {
  switch (n) {
    case 4: return accumulateFixed<4, K>(x, z, blk, n, k, g, h);
    case 5: return accumulateFixed<5, K>(x, z, blk, n, k, g, h);
    case 6: return accumulateFixed<6, K>(x, z, blk, n, k, g, h);
    case 7: return accumulateFixed<7, K>(x, z, blk, n, k, g, h);
    case 8: return accumulateFixed<8, K>(x, z, blk, n, k, g, h);
    default: return accumulateFixed<0, K>(x, z, blk, n, k, g, h);
  }
}

inline void accumulateBlock(const RowContext& ctx, const double* blk, int n, int k, double* g,
                            double* h) {
  switch (k) {
    case 4: return accumulateOrder<4>(ctx.x, ctx.z, blk, n, k, g, h);
    case 2: return accumulateOrder<2>(ctx.x, ctx.z, blk, n, k, g, h);
    default: return accumulateFixed<0, 0>(ctx.x, ctx.z, blk, n, k, g, h);
  }
}

// Fills a structure-of-arrays block with the Gauss points of parameter piece [a, b] of a span;
// returns the piece length and the squared distance of its points to the collocation point.
inline void fillBlock(const SpanView& sv, const QuadratureRule& gl, double a, double b,
                      double* blk, double* length) {
  const int n = gl.size();
  double basis[kMaxBsplineOrder];
  double len = 0.0;
  for (int q = 0; q < n; ++q) {
    double speed = 0.0;
    evalSpan(sv, a + (b - a) * gl.nodes[q], basis, &blk[q], &blk[n + q], &blk[2 * n + q],
             &blk[3 * n + q], &speed);
    const double w = gl.weights[q] * (b - a) * speed;
    blk[4 * n + q] = w;
    len += w;
    for (int j = 0; j < sv.k; ++j) blk[5 * n + q * sv.k + j] = basis[j];
  }
  *length = len;
}

// Bisection pieces of depth 1..kCachedDepth are shared by all collocation points that need them:
// their Gauss blocks are cached per span (piece (depth, index) at slot 2^depth - 2 + index).
constexpr int kCachedDepth = 3;
constexpr int kCachedPieces = (1 << (kCachedDepth + 1)) - 2;

int pieceStride(int ng, int max_order) { return (5 + max_order) * ng + 5; }

// A row work space for d's spans, ng Gauss points and nq coefficients (all blocks unfilled).
void allocateRowScratch(const LaplaceBemData& d, int ng, int nq, BemRowScratch* sc) {
  const std::size_t spans = static_cast<std::size_t>(d.span_info.cols());
  sc->row_g.setZero(nq);
  sc->row_h.setZero(nq);
  sc->level_cache.assign(static_cast<std::size_t>(d.level_total), 0.0);
  sc->level_valid.assign(spans * (ng + 1), 0);
  sc->piece_cache.assign(spans * kCachedPieces * pieceStride(ng, d.piece_max_order), 0.0);
  sc->piece_valid.assign(spans * kCachedPieces, 0);
}

// Panels integrated in one or more rows: (singular, near-singular, deepest bisection).
using PanelCounts = std::array<int, 3>;

void addCounts(const PanelCounts& part, PanelCounts* into) {
  *into = {(*into)[0] + part[0], (*into)[1] + part[1], std::max((*into)[2], part[2])};
}

// Near-singular panels (docs/bem.md §4.3): bisect [a, b] in the parameter until the distance
// from x to the piece is at least near_singular_ratio times its length, then apply the regular
// Gauss rule on each piece. The distance is measured to the Gauss points and the end points.
void integrateAdaptive(const LaplaceBemData* d, const SpanView& sv, int sp, double a, double b,
                       int depth, int index, const RowContext& ctx, double* g, double* h) {
  const QuadratureRule& gl = *ctx.gl;
  const int ng = gl.size();
  double local[(5 + kMaxBsplineOrder) * kMaxQuadraturePoints + 5];
  double* blk = local;
  const int bsize = (5 + d->piece_max_order) * ng;
  bool fill = true;
  if (depth <= kCachedDepth) {
    const std::size_t slot =
        static_cast<std::size_t>(sp) * kCachedPieces + (1 << depth) - 2 + index;
    BemRowScratch& sc = *ctx.scratch;
    blk = sc.piece_cache.data() + slot * pieceStride(ng, d->piece_max_order);
    fill = !sc.piece_valid[slot];
    sc.piece_valid[slot] = 1;
  }
  double* extra = blk + bsize;  // length, y_a, z_a, y_b, z_b
  if (fill) {
    fillBlock(sv, gl, a, b, blk, &extra[0]);
    evalSpanPoint(sv, a, &extra[1], &extra[2]);
    evalSpanPoint(sv, b, &extra[3], &extra[4]);
  }
  const auto d2 = [&](double py, double pz) {
    return (py - ctx.x) * (py - ctx.x) + (pz - ctx.z) * (pz - ctx.z);
  };
  double dist2 = std::min(d2(extra[1], extra[2]), d2(extra[3], extra[4]));
  for (int q = 0; q < ng; ++q) dist2 = std::min(dist2, d2(blk[q], blk[ng + q]));
  const double near = ctx.config->near_singular_ratio * extra[0];
  if (dist2 < near * near && depth < ctx.config->max_subdivision_depth) {
    const double m = 0.5 * (a + b);
    integrateAdaptive(d, sv, sp, a, m, depth + 1, 2 * index, ctx, g, h);
    integrateAdaptive(d, sv, sp, m, b, depth + 1, 2 * index + 1, ctx, g, h);
    return;
  }
  ctx.report->max_depth_reached = std::max(ctx.report->max_depth_reached, depth);
  accumulateBlock(ctx, blk, ng, sv.k, g, h);
}

// Panel piece from u_s (where x = curve(u_s) sits) to u_o (docs/bem.md §4.2). With
// u = u_s + (u_o - u_s) xi, L = |u_o - u_s| and f = B_j |dx/du|:
//   int f ln r du = L [ int_0^1 f ln(r / xi) dxi + int_0^1 f ln xi dxi ],
// the first integrand is smooth (r / xi -> L |dx/du(u_s)|), done by Gauss-Legendre; the second by
// the Gauss-log rule (weight -ln xi). The double-layer kernel (r . n)/r^2 is bounded on a smooth
// panel (-> curvature / 2), so Gauss-Legendre suffices; its free term comes from the rigid mode.
// On a straight span (exactly collinear control points) r . n vanishes identically and the
// double-layer part is skipped.
void integrateSingularPiece(const SpanView& sv, bool straight, double u_s, double u_o,
                            const RowContext& ctx, double* g, double* h) {
  const double span = u_o - u_s;
  const double len = std::abs(span);
  const QuadratureRule& gl = *ctx.gl;
  const QuadratureRule& glog = *ctx.glog;
  double basis[kMaxBsplineOrder];
  double y, z, ny, nz, speed;
  double sg[kMaxBsplineOrder] = {};
  double sh[kMaxBsplineOrder] = {};
  const int k = sv.k;
  for (int q = 0; q < gl.size(); ++q) {
    const double xi = gl.nodes[q];
    evalSpan(sv, u_s + span * xi, basis, &y, &z, &ny, &nz, &speed);
    const double dy = y - ctx.x;
    const double dz = z - ctx.z;
    const double r2 = dy * dy + dz * dz;
    const double w = gl.weights[q] * len * speed;
    const double gk = std::log(std::sqrt(r2) / xi) * w;
    const double hk = straight ? 0.0 : (dy * ny + dz * nz) / r2 * w;
    for (int j = 0; j < k; ++j) {
      sg[j] += gk * basis[j];
      sh[j] += hk * basis[j];
    }
  }
  for (int q = 0; q < glog.size(); ++q) {
    evalSpan(sv, u_s + span * glog.nodes[q], basis, &y, &z, &ny, &nz, &speed);
    // int_0^1 f ln xi dxi = -sum w_log f(xi_log); G carries -(1/2pi).
    const double gk = -glog.weights[q] * len * speed;
    for (int j = 0; j < k; ++j) sg[j] += gk * basis[j];
  }
  for (int j = 0; j < k; ++j) {
    g[j] += -kInvTwoPi * sg[j];
    h[j] += -kInvTwoPi * sh[j];
  }
  ++ctx.report->singular_panels;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration and model

void LaplaceBemConfig::validate() const {
  curve.validate();
  requireRange(gauss_points >= 2 && gauss_points <= kMaxQuadraturePoints, "gauss_points",
               gauss_points, "[2, 32]");
  requireRange(log_gauss_points >= 2 && log_gauss_points <= kMaxQuadraturePoints,
               "log_gauss_points", log_gauss_points, "[2, 32]");
  requireRange(near_singular_ratio >= 0.25 && near_singular_ratio <= 20.0, "near_singular_ratio",
               near_singular_ratio, "[0.25, 20]");
  requireRange(max_subdivision_depth >= 0 && max_subdivision_depth <= 30, "max_subdivision_depth",
               max_subdivision_depth, "[0, 30]");
  requireRange(far_field_tolerance >= 0.0 && far_field_tolerance <= 1e-6, "far_field_tolerance",
               far_field_tolerance, "[0, 1e-6]");
  requireRange(closure_tolerance > 0.0 && closure_tolerance <= 1e-2, "closure_tolerance",
               closure_tolerance, "(0, 1e-2]");
}

std::string LaplaceBemConfig::print() const {
  std::ostringstream os;
  os << "LaplaceBemConfig{curve: " << curve.print() << ", gauss_points: " << gauss_points
     << ", log_gauss_points: " << log_gauss_points
     << ", near_singular_ratio: " << near_singular_ratio
     << ", max_subdivision_depth: " << max_subdivision_depth
     << ", far_field_tolerance: " << far_field_tolerance
     << ", closure_tolerance: " << closure_tolerance << ", compute_residual: " << compute_residual
     << ", estimate_condition_number: " << estimate_condition_number << "}";
  return os.str();
}

LaplaceBemModel::LaplaceBemModel(const LaplaceBemConfig& config,
                                 std::vector<BoundarySegmentSpec> segments)
    : config_(config), segments_(std::move(segments)) {
  config_.validate();
  const int ns = numSegments();
  if (ns < 1) throw std::invalid_argument("LaplaceBemModel: number of segments = 0, need >= 1");
  for (int s = 0; s < ns; ++s) {
    if (segments_[s].num_nodes < 2) {
      throw std::invalid_argument("LaplaceBemModel: segments[" + std::to_string(s) + "] ('" +
                                  segments_[s].name +
                                  "').num_nodes = " + std::to_string(segments_[s].num_nodes) +
                                  " is outside the allowed range [2, inf)");
    }
    phi_offset_.push_back(num_phi_);
    q_offset_.push_back(num_q_);
    num_phi_ += segments_[s].num_nodes - 1;
    num_q_ += segments_[s].num_nodes;
    max_nodes_ = std::max(max_nodes_, segments_[s].num_nodes);
  }
  if (ns == 1 && numSpans(0) < 2) {
    // The corner of a one-segment loop is the start and the end of one span; the singular rule
    // handles one singular end per panel piece.
    throw std::invalid_argument("LaplaceBemModel: a single-segment boundary needs more than " +
                                std::to_string(segmentOrder(0)) + " nodes");
  }
  phi_known_.assign(num_phi_, false);
  q_known_.assign(num_q_, false);
  unknown_kind_.assign(num_phi_, UnknownKind::kPhi);
  unknown_q_slot_.assign(num_phi_, -1);
  for (int s = 0; s < ns; ++s) {
    const bool dirichlet = segments_[s].condition == BoundaryCondition::kDirichlet;
    for (int k = 0; k < numNodes(s); ++k) q_known_[qIndex(s, k)] = !dirichlet;
    for (int k = 1; k + 1 < numNodes(s); ++k) {
      const int p = phi_offset_[s] + k;
      phi_known_[p] = dirichlet;
      if (dirichlet) {
        unknown_kind_[p] = UnknownKind::kQ;
        unknown_q_slot_[p] = qIndex(s, k);
      }
    }
    // Corner at the start of segment s, shared with the end of the previous segment.
    const int prev = (s + ns - 1) % ns;
    const bool prev_dirichlet = segments_[prev].condition == BoundaryCondition::kDirichlet;
    const int p = phi_offset_[s];
    if (dirichlet && prev_dirichlet) {
      throw std::invalid_argument(
          "LaplaceBemModel: Dirichlet-Dirichlet corner between segments '" + segments_[prev].name +
          "' and '" + segments_[s].name +
          "' is not supported (two unknown normal derivatives at one point; see docs/bem.md §5)");
    }
    if (dirichlet || prev_dirichlet) {
      phi_known_[p] = true;
      unknown_kind_[p] = UnknownKind::kQ;
      unknown_q_slot_[p] = dirichlet ? qIndex(s, 0) : qIndex(prev, numNodes(prev) - 1);
      MixedCorner c;
      c.point = p;
      c.dirichlet_segment = dirichlet ? s : prev;
      c.dirichlet_node = dirichlet ? 0 : numNodes(prev) - 1;
      c.neumann_segment = dirichlet ? prev : s;
      c.neumann_node = dirichlet ? numNodes(prev) - 1 : 0;
      mixed_corners_.push_back(c);
    }
  }
}

int LaplaceBemModel::segmentOrder(int s) const {
  return std::min(config_.curve.order, numNodes(s));
}

BoundaryMesh makeBoundaryMesh(const LaplaceBemModel& model) {
  return BoundaryMesh(model.segments(), model.config().curve);
}

LaplaceBemData::LaplaceBemData(const LaplaceBemModel& model) {
  const LaplaceBemConfig& cfg = model.config();
  const int np = model.numPhi();
  const int nq = model.numQ();
  const int ng = cfg.gauss_points;
  H.setZero(np, np);
  G.setZero(np, nq);
  A.setZero(np, np);
  lu = Eigen::PartialPivLU<Eigen::MatrixXd>(np);
  h_coef.setZero(np, nq);
  int spans = 0;
  int max_order = 1;
  for (int s = 0; s < model.numSegments(); ++s) {
    span_offset.push_back(spans);
    spans += model.numSpans(s);
    for (int e = 0; e < model.numSpans(s); ++e) span_segment.push_back(s);
    max_order = std::max(max_order, model.segmentOrder(s));
  }
  span_info.setZero(9, spans);
  span_poly.setZero(max_order * (max_order + 2), spans);
  // Gauss levels n = min_level_points .. gauss_points per span, each a (5 + k) x n block.
  min_level_points = cfg.far_field_tolerance > 0.0 ? std::max(2, ng - 6) : ng;
  level_offset.assign(static_cast<std::size_t>(spans) * (ng + 1), -1);
  int total = 0;
  for (int sp = 0; sp < spans; ++sp) {
    for (int n = min_level_points; n <= ng; ++n) {
      level_offset[static_cast<std::size_t>(sp) * (ng + 1) + n] = total;
      total += (5 + max_order) * n;
    }
  }
  level_total = total;
  piece_max_order = max_order;
  row_scratch.resize(1);
  allocateRowScratch(*this, ng, nq, &row_scratch[0]);
  for (int s = 0; s < model.numSegments(); ++s)
    for (int k = 0; k + 1 < model.numNodes(s); ++k) row_nodes.push_back({s, k});
  row_counts.assign(np, {0, 0, 0});
  self_row_counts.assign(np, {0, 0, 0});
  // Far-field thresholds (docs/bem.md §10): error bound 4 * 16^-n * D^-(2n - p) <= tolerance,
  // D = centre distance / span length; never below D = 2.5 (the calibrated range).
  level_threshold.assign(static_cast<std::size_t>(model.numSegments()) * (ng + 1),
                         std::numeric_limits<double>::infinity());
  for (int s = 0; s < model.numSegments(); ++s) {
    const int p = model.segmentOrder(s) - 1;
    for (int n = min_level_points; n <= ng; ++n) {
      double& t = level_threshold[static_cast<std::size_t>(s) * (ng + 1) + n];
      if (n == ng) {
        t = 0.0;
      } else if (2 * n - p > 0) {
        t = std::max(2.5, std::pow(4.0 * std::pow(16.0, -n) / cfg.far_field_tolerance,
                                   1.0 / (2 * n - p)));
        t *= t;  // stored squared
      }
    }
  }
  for (int s = 0; s < model.numSegments(); ++s) {
    cached_nodes.emplace_back(Eigen::Matrix2Xd::Zero(2, model.numNodes(s)));
    self_g.emplace_back(Eigen::MatrixXd::Zero(model.numNodes(s) - 1, model.numNodes(s)));
    self_h.emplace_back(Eigen::MatrixXd::Zero(model.numNodes(s) - 1, model.numNodes(s)));
  }
  segment_cached.assign(model.numSegments(), 0);
  self_report.assign(model.numSegments(), {0, 0, 0});
  free_term.setZero(np);
  corner_a.assign(model.mixedCorners().size(), 0.0);
  corner_b.assign(model.mixedCorners().size(), 0.0);
  corner_ds.setZero(static_cast<int>(model.mixedCorners().size()), model.maxNodesPerSegment());
  rhs.setZero(np);
  x.setZero(np);
  residual.setZero(np);
  phi_work.setZero(np);
  q_work.setZero(nq);
}

// ---------------------------------------------------------------------------------------------
// Assembly

namespace {

void checkMesh(const LaplaceBemModel& model, const BoundaryMesh& mesh, BemAssemblyReport* report) {
  if (mesh.numSegments() != model.numSegments()) {
    throw std::invalid_argument("assembleInfluenceMatrices: mesh has " +
                                std::to_string(mesh.numSegments()) + " segments, model has " +
                                std::to_string(model.numSegments()));
  }
  for (int s = 0; s < model.numSegments(); ++s) {
    if (mesh.numNodes(s) != model.numNodes(s) || mesh.curve(s).order() != model.segmentOrder(s)) {
      throw std::invalid_argument("assembleInfluenceMatrices: segment " + std::to_string(s) +
                                  " of the mesh does not match the model (nodes or order)");
    }
  }
  if (!mesh.allSegmentsSet()) {
    throw std::invalid_argument("assembleInfluenceMatrices: a mesh segment has no nodes set");
  }
  report->closure_gap_m = mesh.closureGap();
  const double tol = model.config().closure_tolerance * mesh.lengthScale();
  if (report->closure_gap_m > tol) {
    std::ostringstream os;
    os << "assembleInfluenceMatrices: boundary not closed, gap = " << report->closure_gap_m
       << " m > closure_tolerance * length scale = " << tol << " m";
    throw std::invalid_argument(os.str());
  }
  report->signed_area_m2 = mesh.signedNodePolygonArea();
  if (!(report->signed_area_m2 > 0.0)) {
    std::ostringstream os;
    os << "assembleInfluenceMatrices: boundary is clockwise or degenerate (signed area = "
       << report->signed_area_m2 << " m^2); list segments counter-clockwise, fluid on the left";
    throw std::invalid_argument(os.str());
  }
}

// A span is treated as straight for the far-field Gauss order when the normal turns by less
// than 0.1 rad over its Gauss points, and as exactly straight (r . n = 0 on it for a point on it)
// below round-off.
constexpr double kFarStraightSin = 0.1;
constexpr double kExactStraightSin = 1e-12;

SpanView spanView(const LaplaceBemData& d, const BsplineCurve& curve, int sp, int e) {
  SpanView sv;
  sv.poly = d.span_poly.col(sp).data();
  sv.k = curve.order();
  const double a = curve.spanBegin(e);
  const double b = curve.spanEnd(e);
  sv.centre = 0.5 * (a + b);
  sv.half = 0.5 * (b - a);
  sv.first = e;
  return sv;
}

// Gauss block with n points of span sp (computed on first use in this assembly).
const double* levelBlock(const LaplaceBemData& d, BemRowScratch* sc, const SpanView& sv, double a,
                         double b, int sp, int n, int ng) {
  const std::size_t idx = static_cast<std::size_t>(sp) * (ng + 1) + n;
  double* blk = sc->level_cache.data() + d.level_offset[idx];
  if (!sc->level_valid[idx]) {
    double length = 0.0;
    fillBlock(sv, gaussLegendre(n), a, b, blk, &length);
    sc->level_valid[idx] = 1;
  }
  return blk;
}

// Power-form polynomials, full-rule Gauss points and bounding circle of every span, shared by
// all collocation points.
void prepareSpans(const LaplaceBemModel& model, const BoundaryMesh& mesh, LaplaceBemData* data) {
  const int ng = model.config().gauss_points;
  BsplineBasisValues bv;
  for (int s = 0; s < model.numSegments(); ++s) {
    const BsplineCurve& curve = mesh.curve(s);
    // A segment whose nodes are bitwise those of the previous assembly has the same fit, so its
    // span data, Gauss blocks and self-influence block are still valid (e.g. the tank bottom).
    Eigen::Matrix2Xd& cached = data->cached_nodes[s];
    const bool unchanged =
        data->segment_cached[s] &&
        std::memcmp(cached.data(), curve.nodes().data(), sizeof(double) * cached.size()) == 0;
    if (unchanged) continue;
    data->segment_cached[s] = 0;
    cached = curve.nodes();  // same size: no allocation
    for (BemRowScratch& sc : data->row_scratch)
      for (int e = 0; e < curve.numSpans(); ++e) {
        const std::size_t sp = static_cast<std::size_t>(data->span_offset[s] + e);
        std::fill_n(sc.level_valid.begin() + sp * (ng + 1), ng + 1, 0);
        std::fill_n(sc.piece_valid.begin() + sp * kCachedPieces, kCachedPieces, 0);
      }
    const int k = curve.order();
    const ChebyshevVandermonde& cv = chebyshevVandermonde(k);
    const Eigen::Matrix2Xd& cp = curve.controlPoints();
    for (int e = 0; e < curve.numSpans(); ++e) {
      const int sp = data->span_offset[s] + e;
      const SpanView sv = spanView(*data, curve, sp, e);
      double* poly = data->span_poly.col(sp).data();
      double vals[kMaxBsplineOrder][kMaxBsplineOrder];
      for (int i = 0; i < k; ++i) {
        curve.basisInSpan(e, sv.centre + sv.half * cv.tau[i], 0, &bv);
        for (int j = 0; j < k; ++j) vals[i][j] = bv.d[0][j];
      }
      for (int j = 0; j < k; ++j) {
        for (int m = 0; m < k; ++m) {
          double c = 0.0;
          for (int i = 0; i < k; ++i) c += cv.inv(m, i) * vals[i][j];
          poly[j * k + m] = c;
        }
      }
      for (int m = 0; m < k; ++m) {
        double py = 0.0, pz = 0.0;
        for (int j = 0; j < k; ++j) {
          py += cp(0, e + j) * poly[j * k + m];
          pz += cp(1, e + j) * poly[j * k + m];
        }
        poly[k * k + m] = py;
        poly[k * k + k + m] = pz;
      }
      const double a = curve.spanBegin(e);
      const double b = curve.spanEnd(e);
      const double* blk = levelBlock(*data, &data->row_scratch[0], sv, a, b, sp, ng, ng);
      double length = 0.0;
      for (int q = 0; q < ng; ++q) length += blk[4 * ng + q];
      double ya, za, yb, zb;
      evalSpanPoint(sv, a, &ya, &za);
      evalSpanPoint(sv, b, &yb, &zb);
      const double yc = poly[k * k];
      const double zc = poly[k * k + k];
      const auto d2 = [&](double py, double pz) {
        return (py - yc) * (py - yc) + (pz - zc) * (pz - zc);
      };
      double r2 = std::max(d2(ya, za), d2(yb, zb));
      double turn = 0.0;
      for (int q = 0; q < ng; ++q) {
        r2 = std::max(r2, d2(blk[q], blk[ng + q]));
        turn = std::max(turn, std::abs(blk[2 * ng] * blk[3 * ng + q] -
                                       blk[3 * ng] * blk[2 * ng + q]));
      }
      data->span_info.col(sp) << length, ya, za, yb, zb, yc, zc, std::sqrt(r2), turn;
    }
  }
}

// Segment s2's spans' contribution to the row of the collocation point in ctx (singular,
// near-singular or regular quadrature; `on_segment`, `on_param`: where the point lies on the
// boundary), added to the row accumulators at the segment's offset `off`.
void integrateSegmentIntoRow(const LaplaceBemData* data, const BsplineCurve& curve, int s2, int off,
                             const int on_segment[2], const double on_param[2], bool far_levels,
                             RowContext& ctx) {
  const LaplaceBemConfig& cfg = *ctx.config;
  BemAssemblyReport& report = *ctx.report;
  const int ng = cfg.gauss_points;
  const int order = curve.order();
  const double* thresholds = data->level_threshold.data() + static_cast<std::size_t>(s2) * (ng + 1);
  const double ptol = 1e-12 * (curve.parameterEnd() - curve.parameterBegin());
  for (int e = 0; e < curve.numSpans(); ++e) {
    const double a = curve.spanBegin(e);
    const double b = curve.spanEnd(e);
    const int sp = data->span_offset[s2] + e;
    const SpanView sv = spanView(*data, curve, sp, e);
    const auto info = data->span_info.col(sp);
    double* g = ctx.row_g + off + e;  // span e carries B_e .. B_{e+p}
    double* h = ctx.row_h + off + e;
    bool singular = false;
    for (int m = 0; m < 2; ++m) {
      if (on_segment[m] != s2) continue;
      const double us = on_param[m];
      if (us < a - ptol || us > b + ptol) continue;
      singular = true;
      const bool straight = info(8) <= kExactStraightSin;
      const double uc = std::clamp(us, a, b);
      if (uc - a > ptol) integrateSingularPiece(sv, straight, uc, a, ctx, g, h);
      if (b - uc > ptol) integrateSingularPiece(sv, straight, uc, b, ctx, g, h);
    }
    if (singular) continue;
    const double length = info(0);
    const double dyc = ctx.x - info(5);
    const double dzc = ctx.z - info(6);
    const double d2c = dyc * dyc + dzc * dzc;
    const double near = cfg.near_singular_ratio * length;
    const double bound = near + info(7);
    int n = ng;
    if (d2c < bound * bound) {
      // Possibly near-singular: exact test on the end points and Gauss points.
      const double* blk = levelBlock(*data, ctx.scratch, sv, a, b, sp, ng, ng);
      const auto d2 = [&](double py, double pz) {
        return (py - ctx.x) * (py - ctx.x) + (pz - ctx.z) * (pz - ctx.z);
      };
      double dist2 = std::min(d2(info(1), info(2)), d2(info(3), info(4)));
      for (int q = 0; q < ng; ++q) dist2 = std::min(dist2, d2(blk[q], blk[ng + q]));
      if (dist2 < near * near) {
        ++report.near_singular_panels;
        if (cfg.max_subdivision_depth > 0) {
          const double mid = 0.5 * (a + b);
          integrateAdaptive(data, sv, sp, a, mid, 1, 0, ctx, g, h);
          integrateAdaptive(data, sv, sp, mid, b, 1, 1, ctx, g, h);
        } else {
          accumulateBlock(ctx, blk, ng, order, g, h);
        }
        continue;
      }
    } else if (far_levels && info(8) <= kFarStraightSin) {
      // Squared thresholds: no square root or division per (point, span) pair.
      const double ratio2 = d2c;
      const double l2 = length * length;
      for (int m = data->min_level_points; m < ng; ++m) {
        if (ratio2 >= thresholds[m] * l2) {
          n = m;
          break;
        }
      }
    }
    accumulateBlock(ctx, levelBlock(*data, ctx.scratch, sv, a, b, sp, n, ng), n, order, g, h);
  }
}

// The collocation rows assembled: H in nodal values, its diagonal from the rigid mode, and the
// system matrix A of the unknowns.
void assembleSystem(const LaplaceBemModel& model, const BoundaryMesh& mesh, LaplaceBemData* data) {
  const int ns = model.numSegments();
  // Coefficients -> nodal values: c = C v on each segment, so H_nodal = H_coef C (eq. 6),
  // computed in place with the banded LU of the collocation matrix.
  data->H.setZero();
  for (int s = 0; s < ns; ++s) {
    const int n = model.numNodes(s);
    const int off = model.qOffset(s);
    const BsplineCurve& curve = mesh.curve(s);
    curve.multiplyByCardinal(data->G.middleCols(off, n));
    curve.multiplyByCardinal(data->h_coef.middleCols(off, n));
    for (int k = 0; k < n; ++k) data->H.col(model.phiIndex(s, k)) += data->h_coef.col(off + k);
  }
  // Rigid mode (eq. 7): Phi = 1, q = 0 solves the BIE, so each row of H sums to zero. This sets
  // the free term c(x) plus the principal value on the diagonal, at smooth points and corners.
  // The free term implied by the direct quadrature, c = -sum_j H_raw(p, j), is kept as a check
  // (it must equal interior angle / 2 pi).
  for (int p = 0; p < model.numPhi(); ++p) {
    const double raw_sum = data->H.row(p).sum();
    data->free_term(p) = -raw_sum;
    data->H(p, p) -= raw_sum;
  }
  // System matrix: the unknown of point p is Phi_p (column of H) or a q (column of -G).
  for (int p = 0; p < model.numPhi(); ++p) {
    if (model.unknownKind(p) == LaplaceBemModel::UnknownKind::kPhi) {
      data->A.col(p) = data->H.col(p);
    } else {
      data->A.col(p) = -data->G.col(model.unknownQSlot(p));
    }
  }
}

// MixedCornerEquation::kCompatibility: the collocation row of each Dirichlet-Neumann corner
// replaced by the compatibility relation.
void compatibilityCornerRows(const LaplaceBemModel& model, const BoundaryMesh& mesh,
                             LaplaceBemData* data) {
  // Replace the collocation row of each Dirichlet-Neumann corner by the compatibility
  // relation q_D - a sum_j D_wall(k, j) Phi_j = b q_wall (docs/bem.md eq. 9); the known
  // Phi_j and q_wall go to the right-hand side in solveBoundaryValues.
  const auto& corners = model.mixedCorners();
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const auto& mc = corners[c];
    const BsplineCurve& wall = mesh.curve(mc.neumann_segment);
    const BsplineCurve& dir = mesh.curve(mc.dirichlet_segment);
    const double uw = wall.nodeParameters()(mc.neumann_node);
    const double ud = dir.nodeParameters()(mc.dirichlet_node);
    const Eigen::Vector2d n_d = dir.outwardNormal(ud);
    data->corner_a[c] = n_d.dot(wall.unitTangent(uw));
    data->corner_b[c] = n_d.dot(wall.outwardNormal(uw));
    data->A.row(mc.point).setZero();
    data->A(mc.point, mc.point) = 1.0;
    const auto d_row = wall.nodeArcDerivativeMatrix().row(mc.neumann_node);
    data->corner_ds.row(static_cast<int>(c)).head(wall.numNodes()) = d_row;
    for (int j = 0; j < wall.numNodes(); ++j) {
      const int pj = model.phiIndex(mc.neumann_segment, j);
      if (!model.phiKnown(pj)) data->A(mc.point, pj) -= data->corner_a[c] * d_row(j);
    }
  }
}

// Collocation row k of segment s (node k; the last node of a segment is the next one's first)
// into G and h_coef, with the scratch's accumulators and Gauss blocks; its counts go to
// data->row_counts / self_row_counts. Reads the span data, writes only this row: rows can be
// done in any order and on any thread.
void assembleRow(const LaplaceBemModel& model, const BoundaryMesh& mesh, LaplaceBemData* data,
                 int s, int k, BemRowScratch* sc) {
  const LaplaceBemConfig& cfg = model.config();
  const int ns = model.numSegments();
  const int prev = (s + ns - 1) % ns;
  const int row = model.phiIndex(s, k);
  BemAssemblyReport report;
  RowContext ctx;
  ctx.row_g = sc->row_g.data();
  ctx.row_h = sc->row_h.data();
  ctx.scratch = sc;
  ctx.config = &cfg;
  ctx.gl = &gaussLegendre(cfg.gauss_points);
  ctx.glog = &gaussLog(cfg.log_gauss_points);
  ctx.report = &report;
  ctx.x = mesh.curve(s).nodes()(0, k);
  ctx.z = mesh.curve(s).nodes()(1, k);
  sc->row_g.setZero();
  sc->row_h.setZero();
  const bool far_levels = data->min_level_points < cfg.gauss_points;
  // Where x lies on the boundary: node k of s, and for a corner also the end of prev.
  const int on_segment[2] = {s, k == 0 ? prev : -1};
  const double on_param[2] = {mesh.curve(s).nodeParameters()(k), mesh.curve(prev).parameterEnd()};
  PanelCounts self = {0, 0, 0}, total = {0, 0, 0};
  for (int s2 = 0; s2 < ns; ++s2) {
    const BsplineCurve& curve = mesh.curve(s2);
    const int off = model.qOffset(s2);
    const int nn = model.numNodes(s2);
    if (s2 == s && data->segment_cached[s]) {
      // Unchanged segment: its own contribution to its own rows is reused bitwise.
      sc->row_g.segment(off, nn) = data->self_g[s].row(k).transpose();
      sc->row_h.segment(off, nn) = data->self_h[s].row(k).transpose();
      continue;
    }
    report = BemAssemblyReport();
    integrateSegmentIntoRow(data, curve, s2, off, on_segment, on_param, far_levels, ctx);
    const PanelCounts part = {report.singular_panels, report.near_singular_panels,
                              report.max_depth_reached};
    addCounts(part, &total);
    if (s2 == s) {
      data->self_g[s].row(k) = sc->row_g.segment(off, nn).transpose();
      data->self_h[s].row(k) = sc->row_h.segment(off, nn).transpose();
      self = part;
    }
  }
  data->G.row(row) = sc->row_g.transpose();
  data->h_coef.row(row) = sc->row_h.transpose();
  data->row_counts[static_cast<std::size_t>(row)] = total;
  data->self_row_counts[static_cast<std::size_t>(row)] = self;
}

// Every collocation row (data->row_nodes), serially or on the threads of the caller's arena.
void assembleRows(const LaplaceBemModel& model, const BoundaryMesh& mesh, LaplaceBemData* data) {
  const int np = static_cast<int>(data->row_nodes.size());
  const auto rowAt = [&](int i, BemRowScratch* sc) {
    const std::array<int, 2>& at = data->row_nodes[static_cast<std::size_t>(i)];
    assembleRow(model, mesh, data, at[0], at[1], sc);
  };
  const int slots = data->parallel_rows ? tbb::this_task_arena::max_concurrency() : 1;
  if (slots <= 1) {
    for (int i = 0; i < np; ++i) rowAt(i, &data->row_scratch[0]);
    return;
  }
  if (static_cast<int>(data->row_scratch.size()) < slots) {
    // First parallel assembly with this many threads: their scratch, with no block filled.
    const std::size_t had = data->row_scratch.size();
    data->row_scratch.resize(static_cast<std::size_t>(slots));
    for (std::size_t t = had; t < data->row_scratch.size(); ++t)
      allocateRowScratch(*data, model.config().gauss_points, model.numQ(), &data->row_scratch[t]);
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, np, 4), [&](const tbb::blocked_range<int>& r) {
    // Inside a task no other task runs on this thread: its slot's scratch is its own.
    const int slot = tbb::this_task_arena::current_thread_index();
    BemRowScratch* sc = &data->row_scratch[static_cast<std::size_t>(slot)];
    for (int i = r.begin(); i != r.end(); ++i) rowAt(i, sc);
  });
}

}  // namespace

BemAssemblyReport assembleInfluenceMatrices(const LaplaceBemModel& model, const BoundaryMesh& mesh,
                                            LaplaceBemData* data) {
  BemAssemblyReport report;
  checkMesh(model, mesh, &report);
  data->assembled = false;
  data->factorised = false;
  prepareSpans(model, mesh, data);
  assembleRows(model, mesh, data);
  const LaplaceBemConfig& cfg = model.config();
  // The counts: every row's, with each reused self block's stored counts in place of its own
  // (zero: not integrated), and the recomputed self blocks' stored for the next assembly.
  const int ns = model.numSegments();
  PanelCounts counts = {0, 0, 0};
  for (int s = 0; s < ns; ++s) {
    PanelCounts& c = data->self_report[s];
    if (data->segment_cached[s]) {
      addCounts(c, &counts);
      continue;
    }
    c = {0, 0, 0};
    for (int k = 0; k + 1 < model.numNodes(s); ++k)
      addCounts(data->self_row_counts[static_cast<std::size_t>(model.phiIndex(s, k))], &c);
  }
  for (const PanelCounts& r : data->row_counts) addCounts(r, &counts);
  report.singular_panels = counts[0];
  report.near_singular_panels = counts[1];
  report.max_depth_reached = counts[2];

  assembleSystem(model, mesh, data);
  if (cfg.mixed_corner == MixedCornerEquation::kCompatibility)
    compatibilityCornerRows(model, mesh, data);
  for (int s = 0; s < ns; ++s) data->segment_cached[s] = 1;
  data->assembled = true;
  return report;
}

// ---------------------------------------------------------------------------------------------
// Factorisation and solve

BemFactorisationReport factoriseSystem(const LaplaceBemModel& model, LaplaceBemData* data) {
  BemFactorisationReport report;
  data->factorised = false;
  if (!data->assembled) {
    report.message = "factoriseSystem: system not assembled";
    return report;
  }
  data->lu.compute(data->A);
  const auto diag = data->lu.matrixLU().diagonal();
  const double max_pivot = diag.cwiseAbs().maxCoeff();
  const double min_pivot = diag.cwiseAbs().minCoeff();
  report.pivot_ratio = max_pivot > 0.0 ? min_pivot / max_pivot : 0.0;
  if (model.config().estimate_condition_number) report.rcond = data->lu.rcond();
  if (!std::isfinite(report.pivot_ratio) || !(report.pivot_ratio > 1e-14)) {
    report.message = "factoriseSystem: system matrix is singular to working precision";
    return report;
  }
  report.ok = true;
  data->factorised = true;
  return report;
}

BemSolveReport solveBoundaryValues(const LaplaceBemModel& model, LaplaceBemData* data,
                                   Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> q) {
  BemSolveReport report;
  if (phi.size() != model.numPhi() || q.size() != model.numQ()) {
    throw std::invalid_argument("solveBoundaryValues: phi.size() = " + std::to_string(phi.size()) +
                                " (need " + std::to_string(model.numPhi()) +
                                "), q.size() = " + std::to_string(q.size()) + " (need " +
                                std::to_string(model.numQ()) + ")");
  }
  if (!data->factorised) {
    report.message = "solveBoundaryValues: system not factorised";
    return report;
  }
  // Known values; unknown entries are zeroed so that b = G q_known - H Phi_known (eq. 8).
  for (int p = 0; p < model.numPhi(); ++p) data->phi_work(p) = model.phiKnown(p) ? phi(p) : 0.0;
  for (int i = 0; i < model.numQ(); ++i) data->q_work(i) = model.qKnown(i) ? q(i) : 0.0;
  if (!data->phi_work.allFinite() || !data->q_work.allFinite()) {
    report.message = "solveBoundaryValues: a known boundary value is not finite";
    return report;
  }
  data->rhs.noalias() = data->G * data->q_work;
  data->rhs.noalias() -= data->H * data->phi_work;
  if (model.config().mixed_corner == MixedCornerEquation::kCompatibility) {
    const auto& corners = model.mixedCorners();
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto& mc = corners[c];
      const auto d_row = data->corner_ds.row(static_cast<int>(c));
      double known = 0.0;
      for (int j = 0; j < model.numNodes(mc.neumann_segment); ++j) {
        const int pj = model.phiIndex(mc.neumann_segment, j);
        if (model.phiKnown(pj)) known += d_row(j) * data->phi_work(pj);
      }
      data->rhs(mc.point) =
          data->corner_a[c] * known +
          data->corner_b[c] * data->q_work(model.qIndex(mc.neumann_segment, mc.neumann_node));
    }
  }
  data->x = data->lu.solve(data->rhs);
  for (int p = 0; p < model.numPhi(); ++p) {
    if (model.unknownKind(p) == LaplaceBemModel::UnknownKind::kPhi) {
      phi(p) = data->x(p);
    } else {
      q(model.unknownQSlot(p)) = data->x(p);
    }
  }
  if (model.config().compute_residual) {
    data->residual.noalias() = data->A * data->x;
    data->residual -= data->rhs;
    const double bnorm = data->rhs.norm();
    report.relative_residual = data->residual.norm() / (bnorm > 0.0 ? bnorm : 1.0);
  }
  if (!data->x.allFinite()) {
    report.message = "solveBoundaryValues: solution is not finite";
    return report;
  }
  report.ok = true;
  return report;
}

}  // namespace svs
