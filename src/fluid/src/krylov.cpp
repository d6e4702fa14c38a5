#include "krylov.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace flexfly::fluid {
namespace {

using Vec = std::vector<double>;

// Flat vector layout: the interior cells of all blocks in block order (i fastest), the four
// unknowns (p, u, v, w) of a cell side by side.
struct Layout {
  std::vector<std::size_t> offset;  // first flat cell of each block
  std::size_t cells = 0;
};

Layout make_layout(const std::vector<Block>& blocks) {
  Layout l;
  for (const auto& b : blocks) {
    l.offset.push_back(l.cells);
    l.cells += b.interior_cells();
  }
  return l;
}

// f(block, extended-box index, flat cell index) for every interior cell.
template <class F>
void for_cells(std::vector<Block>& blocks, const Layout& l, F&& f) {
  for (std::size_t n = 0; n < blocks.size(); ++n) {
    Block& b = blocks[n];
    const int ni = b.ni, nj = b.nj, nk = b.nk;
    const std::size_t off = l.offset[n];
#pragma omp parallel for schedule(static) if (b.interior_cells() >= kParallelMinCells)
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i)
          f(b, b.cell(i, j, k),
            off + std::size_t(i) + std::size_t(ni) * (std::size_t(j) + std::size_t(nj) * std::size_t(k)));
  }
}

// Dot products are summed over fixed chunks, then the chunks in order: the same bits on any
// number of threads (the tests compare one and two threads bit for bit).
constexpr std::size_t kChunk = 32768;
bool parallel_vec(std::size_t n) { return n >= 4 * kParallelMinCells; }

// Sum of a[m] b[m] over [lo, hi) with four interleaved partial sums: one running sum is bound by
// the latency of the floating-point add (strict IEEE order forbids the compiler to split it).
inline double chunk_dot(const double* a, const double* b, std::size_t lo, std::size_t hi) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t m = lo;
  for (; m + 4 <= hi; m += 4) {
    s0 += a[m] * b[m];
    s1 += a[m + 1] * b[m + 1];
    s2 += a[m + 2] * b[m + 2];
    s3 += a[m + 3] * b[m + 3];
  }
  for (; m < hi; ++m) s0 += a[m] * b[m];
  return (s0 + s1) + (s2 + s3);
}

double dot(const Vec& a, const Vec& b, Vec& part) {
  const std::size_t n = a.size(), nc = (n + kChunk - 1) / kChunk;
  part.assign(nc, 0.0);
#pragma omp parallel for schedule(static) if (parallel_vec(n))
  for (std::ptrdiff_t c = 0; c < std::ptrdiff_t(nc); ++c) {
    const std::size_t lo = std::size_t(c) * kChunk;
    part[std::size_t(c)] = chunk_dot(a.data(), b.data(), lo, std::min(n, lo + kChunk));
  }
  double acc = 0;
  for (double x : part) acc += x;
  return acc;
}

// y += a x.
void axpy(double a, const Vec& x, Vec& y) {
  const auto n = std::ptrdiff_t(x.size());
#pragma omp parallel for schedule(static) if (parallel_vec(x.size()))
  for (std::ptrdiff_t m = 0; m < n; ++m) y[std::size_t(m)] += a * x[std::size_t(m)];
}

// y = a x (y resized to x).
void scale(double a, const Vec& x, Vec& y) {
  y.resize(x.size());
  const auto n = std::ptrdiff_t(x.size());
#pragma omp parallel for schedule(static) if (parallel_vec(x.size()))
  for (std::ptrdiff_t m = 0; m < n; ++m) y[std::size_t(m)] = a * x[std::size_t(m)];
}

// One classical Gram-Schmidt pass of w against V[0..j] in two sweeps over memory: all the
// projections h_i = w.V_i at once, then w -= sum h_i V_i with |w|^2 of the result. Modified
// Gram-Schmidt needs 2 (j + 1) sweeps. A pass leaves the new vector orthogonal to about
// u |w_before| / |w_after| (u the rounding unit); the GMRES loop repeats the pass (Daniel,
// Gragg, Kaufman & Stewart 1976) when cancellation exceeds 1e3, i.e. a loss above ~1e-13,
// far below the residual drops asked of a Newton step. Returns |w| after the pass, `before` |w| before it.
double orthogonalise(const std::vector<Vec>& V, int j, Vec& w, double* h, Vec& part, double& before) {
  const std::size_t n = w.size(), nc = (n + kChunk - 1) / kChunk, nv = std::size_t(j) + 1;
  part.assign(nc * (nv + 1), 0.0);
#pragma omp parallel for schedule(static) if (parallel_vec(n))
  for (std::ptrdiff_t c = 0; c < std::ptrdiff_t(nc); ++c) {
    const std::size_t lo = std::size_t(c) * kChunk, hi = std::min(n, lo + kChunk);
    for (std::size_t i = 0; i < nv; ++i) part[std::size_t(c) * (nv + 1) + i] = chunk_dot(w.data(), V[i].data(), lo, hi);
    part[std::size_t(c) * (nv + 1) + nv] = chunk_dot(w.data(), w.data(), lo, hi);
  }
  for (std::size_t i = 0; i <= nv; ++i) {
    double acc = 0;
    for (std::size_t c = 0; c < nc; ++c) acc += part[c * (nv + 1) + i];
    if (i < nv) h[i] = acc;
    else before = std::sqrt(acc);
  }
#pragma omp parallel for schedule(static) if (parallel_vec(n))
  for (std::ptrdiff_t c = 0; c < std::ptrdiff_t(nc); ++c) {
    const std::size_t lo = std::size_t(c) * kChunk, hi = std::min(n, lo + kChunk);
    double* __restrict wp = w.data();
    for (std::size_t i = 0; i < nv; ++i) {
      const double* __restrict v = V[i].data();
      const double hv = h[i];
      for (std::size_t m = lo; m < hi; ++m) wp[m] -= hv * v[m];
    }
    part[std::size_t(c) * (nv + 1) + nv] = chunk_dot(wp, wp, lo, hi);
  }
  double acc = 0;
  for (std::size_t c = 0; c < nc; ++c) acc += part[c * (nv + 1) + nv];
  return std::sqrt(acc);
}

}  // namespace

KrylovStep newton_krylov_step(std::vector<Block>& blocks, const FluidSettings& s, const TimeContext& tc,
                              const GhostContext& ctx, int max_inner, double target_rms,
                              KrylovWorkspace& ws) {
  KrylovStep out;
  ws.reorthogonalised = 0;
  const Layout lay = make_layout(blocks);
  const std::size_t N = 4 * lay.cells;
  // Row weights W = 1 / (V (1 + sigma)): GMRES minimises |W R|, which is R/V on computed cells
  // (the norm the stopping test uses) and q - q_f on cells forced by the fortified term.
  Vec &wgt = ws.wgt, &ptd = ws.ptd, &q0 = ws.q0, &f0 = ws.f0, &z = ws.z, &w = ws.w;
  wgt.resize(lay.cells);
  ptd.resize(lay.cells);
  q0.resize(N);
  f0.resize(N);
  z.resize(N);
  w.resize(N);
  const double inv_cfl = 1.0 / s.cfl;
  for_cells(blocks, lay, [&](Block& b, std::size_t c, std::size_t e) {
    const double wg = 1.0 / (b.vol[c] * (1.0 + b.sigma[c]));
    wgt[e] = wg;
    double r = 0;
    for (int d = 0; d < 3; ++d) r += b.rad[d][c] + b.rad[d][c + std::size_t(b.stride(d))];
    // Steady problems keep the local pseudo-time term V / dtau of the LU-SGS diagonal in the
    // Newton operator (pseudo-transient continuation). Unsteady steps drop it: the BDF term
    // already makes the Jacobian regular, and even at CFL 1e3 V/dtau is comparable to the
    // smallest eigenvalue of the pressure part (beta dt k^2 / 1.5 for a mode of wavenumber k),
    // so keeping it turned Newton into a slow linear iteration (factor ~0.6 per step measured
    // on Taylor-Green 128^2).
    ptd[e] = tc.order == 0 ? r * inv_cfl * wg : 0.0;
    q0[4 * e] = b.p[c];
    q0[4 * e + 1] = b.u[c];
    q0[4 * e + 2] = b.v[c];
    q0[4 * e + 3] = b.w[c];
    f0[4 * e] = wg * b.rp[c];
    f0[4 * e + 1] = wg * b.ru[c];
    f0[4 * e + 2] = wg * b.rv[c];
    f0[4 * e + 3] = wg * b.rw[c];
  });
  const double beta0 = std::sqrt(dot(f0, f0, ws.partial));
  if (!(beta0 > 0) || max_inner < 1) return out;
  // The preconditioner is frozen at q0: its spectral radii are restored before every sweep.
  ws.rad0.resize(blocks.size());
  for (std::size_t n = 0; n < blocks.size(); ++n) ws.rad0[n] = blocks[n].rad;
  ws.coarse.resize(s.coarse_levels > 0 ? blocks.size() : 0);
  for (std::size_t n = 0; n < ws.coarse.size(); ++n)
    build_coarse_hierarchy(blocks[n], s, tc, s.coarse_levels, ws.coarse[n]);
  const double qnorm = std::sqrt(dot(q0, q0, ws.partial));

  auto set_state = [&](const Vec* zz, double eps) {
    for_cells(blocks, lay, [&](Block& b, std::size_t c, std::size_t e) {
      b.p[c] = q0[4 * e] + (zz ? eps * (*zz)[4 * e] : 0.0);
      b.u[c] = q0[4 * e + 1] + (zz ? eps * (*zz)[4 * e + 1] : 0.0);
      b.v[c] = q0[4 * e + 2] + (zz ? eps * (*zz)[4 * e + 2] : 0.0);
      b.w[c] = q0[4 * e + 3] + (zz ? eps * (*zz)[4 * e + 3] : 0.0);
    });
  };
  // z = M^-1 (v / W): the LU-SGS sweep solves M d = -r, so r = -v / W.
  auto precondition = [&](const Vec& v, Vec& zz) {
    for_cells(blocks, lay, [&](Block& b, std::size_t c, std::size_t e) {
      const double iw = 1.0 / wgt[e];
      b.rp[c] = -v[4 * e] * iw;
      b.ru[c] = -v[4 * e + 1] * iw;
      b.rv[c] = -v[4 * e + 2] * iw;
      b.rw[c] = -v[4 * e + 3] * iw;
    });
    for (std::size_t n = 0; n < blocks.size(); ++n) {
      blocks[n].rad = ws.rad0[n];
      if (ws.coarse.empty()) lusgs_solve(blocks[n], s, tc);
      else multilevel_solve(blocks[n], s, tc, ws.coarse[n]);
    }
    for_cells(blocks, lay, [&](Block& b, std::size_t c, std::size_t e) {
      zz[4 * e] = b.dp[c];
      zz[4 * e + 1] = b.du[c];
      zz[4 * e + 2] = b.dv[c];
      zz[4 * e + 3] = b.dw[c];
    });
  };
  // w = W (J + V/dtau) z by a forward difference of the full residual (ghost fill included).
  auto apply = [&](const Vec& zz, Vec& ww) {
    const double zn = std::sqrt(dot(zz, zz, ws.partial));
    if (!(zn > 0)) {
      std::fill(ww.begin(), ww.end(), 0.0);
      return;
    }
    const double eps = 1e-8 * (1.0 + qnorm) / zn;
    set_state(&zz, eps);
    fill_ghost_cells(blocks, ctx);
    for (auto& b : blocks) compute_residual(b, s, tc);
    const double ie = 1.0 / eps;
    for_cells(blocks, lay, [&](Block& b, std::size_t c, std::size_t e) {
      const double wg = wgt[e], pt = ptd[e];
      ww[4 * e] = (wg * b.rp[c] - f0[4 * e]) * ie + pt * zz[4 * e];
      ww[4 * e + 1] = (wg * b.ru[c] - f0[4 * e + 1]) * ie + pt * zz[4 * e + 1];
      ww[4 * e + 2] = (wg * b.rv[c] - f0[4 * e + 2]) * ie + pt * zz[4 * e + 2];
      ww[4 * e + 3] = (wg * b.rw[c] - f0[4 * e + 3]) * ie + pt * zz[4 * e + 3];
    });
    set_state(nullptr, 0);
  };

  // GMRES with classical Gram-Schmidt and re-orthogonalisation, Givens rotations (Saad &
  // Schultz 1986).
  const int m = max_inner;
  const auto mm = std::size_t(m);
  const double target = target_rms * std::sqrt(double(lay.cells));
  std::vector<Vec>& V = ws.basis;
  if (V.size() < mm + 1) V.resize(mm + 1);
  scale(-1.0 / beta0, f0, V[0]);
  std::vector<double> H((mm + 1) * mm, 0.0), cs(mm, 0.0), sn(mm, 0.0), g(mm + 1, 0.0), h2(mm + 1, 0.0);
  auto h = [&](int i, int j) -> double& { return H[std::size_t(i) * std::size_t(m) + std::size_t(j)]; };
  g[0] = beta0;
  int k = 0;
  for (int j = 0; j < m; ++j) {
    precondition(V[std::size_t(j)], z);
    apply(z, w);
    ++out.applications;
    double* hj = &h2[0];
    double wn = 0;
    double hn = orthogonalise(V, j, w, hj, ws.partial, wn);
    for (int i = 0; i <= j; ++i) h(i, j) = hj[i];
    if (hn < 1e-3 * wn) {
      ++ws.reorthogonalised;
      hn = orthogonalise(V, j, w, hj, ws.partial, wn);
      for (int i = 0; i <= j; ++i) h(i, j) += hj[i];
    }
    h(j + 1, j) = hn;
    for (int i = 0; i < j; ++i) {
      const double a = h(i, j), bb = h(i + 1, j);
      h(i, j) = cs[std::size_t(i)] * a + sn[std::size_t(i)] * bb;
      h(i + 1, j) = -sn[std::size_t(i)] * a + cs[std::size_t(i)] * bb;
    }
    const double den = std::hypot(h(j, j), h(j + 1, j));
    cs[std::size_t(j)] = den > 0 ? h(j, j) / den : 1.0;
    sn[std::size_t(j)] = den > 0 ? h(j + 1, j) / den : 0.0;
    h(j, j) = den;
    h(j + 1, j) = 0;
    g[std::size_t(j) + 1] = -sn[std::size_t(j)] * g[std::size_t(j)];
    g[std::size_t(j)] *= cs[std::size_t(j)];
    k = j + 1;
    if (std::abs(g[std::size_t(j) + 1]) <= target || !(hn > 1e-14 * beta0)) break;
    scale(1.0 / hn, w, V[std::size_t(j) + 1]);
  }
  // y = H^-1 g (upper triangular), correction z = M^-1 (V y / W).
  std::vector<double> y(std::size_t(k), 0.0);
  for (int i = k - 1; i >= 0; --i) {
    double acc = g[std::size_t(i)];
    for (int l = i + 1; l < k; ++l) acc -= h(i, l) * y[std::size_t(l)];
    y[std::size_t(i)] = h(i, i) != 0 ? acc / h(i, i) : 0.0;
  }
  scale(y[0], V[0], w);
  for (int i = 1; i < k; ++i) axpy(y[std::size_t(i)], V[std::size_t(i)], w);
  precondition(w, z);
  ++out.applications;
  set_state(&z, 1.0);
  out.estimate = std::abs(g[std::size_t(k)]) / std::sqrt(double(lay.cells));
  return out;
}

}  // namespace flexfly::fluid
