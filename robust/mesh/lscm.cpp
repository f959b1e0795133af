// Least squares conformal maps (Levy et al. 2002) with two pinned boundary vertices, solved with Eigen.
// CGAL 5.5's LSCM_parameterizer_3 was tried first: on slices of the sphere fixture it returned one of its two
// pinned vertices far from all its neighbours (the pin did not act on the system), so the map is built here.
#include "robust/mesh/lscm.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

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
    result.uv[v] = index[v] >= 0 ? Point2{x[2 * index[v]], x[2 * index[v] + 1]} : Point2{pin_u[pin_of(v)], 0.0};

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

}  // namespace gsm::mesh
