#include "flexfly/fluid/block.hpp"

#include <fmt/format.h>

#include "flexfly/core/error.hpp"

namespace flexfly::fluid {

Block::Block(std::string block_name, int ci, int cj, int ck)
    : name(std::move(block_name)), ni(ci), nj(cj), nk(ck), NI(ci + 2 * ng), NJ(cj + 2 * ng),
      NK(ck + 2 * ng) {
  if (ni < 1 || nj < 1 || nk < 1)
    throw InputError(fmt::format("fluid block '{}': cell counts must be >= 1, found {} x {} x {}",
                                 name, ni, nj, nk));
  const std::size_t nc = cells_ext(), nn = nodes_ext();
  x.assign(nn, Vec3::Zero());
  x_n = x;
  x_nm1 = x;
  for (auto* a : {&vol, &vol_n, &vol_nm1, &xc, &yc, &zc, &diag, &sigma}) a->assign(nc, 0.0);
  for (auto* f : {&q, &q_n, &q_nm1, &res, &dq, &q_fort})
    for (auto& a : *f) a.assign(nc, 0.0);
  for (int d = 0; d < 3; ++d)
    for (auto* a : {&sx, &sy, &sz, &wf, &rad}) (*a)[d].assign(nc, 0.0);
  iblank.assign(nc, 1);
}

std::size_t Block::memory_bytes() const {
  std::size_t n = (x.size() + x_n.size() + x_nm1.size() + x_ref.size()) * sizeof(Vec3) + iblank.size();
  for (const auto* a : {&vol, &vol_n, &vol_nm1, &xc, &yc, &zc, &diag, &sigma}) n += a->size() * sizeof(double);
  for (const auto* f : {&q, &q_n, &q_nm1, &res, &dq, &src, &q_fort})
    for (const auto& a : *f) n += a.size() * sizeof(double);
  for (const auto* f : {&sx, &sy, &sz, &wf, &rad})
    for (const auto& a : *f) n += a.size() * sizeof(double);
  return n;
}

void Block::set_interior_nodes(const std::vector<Vec3>& nodes) {
  const std::size_t expect = std::size_t(ni + 1) * (nj + 1) * (nk + 1);
  if (nodes.size() != expect)
    throw InputError(fmt::format("fluid block '{}': expected {} nodes ({} x {} x {}), found {}",
                                 name, expect, ni + 1, nj + 1, nk + 1, nodes.size()));
  std::size_t n = 0;
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) x[node(i, j, k)] = nodes[n++];
}

}  // namespace flexfly::fluid
