#include "flexfly/overset/assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <optional>

#include "flexfly/core/error.hpp"
#include "flexfly/overset/solid.hpp"

namespace flexfly::overset {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
double cpu_since(std::clock_t c0) { return double(std::clock() - c0) / CLOCKS_PER_SEC; }

// Cells within `layers` of an overset face: they always receive (thesis 2.2.3: "the outermost
// two grid points" of a block take q_f from the overlapping block).
std::vector<std::uint8_t> forced_fringe(const Block& b, int layers) {
  std::vector<std::uint8_t> f(b.cells(), 0);
  const int n[3] = {b.ci(), b.cj(), b.ck()};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int idx[3] = {i, j, k};
        for (int face = 0; face < 6; ++face) {
          if (b.faces[face] != FaceKind::overset) continue;
          const int d = face / 2;
          const bool near = face % 2 == 0 ? idx[d] < layers : idx[d] >= n[d] - layers;
          if (near) f[b.cell(i, j, k)] = 1;
        }
      }
  return f;
}

// Chebyshev dilation of a mask by `r` cells (separable max filter; i wraps on an O-grid).
std::vector<std::uint8_t> dilate(const Block& b, std::vector<std::uint8_t> m, int r) {
  const int n[3] = {b.ci(), b.cj(), b.ck()};
  for (int d = 0; d < 3; ++d) {
    const bool wrap = d == 0 && b.periodic_i();
    std::vector<std::uint8_t> out(m.size(), 0);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const std::size_t c = b.cell(i, j, k);
          if (!m[c]) continue;
          int idx[3] = {i, j, k};
          const int m0 = idx[d];
          for (int s = -r; s <= r; ++s) {
            int q = m0 + s;
            if (wrap) q = (q % n[d] + n[d]) % n[d];
            else if (q < 0 || q >= n[d]) continue;
            idx[d] = q;
            out[b.cell(idx[0], idx[1], idx[2])] = 1;
          }
        }
    m.swap(out);
  }
  return m;
}

// What assemble() keeps of a block between calls (OversetAssembler::Geometry is this).
struct BlockGeometry {
  Block block;
  std::vector<Vec3> centre;
  std::vector<double> vol;
  std::vector<std::uint8_t> forced;
  DonorSearch search;
  SolidTest solid;
};
using Geometries = std::vector<const BlockGeometry*>;
// Per block, per cell: the donors found in every other block.
using Candidates = std::vector<std::vector<std::vector<Donor>>>;
using CellMasks = std::vector<std::vector<std::uint8_t>>;

// Donor candidates in every other block, and solid cells (out.blocks[a].solid).
Candidates donor_candidates(const Geometries& geo, Assembly& out) {
  const int nb = int(geo.size());
  Candidates cand(static_cast<std::size_t>(nb));
  for (int a = 0; a < nb; ++a) {
    const std::size_t nc = geo[a]->block.cells();
    cand[a].resize(nc);
    out.blocks[a].solid.assign(nc, 0);
    auto& solid = out.blocks[a].solid;
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::ptrdiff_t c = 0; c < std::ptrdiff_t(nc); ++c) {
      const Vec3& p = geo[a]->centre[std::size_t(c)];
      for (int b = 0; b < nb; ++b) {
        if (b == a) continue;
        if (auto d = geo[b]->search.find(p)) {
          d->block = b;
          cand[a][std::size_t(c)].push_back(*d);
        } else if (!geo[b]->solid.empty() && geo[b]->solid.inside(p)) {
          solid[std::size_t(c)] = 1;
        }
      }
    }
  }
  return cand;
}

// Implicit hole cutting: computed unless forced, solid, or covered by a finer block whose
// donor stencil is itself computable (no forced or solid cell in it).
CellMasks computed_cells(const Geometries& geo, const Candidates& cand, const Assembly& out,
                         const OversetSettings& s) {
  const int nb = int(geo.size());
  CellMasks near_forced(static_cast<std::size_t>(nb));
  for (int a = 0; a < nb; ++a)
    near_forced[a] = s.overlap_layers > 0 ? dilate(geo[a]->block, geo[a]->forced, s.overlap_layers)
                                          : geo[a]->forced;
  auto stencil_ok = [&](const Donor& d) {
    for (std::size_t c : d.cells)
      if (near_forced[d.block][c] || out.blocks[d.block].solid[c]) return false;
    return true;
  };
  CellMasks computed(static_cast<std::size_t>(nb));
  for (int a = 0; a < nb; ++a) {
    const std::size_t nc = geo[a]->block.cells();
    computed[a].assign(nc, 0);
    for (std::size_t c = 0; c < nc; ++c) {
      if (geo[a]->forced[c] || out.blocks[a].solid[c]) continue;
      bool cut = false;
      // Strictly smaller, beyond round-off: of two blocks of equal cell size (coincident grids)
      // neither cuts the other, both compute; a tie decided by round-off would cut both in a
      // random pattern and leave islands of fringe interpolating only from each other.
      for (const Donor& d : cand[a][c])
        if (d.volume < s.size_bias * geo[a]->vol[c] * (1 - 1e-9) && stencil_ok(d)) cut = true;
      computed[a][c] = cut ? 0 : 1;
    }
  }
  return computed;
}

// Fringe: receivers within fringe_layers of a computed cell, and the forced layers.
void mark_iblank(const Geometries& geo, const CellMasks& computed, const OversetSettings& s,
                 Assembly& out) {
  for (std::size_t a = 0; a < geo.size(); ++a) {
    const auto nearc = dilate(geo[a]->block, computed[a], s.fringe_layers);
    auto& ib = out.blocks[a].iblank;
    ib.assign(geo[a]->block.cells(), 0);
    for (std::size_t c = 0; c < ib.size(); ++c) {
      if (computed[a][c]) ib[c] = 1;
      else if (out.blocks[a].solid[c]) ib[c] = 0;
      else if (geo[a]->forced[c] || nearc[c]) ib[c] = -1;
    }
  }
}

// The preferred donor: fewest hole corners, then fewest non-computed ones, then the finest.
// rank = 64 * holes + non-computed (>= 64: a hole corner is in the stencil).
struct RankedDonor {
  const Donor* donor = nullptr;
  int rank = 1 << 30;
};
RankedDonor best_donor(const std::vector<Donor>& cand, const Assembly& out) {
  RankedDonor best;
  for (const Donor& d : cand) {
    int bad = 0, noncomp = 0;
    for (std::size_t m : d.cells) {
      const int dib = out.blocks[d.block].iblank[m];
      if (dib == 0) ++bad;
      else if (dib == -1) ++noncomp;
    }
    const int rank = bad * 64 + noncomp;
    if (rank < best.rank || (rank == best.rank && d.volume < best.donor->volume)) {
      best.donor = &d;
      best.rank = rank;
    }
  }
  return best;
}

// Receiver of cell c from its best donor; hole corners dropped and the weights renormalised
// (`partial`), nothing when no usable weight is left.
std::optional<Receiver> trilinear_receiver(std::size_t c, const RankedDonor& best, const Assembly& out) {
  if (!best.donor) return std::nullopt;
  Receiver rc;
  rc.cell = c;
  rc.donor = *best.donor;
  if (best.rank < 64) return rc;
  double sum = 0;
  for (int m = 0; m < 8; ++m) {
    if (out.blocks[best.donor->block].iblank[best.donor->cells[m]] == 0) rc.donor.weights[m] = 0;
    sum += rc.donor.weights[m];
  }
  if (!(sum > 1e-3)) return std::nullopt;
  for (double& w : rc.donor.weights) w /= sum;
  rc.partial = true;
  return rc;
}

// Tri-quadratic stencil about the donor when asked for and free of holes.
void upgrade_to_triquadratic(Receiver& r, const Vec3& p, const Geometries& geo, const Assembly& out,
                             BlockReport& rep) {
  const int db = r.donor.block;
  auto q = triquadratic_stencil(geo[db]->block, geo[db]->centre, r.donor, p);
  bool holes = false;
  if (q)
    for (int m = 0; m < q->count; ++m) holes = holes || out.blocks[db].iblank[q->cells[std::size_t(m)]] == 0;
  if (q && !holes) {
    r.stencil = *q;
    ++rep.quadratic;
  }
}

// Donors of block a: prefer stencils of computed cells, then the finest; never a hole or
// solid corner unless nothing else exists (then those corners are dropped, flagged `partial`).
void connect_block(int a, const Geometries& geo, const Candidates& cand, const OversetSettings& s,
                   Assembly& out) {
  auto& con = out.blocks[a];
  auto& rep = out.report.blocks[a];
  const BlockGeometry& g = *geo[a];
  rep.name = g.block.name;
  rep.cells = g.block.cells();
  for (std::size_t c = 0; c < rep.cells; ++c) {
    const int ib = con.iblank[c];
    if (ib == 1) {
      ++rep.computed;
      continue;
    }
    if (con.solid[c]) {
      ++rep.solid;
      ++rep.holes;
      continue;
    }
    (ib == -1 ? rep.fringe : rep.holes) += 1;
    if (ib == -1 && g.forced[c]) ++rep.forced;
    const RankedDonor best = best_donor(cand[a][c], out);
    std::optional<Receiver> r = trilinear_receiver(c, best, out);
    if (!r) {
      if (ib == -1) {
        con.orphans.push_back(c);
        ++rep.orphans;
        if (int(out.report.orphans.size()) < s.listed_orphans)
          out.report.orphans.push_back({a, g.block.cell_ijk(c), g.centre[c]});
      }
      continue;
    }
    if (r->donor.clamped) ++rep.clamped;
    if (r->partial) ++rep.partial;
    r->stencil = trilinear_stencil(r->donor);
    if (s.interpolation == Interpolation::triquadratic && !r->partial && !r->donor.clamped)
      upgrade_to_triquadratic(*r, g.centre[c], geo, out, rep);
    if (ib == -1) {
      if (best.rank % 64 > 0) ++rep.chained;
      rep.max_size_ratio = std::max(rep.max_size_ratio, r->donor.volume / g.vol[c]);
    }
    con.receivers.push_back(*r);
  }
  out.report.total_orphans += rep.orphans;
  out.report.solid_unsupported = out.report.solid_unsupported || !g.solid.supported();
}

}  // namespace

std::string AssemblyReport::summary() const {
  std::string s = fmt::format("overset assembly: {:.3f} s wall, {:.3f} s CPU (wall: search "
                              "structures {:.3f}, donor candidates {:.3f}, classification and "
                              "donors {:.3f}); {} orphans\n",
                              seconds, cpu_seconds, seconds_search, seconds_candidates,
                              seconds_classify, total_orphans);
  for (const auto& b : blocks)
    s += fmt::format("  {}: {} cells: {} computed, {} fringe ({} forced, {} chained), {} holes "
                     "({} solid), {} orphans, {} clamped, {} partial, {} tri-quadratic, max donor/receiver "
                     "size {:.2f}\n",
                     b.name, b.cells, b.computed, b.fringe, b.forced, b.chained, b.holes, b.solid,
                     b.orphans, b.clamped, b.partial, b.quadratic, b.max_size_ratio);
  for (const auto& o : orphans)
    s += fmt::format("  orphan: block {} cell ({},{},{}) at ({:.6g}, {:.6g}, {:.6g})\n", o.block,
                     o.ijk[0], o.ijk[1], o.ijk[2], o.centre.x(), o.centre.y(), o.centre.z());
  if (solid_unsupported) s += "  warning: a wall face is not an O-grid tube: no solid cells\n";
  return s;
}

struct OversetAssembler::Geometry : BlockGeometry {};

OversetAssembler::OversetAssembler(OversetSettings s) : s_(s) {
  if (s_.fringe_layers < 1)
    throw InputError(fmt::format("overset: fringe_layers: expected >= 1, found {}",
                                 s_.fringe_layers));
}
OversetAssembler::~OversetAssembler() = default;

const Block& OversetAssembler::block(int b) const { return geo_.at(std::size_t(b))->block; }

void OversetAssembler::set_block(int b, Block block) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  if (b < 0 || b > size())
    throw InputError(fmt::format("overset: set_block: block index {} out of 0..{}", b, size()));
  validate(block);
  auto g = std::make_unique<Geometry>();
  g->block = std::move(block);
  g->centre = cell_centres(g->block);
  g->vol = cell_volumes(g->block);
  g->forced = forced_fringe(g->block, s_.fringe_layers);
  g->search = DonorSearch(g->block, g->centre);
  g->solid = SolidTest(g->block);
  if (b == size()) geo_.push_back(std::move(g));
  else geo_[std::size_t(b)] = std::move(g);
  pending_build_seconds_ += since(t0);
  pending_build_cpu_ += cpu_since(c0);
}

Assembly assemble(const std::vector<Block>& blocks, const OversetSettings& s) {
  OversetAssembler a(s);
  for (const Block& b : blocks) a.set_block(a.size(), b);
  return a.assemble();
}

Assembly OversetAssembler::assemble() {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  const int nb = size();
  Geometries geo(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) geo[b] = geo_[b].get();
  Assembly out;
  out.blocks.resize(static_cast<std::size_t>(nb));
  out.report.blocks.resize(static_cast<std::size_t>(nb));
  out.report.seconds_search = pending_build_seconds_;
  pending_build_seconds_ = 0;

  const auto t1 = Clock::now();
  const Candidates cand = donor_candidates(geo, out);
  out.report.seconds_candidates = since(t1);

  const auto t2 = Clock::now();
  mark_iblank(geo, computed_cells(geo, cand, out, s_), s_, out);
  for (int a = 0; a < nb; ++a) connect_block(a, geo, cand, s_, out);
  out.report.seconds_classify = since(t2);
  out.report.seconds = since(t0) + out.report.seconds_search;
  out.report.cpu_seconds = cpu_since(c0) + pending_build_cpu_;
  pending_build_cpu_ = 0;
  return out;
}

std::vector<double> interpolate(const Assembly& a, int b,
                                const std::vector<std::vector<double>>& fields) {
  std::vector<double> q;
  q.reserve(a.blocks[std::size_t(b)].receivers.size());
  for (const Receiver& r : a.blocks[std::size_t(b)].receivers) {
    double v = 0;
    for (int m = 0; m < r.stencil.count; ++m)
      v += r.stencil.weights[std::size_t(m)] * fields[r.donor.block][r.stencil.cells[std::size_t(m)]];
    q.push_back(v);
  }
  return q;
}

}  // namespace flexfly::overset
