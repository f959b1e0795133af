// Least squares conformal maps (Levy et al. 2002) with two pinned boundary vertices, solved with Eigen.
// CGAL 5.5's LSCM_parameterizer_3 was tried first: on slices of the sphere fixture it returned one of its two
// pinned vertices far from all its neighbours (the pin did not act on the system), so the map is built here.
#include "robust/mesh/lscm.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <complex>
#include <cmath>
#include <numeric>

namespace gsm::mesh {
namespace {

double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

}  // namespace

Flattening flatten_lscm(const SliceMesh& mesh) {
  Flattening result;
  const int n = static_cast<int>(mesh.points.size());
  // Pins: two boundary vertices far apart (farthest from a boundary vertex, then farthest from that one).
  std::vector<char> on_boundary(n, 0);
  {
    std::vector<std::array<int, 2>> directed;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) directed.push_back({t[k], t[(k + 1) % 3]});
    std::sort(directed.begin(), directed.end());
    for (const auto& e : directed)
      if (!std::binary_search(directed.begin(), directed.end(), std::array<int, 2>{e[1], e[0]})) on_boundary[e[0]] = 1;
  }
  int a = -1;
  for (int v = 0; v < n && a < 0; ++v)
    if (on_boundary[v]) a = v;
  if (a < 0) {
    result.failure = "no boundary";
    return result;
  }
  auto farthest_from = [&](int from) {
    int best = from;
    for (int v = 0; v < n; ++v)
      if (on_boundary[v] && distance(mesh.points[v], mesh.points[from]) > distance(mesh.points[best], mesh.points[from])) best = v;
    return best;
  };
  a = farthest_from(a);
  const int b = farthest_from(a);
  const double span = distance(mesh.points[a], mesh.points[b]);
  if (a == b || !(span > 0)) {
    result.failure = "boundary has no extent";
    return result;
  }

  // Unknowns: (u, v) of every vertex but the pins, interleaved. Each triangle, in a local orthonormal frame,
  // contributes the complex equation sum_j W_j U_j = 0 (W_j: the opposite edge as a complex number,
  // divided by sqrt(2 area)), i.e. two real rows.
  std::vector<int> index(n, -1);
  int m = 0;
  for (int v = 0; v < n; ++v)
    if (v != a && v != b) index[v] = m++;
  const double pin_u[2] = {0.0, span};
  auto pin_of = [&](int v) { return v == a ? 0 : 1; };
  std::vector<Eigen::Triplet<double>> rows;
  std::vector<double> rhs;
  int row = 0;
  for (const auto& t : mesh.triangles) {
    const Point3 &p0 = mesh.points[t[0]], &p1 = mesh.points[t[1]], &p2 = mesh.points[t[2]];
    const Eigen::Vector3d e1(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]), e2(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
    const Eigen::Vector3d normal = e1.cross(e2);
    const double area2 = normal.norm();
    const double scale = std::max(e1.squaredNorm(), e2.squaredNorm());
    if (!(area2 > 1e-14 * scale)) continue;  // numerically flat sliver: no reliable angles to preserve
    const Eigen::Vector3d x = e1.normalized(), y = normal.normalized().cross(x);
    const double z[3][2] = {{0, 0}, {e1.dot(x), 0}, {e2.dot(x), e2.dot(y)}};
    const double w = 1 / std::sqrt(area2);
    double rhs_re = 0, rhs_im = 0;
    for (int j = 0; j < 3; ++j) {
      const double wr = (z[(j + 2) % 3][0] - z[(j + 1) % 3][0]) * w, wi = (z[(j + 2) % 3][1] - z[(j + 1) % 3][1]) * w;
      const int v = t[j];
      if (index[v] >= 0) {
        // (wr + i wi)(u + i v) = (wr u - wi v) + i (wi u + wr v)
        rows.emplace_back(row, 2 * index[v], wr);
        rows.emplace_back(row, 2 * index[v] + 1, -wi);
        rows.emplace_back(row + 1, 2 * index[v], wi);
        rows.emplace_back(row + 1, 2 * index[v] + 1, wr);
      } else {
        const double u = pin_u[pin_of(v)];  // pins have v = 0
        rhs_re -= wr * u;
        rhs_im -= wi * u;
      }
    }
    rhs.push_back(rhs_re);
    rhs.push_back(rhs_im);
    row += 2;
  }
  Eigen::SparseMatrix<double> A(row, 2 * m);
  A.setFromTriplets(rows.begin(), rows.end());
  const Eigen::Map<const Eigen::VectorXd> r(rhs.data(), row);
  const Eigen::SparseMatrix<double> N = A.transpose() * A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(N);
  if (solver.info() != Eigen::Success) {
    result.failure = "LSCM normal equations are singular";
    return result;
  }
  const Eigen::VectorXd x = solver.solve(A.transpose() * r);
  result.uv.resize(n);
  for (int v = 0; v < n; ++v)
    result.uv[v] = index[v] >= 0 ? Vec2{x[2 * index[v]], x[2 * index[v] + 1]} : Vec2{pin_u[pin_of(v)], 0.0};

  auto signed_area = [&](const std::array<int, 3>& t) {
    const auto &p = result.uv[t[0]], &q = result.uv[t[1]], &s = result.uv[t[2]];
    return 0.5 * ((q[0] - p[0]) * (s[1] - p[1]) - (q[1] - p[1]) * (s[0] - p[0]));
  };
  double area_uv = 0, area_3d = 0;
  for (const auto& t : mesh.triangles) {
    area_uv += signed_area(t);
    const Point3 &p0 = mesh.points[t[0]], &p1 = mesh.points[t[1]], &p2 = mesh.points[t[2]];
    const Eigen::Vector3d e1(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]), e2(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
    area_3d += 0.5 * e1.cross(e2).norm();
  }
  if (!(std::abs(area_uv) > 0) || !std::isfinite(area_uv)) {
    result.failure = "degenerate parameterization (zero total area)";
    result.uv.clear();
    return result;
  }
  // Conformal maps keep angles only: mirror to counter-clockwise and scale to the 3D area (mesh units).
  const double s = std::sqrt(area_3d / std::abs(area_uv));
  for (auto& q : result.uv) q = {area_uv < 0 ? -q[0] * s : q[0] * s, q[1] * s};
  for (const auto& t : mesh.triangles) result.flipped += signed_area(t) <= 0;
  return result;
}


namespace {

double cross2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(c, d, a), d2 = cross2(c, d, b), d3 = cross2(a, b, c), d4 = cross2(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r, double o) {  // r on segment pq, collinear
    return o == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

}  // namespace

bool polygon_is_simple(const std::vector<Vec2>& uv, const std::vector<int>& loop) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  // Sweep in x: edges sorted by their left end, each compared with the later ones that start before it ends.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto lo = [&](std::size_t e) { return std::min(uv[loop[e]][0], uv[loop[(e + 1) % n]][0]); };
  auto hi = [&](std::size_t e) { return std::max(uv[loop[e]][0], uv[loop[(e + 1) % n]][0]); };
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return lo(x) < lo(y); });
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t e = order[i];
    for (std::size_t j = i + 1; j < n && lo(order[j]) <= hi(e); ++j) {
      const std::size_t f = order[j];
      if (f == (e + 1) % n || e == (f + 1) % n) continue;  // adjacent edges share a vertex
      if (segments_meet(uv[loop[e]], uv[loop[(e + 1) % n]], uv[loop[f]], uv[loop[(f + 1) % n]])) return false;
    }
  }
  return true;
}

Flattening flatten_convex(const SliceMesh& mesh, const std::vector<std::vector<int>>& loops, const Flattening* lscm) {
  Flattening result;
  const int n = static_cast<int>(mesh.points.size());
  if (loops.empty()) {
    result.failure = "no boundary";
    return result;
  }
  auto loop_length = [&](const std::vector<int>& loop) {
    double s = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) s += distance(mesh.points[loop[i]], mesh.points[loop[(i + 1) % loop.size()]]);
    return s;
  };
  std::size_t outer = 0;
  for (std::size_t l = 1; l < loops.size(); ++l)
    if (loop_length(loops[l]) > loop_length(loops[outer])) outer = l;
  // The filled disk: real vertices, then one virtual vertex per hole; fan triangles close the holes.
  std::vector<Point3> points = mesh.points;
  std::vector<std::array<int, 3>> tris = mesh.triangles;
  const std::size_t real_tris = tris.size();
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (l == outer) continue;
    const auto& loop = loops[l];
    Point3 c{0, 0, 0};
    for (int v : loop)
      for (int k = 0; k < 3; ++k) c[k] += mesh.points[v][k] / loop.size();
    const int cv = static_cast<int>(points.size());
    points.push_back(c);
    for (std::size_t i = 0; i < loop.size(); ++i) tris.push_back({loop[(i + 1) % loop.size()], loop[i], cv});
  }
  const int total = static_cast<int>(points.size());
  const auto& ring = loops[outer];
  std::vector<int> index(total, -1);
  std::vector<Vec2> uv(total);
  const double L = loop_length(ring);
  if (!(L > 0)) {
    result.failure = "boundary has no extent";
    return result;
  }
  // Outer loop on a circle of area pi r^2 = 1, by arc length (blended with an even spacing so no two coincide).
  {
    double s = 0;
    const double r = 1 / std::sqrt(M_PI);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const double a = 2 * M_PI * (0.9 * s / L + 0.1 * double(i) / ring.size());
      uv[ring[i]] = {r * std::cos(a), r * std::sin(a)};
      index[ring[i]] = -2;
      s += distance(mesh.points[ring[i]], mesh.points[ring[(i + 1) % ring.size()]]);
    }
  }
  int m = 0;
  for (int v = 0; v < total; ++v)
    if (index[v] == -1) index[v] = m++;
  double mean_edge = 0;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) mean_edge += distance(points[t[k]], points[t[(k + 1) % 3]]) / (3.0 * tris.size());

  auto area_of = [&](const std::vector<Vec2>& q, const std::array<int, 3>& t) { return 0.5 * cross2(q[t[0]], q[t[1]], q[t[2]]); };
  auto solve = [&](bool mean_value, std::vector<Vec2>& q) {
    // Row i: sum_j w_ij (x_i - x_j) = 0, w_ij > 0; boundary neighbours move to the right-hand side.
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
    std::vector<double> diag(m, 0.0);
    auto add = [&](int i, int j, double w) {
      if (index[i] < 0) return;
      diag[index[i]] += w;
      if (index[j] >= 0) entries.emplace_back(index[i], index[j], -w);
      else rhs(index[i], 0) += w * uv[j][0], rhs(index[i], 1) += w * uv[j][1];
    };
    for (std::size_t f = 0; f < tris.size(); ++f) {
      const auto& t = tris[f];
      for (int k = 0; k < 3; ++k) {
        const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
        const Eigen::Vector3d a(points[j][0] - points[i][0], points[j][1] - points[i][1], points[j][2] - points[i][2]);
        const Eigen::Vector3d b(points[l][0] - points[i][0], points[l][1] - points[i][1], points[l][2] - points[i][2]);
        double wj = 1, wl = 1;
        if (mean_value) {
          // tan(alpha / 2) = |a x b| / (|a||b| + a.b), alpha the corner angle at i; each corner adds it over the
          // edge length to both of its edges (Floater's mean-value weights). Degenerate corners get the uniform
          // weight 1 / mean edge, also positive.
          const double tan_half = a.cross(b).norm() / (a.norm() * b.norm() + a.dot(b));
          const bool good = f < real_tris && std::isfinite(tan_half) && tan_half > 1e-8 && tan_half < 1e8 && a.norm() > 0 && b.norm() > 0;
          wj = good ? tan_half / a.norm() : 1 / mean_edge;
          wl = good ? tan_half / b.norm() : 1 / mean_edge;
        }
        add(i, j, wj);
        add(i, l, wl);
      }
    }
    for (int r = 0; r < m; ++r) entries.emplace_back(r, r, diag[r]);
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(entries.begin(), entries.end());
    // Divide each row by its diagonal (the weights of a vertex are only defined up to a factor).
    Eigen::VectorXd inv(m);
    for (int r = 0; r < m; ++r) inv[r] = 1 / diag[r];
    A = inv.asDiagonal() * A;
    rhs = inv.asDiagonal() * rhs;
    q = uv;
    if (m == 0) return true;
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) return false;
    const Eigen::MatrixXd x = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !x.allFinite()) return false;
    for (int v = 0; v < total; ++v)
      if (index[v] >= 0) q[v] = {x(index[v], 0), x(index[v], 1)};
    return true;
  };
  auto flips = [&](const std::vector<Vec2>& q) {
    std::size_t count = 0;
    for (const auto& t : tris) count += !(area_of(q, t) > 0);
    return count;
  };
  std::vector<Vec2> q;
  result.method = "mean_value";
  if (!solve(true, q) || flips(q) > 0) {
    result.method = "tutte";
    if (!solve(false, q)) {
      result.failure = "convex-combination system could not be solved";
      return result;
    }
  }

  // Towards the LSCM map while the filled disk stays injective.
  if (lscm && lscm->uv.size() == mesh.points.size()) {
    std::vector<Vec2> target(total);
    for (int v = 0; v < n; ++v) target[v] = lscm->uv[v];
    for (std::size_t l = 0, cv = n; l < loops.size(); ++l) {
      if (l == outer) continue;
      Vec2 c{0, 0};
      for (int v : loops[l]) c[0] += target[v][0] / loops[l].size(), c[1] += target[v][1] / loops[l].size();
      target[cv++] = c;
    }
    // Similarity z -> alpha z + beta (complex) taking the convex map closest to the LSCM one; then the LSCM map is
    // expressed in the convex map's frame by the inverse, so the blend starts exactly at the convex map.
    std::complex<double> zm{0, 0}, wm{0, 0};
    for (int v = 0; v < total; ++v) zm += std::complex<double>(q[v][0], q[v][1]), wm += std::complex<double>(target[v][0], target[v][1]);
    zm /= double(total), wm /= double(total);
    std::complex<double> num{0, 0};
    double den = 0;
    for (int v = 0; v < total; ++v) {
      const std::complex<double> z = std::complex<double>(q[v][0], q[v][1]) - zm, w = std::complex<double>(target[v][0], target[v][1]) - wm;
      num += std::conj(z) * w;
      den += std::norm(z);
    }
    const std::complex<double> alpha = den > 0 ? num / den : std::complex<double>(1, 0);
    if (std::abs(alpha) > 0 && std::isfinite(std::abs(alpha))) {
      for (auto& w : target) {
        const std::complex<double> z = (std::complex<double>(w[0], w[1]) - wm) / alpha + zm;
        w = {z.real(), z.imag()};
      }
      // Per triangle, 2 area(t) = c0 + c1 t + c2 t^2; the blend is safe below its smallest root in (0, 1].
      double t_max = 1;
      for (const auto& t : tris) {
        const Vec2 e1{q[t[1]][0] - q[t[0]][0], q[t[1]][1] - q[t[0]][1]}, e2{q[t[2]][0] - q[t[0]][0], q[t[2]][1] - q[t[0]][1]};
        const Vec2 d1{target[t[1]][0] - target[t[0]][0] - e1[0], target[t[1]][1] - target[t[0]][1] - e1[1]};
        const Vec2 d2{target[t[2]][0] - target[t[0]][0] - e2[0], target[t[2]][1] - target[t[0]][1] - e2[1]};
        auto cr = [](const Vec2& x, const Vec2& y) { return x[0] * y[1] - x[1] * y[0]; };
        const double c0 = cr(e1, e2), c1 = cr(e1, d2) + cr(d1, e2), c2 = cr(d1, d2);
        auto consider = [&](double r) {
          if (r > 0 && r < t_max) t_max = r;
        };
        if (std::abs(c2) < 1e-300) {
          if (c1 < 0) consider(-c0 / c1);
        } else {
          const double disc = c1 * c1 - 4 * c2 * c0;
          if (disc >= 0) {
            const double sq = std::sqrt(disc);
            const double r1 = (-c1 - std::copysign(sq, c1)) / 2;  // stable pair of roots
            if (r1 != 0) consider(c0 / r1), consider(r1 / c2);
          }
        }
      }
      for (double t = (t_max < 1 ? 0.75 * t_max : 1.0); t > 1.0 / 1024; t /= 2) {
        std::vector<Vec2> blend(total);
        for (int v = 0; v < total; ++v)
          blend[v] = {(1 - t) * q[v][0] + t * target[v][0], (1 - t) * q[v][1] + t * target[v][1]};
        if (flips(blend) == 0 && polygon_is_simple(blend, ring)) {
          q = std::move(blend);
          result.lscm_blend = t;
          break;
        }
      }
    }
  }

  // Same units as the mesh: scale to the 3D area of the real triangles.
  double area_uv = 0, area_3d = 0;
  for (std::size_t f = 0; f < real_tris; ++f) {
    area_uv += area_of(q, tris[f]);
    const auto& t = tris[f];
    const Eigen::Vector3d e1(points[t[1]][0] - points[t[0]][0], points[t[1]][1] - points[t[0]][1], points[t[1]][2] - points[t[0]][2]);
    const Eigen::Vector3d e2(points[t[2]][0] - points[t[0]][0], points[t[2]][1] - points[t[0]][1], points[t[2]][2] - points[t[0]][2]);
    area_3d += 0.5 * e1.cross(e2).norm();
  }
  if (!(area_uv > 0) || !(area_3d > 0)) {
    result.failure = "degenerate convex map (zero area)";
    return result;
  }
  const double s = std::sqrt(area_3d / area_uv);
  result.uv.resize(n);
  for (int v = 0; v < n; ++v) result.uv[v] = {q[v][0] * s, q[v][1] * s};
  for (std::size_t f = 0; f < real_tris; ++f) result.flipped += !(area_of(result.uv, tris[f]) > 0);
  return result;
}

}  // namespace gsm::mesh
