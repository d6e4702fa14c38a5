#include "flexfly/model/wing_mesh.hpp"

#include <fmt/format.h>
#include <numbers>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::model {
namespace {

double cross2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (c - a).x() * (b - a).y();
}

// A closed polygon with its edges sorted into horizontal bands, for fast point-in-polygon and
// near-boundary tests (each query looks only at the edges of the bands it touches).
class PolygonIndex {
public:
  PolygonIndex(const std::vector<Vec2>& poly, double band) : poly_(poly) {
    ymin_ = 1e300;
    double ymax = -1e300;
    for (const Vec2& v : poly) {
      ymin_ = std::min(ymin_, v.y());
      ymax = std::max(ymax, v.y());
    }
    h_ = band;
    bands_.resize(static_cast<std::size_t>((ymax - ymin_) / h_) + 2);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
      for (std::size_t k = band_of(std::min(a.y(), b.y())); k <= band_of(std::max(a.y(), b.y()));
           ++k)
        bands_[k].push_back(i);
    }
  }
  bool inside(const Vec2& p) const {
    bool in = false;
    for (std::size_t i : bands_[band_of(p.y())]) {
      const Vec2 &a = poly_[i], &b = poly_[(i + 1) % poly_.size()];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
        in = !in;
    }
    return in;
  }
  // Is the boundary closer to p than d?
  bool near(const Vec2& p, double d) const {
    for (std::size_t k = band_of(p.y() - d); k <= band_of(p.y() + d); ++k)
      for (std::size_t i : bands_[k]) {
        const Vec2 &a = poly_[i], &b = poly_[(i + 1) % poly_.size()];
        const Vec2 ab = b - a;
        const double t =
            std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        if ((a + t * ab - p).norm() < d) return true;
      }
    return false;
  }

private:
  std::size_t band_of(double y) const {
    const double k = std::floor((y - ymin_) / h_);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(bands_.size() - 1)));
  }
  const std::vector<Vec2>& poly_;
  double ymin_ = 0, h_ = 1;
  std::vector<std::vector<std::size_t>> bands_;
};

// Envelope outline: trailing edge root -> tip, leading edge tip -> root, at stations clustered
// toward the rounded ends, plus the outline's extreme points.
std::vector<Vec2> envelope(const Planform& p, int stations) {
  Vec2 root = p.outline().front(), tip = root;
  for (const Vec2& v : p.outline()) {
    if (v.x() < root.x()) root = v;
    if (v.x() > tip.x()) tip = v;
  }
  std::vector<Vec2> te, le;
  for (int i = 1; i < stations; ++i) {
    const double s = 0.5 * (1 - std::cos(std::numbers::pi * i / stations));
    const ChordStation c = p.station(root.x() + s * (tip.x() - root.x()));
    if (c.intervals == 0) continue;
    te.emplace_back(c.x, c.trailing);
    le.emplace_back(c.x, c.leading);
  }
  std::vector<Vec2> out{root};
  out.insert(out.end(), te.begin(), te.end());
  out.push_back(tip);
  out.insert(out.end(), le.rbegin(), le.rend());
  return out;
}

// Points at spacing close to h along the closed polygon (corners of the polygon kept when sharp).
std::vector<Vec2> resample(const std::vector<Vec2>& poly, double h) {
  const std::size_t n = poly.size();
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s[i + 1] = s[i] + (poly[(i + 1) % n] - poly[i]).norm();
  const int m = std::max(8, static_cast<int>(std::lround(s[n] / h)));
  std::vector<Vec2> out;
  std::size_t k = 0;
  for (int j = 0; j < m; ++j) {
    const double sj = s[n] * j / m;
    while (k + 1 < n && s[k + 1] <= sj) ++k;
    const double t = (sj - s[k]) / std::max(s[k + 1] - s[k], 1e-300);
    out.push_back(poly[k] + t * (poly[(k + 1) % n] - poly[k]));
  }
  return out;
}

struct Tri {
  std::array<int, 3> v;
  Vec2 c;
  double r2;
  bool alive;
};

Tri make_tri(const std::vector<Vec2>& P, int a, int b, int c) {
  if (cross2(P[a], P[b], P[c]) < 0) std::swap(b, c);
  const Vec2 &A = P[a], &B = P[b], &C = P[c];
  const double d = 2 * (A.x() * (B.y() - C.y()) + B.x() * (C.y() - A.y()) + C.x() * (A.y() - B.y()));
  const double a2 = A.squaredNorm(), b2 = B.squaredNorm(), c2 = C.squaredNorm();
  const Vec2 cc((a2 * (B.y() - C.y()) + b2 * (C.y() - A.y()) + c2 * (A.y() - B.y())) / d,
                (a2 * (C.x() - B.x()) + b2 * (A.x() - C.x()) + c2 * (B.x() - A.x())) / d);
  return {{a, b, c}, cc, (cc - A).squaredNorm(), true};
}

// Bowyer-Watson Delaunay triangulation of P (the last three points form a super-triangle):
// each point is located by a walk from the last new triangle, its cavity (triangles whose
// circumcircle holds it) grown through neighbours, and re-filled with a fan.
std::vector<std::array<int, 3>> delaunay(const std::vector<Vec2>& P, int n_real) {
  std::vector<Tri> tris{make_tri(P, n_real, n_real + 1, n_real + 2)};
  std::unordered_map<std::uint64_t, int> owner;  // directed edge (u, v) -> triangle
  auto key = [](int u, int v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
           static_cast<std::uint32_t>(v);
  };
  auto add = [&](const Tri& t) {
    const int id = static_cast<int>(tris.size());
    tris.push_back(t);
    for (int e = 0; e < 3; ++e) owner[key(t.v[e], t.v[(e + 1) % 3])] = id;
    return id;
  };
  auto across = [&](int u, int v) {  // triangle on the other side of edge (u, v)
    const auto it = owner.find(key(v, u));
    return it == owner.end() ? -1 : it->second;
  };
  for (int e = 0; e < 3; ++e) owner[key(tris[0].v[e], tris[0].v[(e + 1) % 3])] = 0;
  std::vector<int> mark(1, -1), bad, stack;
  std::vector<std::array<int, 2>> rim;
  int last = 0;
  for (int i = 0; i < n_real; ++i) {
    const Vec2& p = P[i];
    // Walk toward p.
    int t = last;
    for (std::size_t step = 0; step < tris.size() + 3; ++step) {
      int next = -1;
      for (int e = 0; e < 3 && next < 0; ++e) {
        const int u = tris[t].v[e], v = tris[t].v[(e + 1) % 3];
        if (cross2(P[u], P[v], p) < 0) next = across(u, v);
      }
      if (next < 0) break;
      t = next;
    }
    if ((p - tris[t].c).squaredNorm() >= tris[t].r2)
      throw SolverError(fmt::format("wing mesh: Delaunay point location failed at point {}", i));
    mark.resize(tris.size(), -1);
    bad.clear();
    stack.assign(1, t);
    mark[t] = i;
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      bad.push_back(b);
      for (int e = 0; e < 3; ++e) {
        const int nb = across(tris[b].v[e], tris[b].v[(e + 1) % 3]);
        if (nb >= 0 && mark[nb] != i && (p - tris[nb].c).squaredNorm() < tris[nb].r2) {
          mark[nb] = i;
          stack.push_back(nb);
        }
      }
    }
    rim.clear();
    for (int b : bad)
      for (int e = 0; e < 3; ++e) {
        const int u = tris[b].v[e], v = tris[b].v[(e + 1) % 3];
        const int nb = across(u, v);
        if (nb < 0 || mark[nb] != i) rim.push_back({u, v});
      }
    for (int b : bad) {
      tris[b].alive = false;
      for (int e = 0; e < 3; ++e) owner.erase(key(tris[b].v[e], tris[b].v[(e + 1) % 3]));
    }
    for (const auto& r : rim) last = add(make_tri(P, r[0], r[1], i));
  }
  std::vector<std::array<int, 3>> out;
  for (const Tri& t : tris)
    if (t.alive && t.v[0] < n_real && t.v[1] < n_real && t.v[2] < n_real) out.push_back(t.v);
  return out;
}

// Interior points on a triangular lattice (rows h sqrt(3)/2 apart, every other row shifted by
// h/2) inside the outline and clear of it; returns the envelope's y range through ymin, ymax.
void add_lattice_points(const Planform& p, const std::vector<Vec2>& env, const PolygonIndex& index, double h,
                        std::vector<Vec2>& P, double& ymin, double& ymax) {
  ymin = 1e300;
  ymax = -1e300;
  for (const Vec2& v : env) {
    ymin = std::min(ymin, v.y());
    ymax = std::max(ymax, v.y());
  }
  const double dy = h * std::sqrt(3.0) / 2;
  for (int r = 0; ymin + r * dy <= ymax; ++r) {
    const double y = ymin + r * dy;
    for (double x = p.x_min() + (r % 2 ? 0.5 * h : 0.0); x <= p.x_max(); x += h) {
      const Vec2 q(x, y);
      if (index.inside(q) && !index.near(q, 0.5 * h)) P.push_back(q);
    }
  }
}

// Triangles whose centroid lies inside the outline, except flat slivers made of three outline
// points (a Delaunay artefact where the outline is nearly straight: they cover no area and would
// spoil the shell elements). `nb`: the outline points come first.
std::vector<std::array<int, 3>> inside_triangles(const std::vector<std::array<int, 3>>& tris,
                                                 const std::vector<Vec2>& P, const PolygonIndex& index, int nb) {
  std::vector<std::array<int, 3>> kept;
  for (const auto& t : tris) {
    if (!index.inside((P[t[0]] + P[t[1]] + P[t[2]]) / 3.0)) continue;
    if (t[0] < nb && t[1] < nb && t[2] < nb) {
      const double longest = std::max({(P[t[0]] - P[t[1]]).norm(), (P[t[1]] - P[t[2]]).norm(),
                                       (P[t[2]] - P[t[0]]).norm()});
      if (cross2(P[t[0]], P[t[1]], P[t[2]]) < 0.05 * longest * longest) continue;
    }
    kept.push_back(t);
  }
  return kept;
}

// Laplacian smoothing of the interior points (nb .. n-1); a sweep that would invert a triangle
// is undone.
void smooth(std::vector<Vec2>& P, const std::vector<std::array<int, 3>>& kept, int nb, int n, int sweeps) {
  std::vector<std::vector<int>> nb_of(static_cast<std::size_t>(n));
  for (const auto& t : kept)
    for (int e = 0; e < 3; ++e) {
      nb_of[t[e]].push_back(t[(e + 1) % 3]);
      nb_of[t[e]].push_back(t[(e + 2) % 3]);
    }
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::vector<Vec2> Q(P.begin(), P.begin() + n);
    for (int i = nb; i < n; ++i) {
      if (nb_of[i].empty()) continue;
      Vec2 s = Vec2::Zero();
      for (int j : nb_of[i]) s += P[j];
      Q[i] = s / static_cast<double>(nb_of[i].size());
    }
    bool ok = true;
    for (const auto& t : kept) ok = ok && cross2(Q[t[0]], Q[t[1]], Q[t[2]]) > 0;
    if (!ok) break;
    std::copy(Q.begin(), Q.end(), P.begin());
  }
}

// The mesh of the points that the triangles use (lattice points cut off by the centroid test
// are dropped), renumbered; `id` maps the old numbers to the new (-1: dropped).
WingMesh renumbered(const std::vector<Vec2>& P, const std::vector<std::array<int, 3>>& kept, int nb, int n,
                    std::vector<int>& id) {
  id.assign(static_cast<std::size_t>(n), -1);
  WingMesh m;
  for (const auto& t : kept)
    for (int v : t)
      if (id[v] < 0) {
        id[v] = static_cast<int>(m.points.size());
        m.points.emplace_back(P[v].x(), P[v].y(), 0.0);
        m.boundary.push_back(v < nb ? 1 : 0);
      }
  for (const auto& t : kept) m.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});
  return m;
}

// Outline segments must be triangle edges: the number of those that are not.
int open_outline_edges(const WingMesh& m, const std::vector<int>& id, int nb) {
  std::map<std::pair<int, int>, int> edge_count;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
  int open = 0;
  for (int i = 0; i < nb; ++i) {
    const int a = id[i], b = id[(i + 1) % nb];
    if (a < 0 || b < 0 || !edge_count.count({std::min(a, b), std::max(a, b)})) ++open;
  }
  return open;
}

}  // namespace

WingMesh mesh_planform(const Planform& p, const WingMeshOptions& o) {
  if (o.span_intervals < 2 || o.span_intervals > 1000)
    throw InputError(fmt::format("wing mesh: span_intervals must be in [2, 1000], found {}",
                                 o.span_intervals));
  if (o.smoothing_sweeps < 0 || o.smoothing_sweeps > 100)
    throw InputError(fmt::format("wing mesh: smoothing_sweeps must be in [0, 100], found {}",
                                 o.smoothing_sweeps));
  const double h = (p.x_max() - p.x_min()) / o.span_intervals;
  const std::vector<Vec2> env = envelope(p, std::max(400, 8 * o.span_intervals));
  const PolygonIndex index(env, h);
  std::vector<Vec2> P = resample(env, h);  // the outline points first
  const int nb = static_cast<int>(P.size());
  double ymin, ymax;
  add_lattice_points(p, env, index, h, P, ymin, ymax);
  const int n = static_cast<int>(P.size());
  // Super-triangle around everything.
  const Vec2 mid(0.5 * (p.x_min() + p.x_max()), 0.5 * (ymin + ymax));
  const double big = 20 * std::max(p.x_max() - p.x_min(), ymax - ymin);
  P.push_back(mid + Vec2(-big, -big));
  P.push_back(mid + Vec2(big, -big));
  P.push_back(mid + Vec2(0, big));
  const std::vector<std::array<int, 3>> kept = inside_triangles(delaunay(P, n), P, index, nb);
  if (kept.empty()) throw SolverError("wing mesh: triangulation of the outline is empty");
  smooth(P, kept, nb, n, o.smoothing_sweeps);
  std::vector<int> id;
  WingMesh m = renumbered(P, kept, nb, n, id);
  m.area_target = std::abs(polygon_area(env));
  m.open_boundary_edges = open_outline_edges(m, id, nb);
  return m;
}

MeshQuality mesh_quality(const WingMesh& m) {
  MeshQuality q;
  q.min_angle_deg = 180;
  q.triangles = static_cast<int>(m.triangles.size());
  q.points = static_cast<int>(m.points.size());
  q.open_boundary_edges = m.open_boundary_edges;
  for (const auto& t : m.triangles) {
    const Vec3& a = m.points[t[0]];
    const Vec3& b = m.points[t[1]];
    const Vec3& c = m.points[t[2]];
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double area = 0.5 * (b - a).cross(c - a).z();
    q.area += area;
    const double inradius = area / (0.5 * (la + lb + lc));
    q.max_aspect = std::max(q.max_aspect, std::max({la, lb, lc}) / (2 * std::sqrt(3.0) * inradius));
    auto angle = [](double opp, double u, double v) {
      return std::acos(std::clamp((u * u + v * v - opp * opp) / (2 * u * v), -1.0, 1.0));
    };
    q.min_angle_deg = std::min({q.min_angle_deg, angle(la, lb, lc) / kDeg,
                                angle(lb, la, lc) / kDeg, angle(lc, la, lb) / kDeg});
  }
  return q;
}

}  // namespace flexfly::model
