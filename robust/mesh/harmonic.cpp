#include "robust/mesh/harmonic.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <cmath>
#include <stdexcept>

namespace gsm::mesh {
namespace {

// Gradients of the four barycentric coordinates of a tet, and its volume.
double barycentric_gradients(const TetMesh& mesh, const std::array<int, 4>& v, Eigen::Matrix<double, 4, 3>& G) {
  Eigen::Matrix3d E;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) E(c, k) = mesh.points[v[k + 1]][c] - mesh.points[v[0]][c];
  const Eigen::Matrix3d inv = E.inverse();  // row k = grad of barycentric k+1
  G.row(1) = inv.row(0);
  G.row(2) = inv.row(1);
  G.row(3) = inv.row(2);
  G.row(0) = -(inv.row(0) + inv.row(1) + inv.row(2));
  return E.determinant() / 6.0;
}

}  // namespace

std::vector<double> tet_gradient_norms(const TetMesh& mesh, const std::vector<double>& f) {
  std::vector<double> norms(mesh.tets.size());
  Eigen::Matrix<double, 4, 3> G;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    barycentric_gradients(mesh, v, G);
    const Eigen::Vector4d ft(f[v[0]], f[v[1]], f[v[2]], f[v[3]]);
    norms[t] = (G.transpose() * ft).norm();
  }
  return norms;
}

HarmonicResult solve_harmonic(const TetMesh& mesh, const std::vector<int>& zero_set, const std::vector<int>& one_set,
                              const HarmonicOptions& options) {
  const int n = static_cast<int>(mesh.points.size());
  // fixed[v]: -1 free, 0 or 1 Dirichlet value.
  std::vector<int> fixed(n, -1), free_index(n, -1);
  for (int v : zero_set) fixed[v] = 0;
  for (int v : one_set) fixed[v] = 1;
  int nfree = 0;
  for (int v = 0; v < n; ++v)
    if (fixed[v] < 0) free_index[v] = nfree++;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(mesh.tets.size() * 16);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nfree);
  Eigen::Matrix<double, 4, 3> G;
  for (const auto& v : mesh.tets) {
    const double vol = barycentric_gradients(mesh, v, G);
    const Eigen::Matrix4d Ke = vol * G * G.transpose();  // P1 stiffness = cotangent weights on tets
    for (int a = 0; a < 4; ++a) {
      const int i = free_index[v[a]];
      if (i < 0) continue;
      for (int b = 0; b < 4; ++b) {
        const int j = free_index[v[b]];
        if (j >= 0) triplets.emplace_back(i, j, Ke(a, b));
        else if (fixed[v[b]] == 1) rhs[i] -= Ke(a, b);
      }
    }
  }
  Eigen::SparseMatrix<double> K(nfree, nfree);
  K.setFromTriplets(triplets.begin(), triplets.end());

  HarmonicResult result;
  Eigen::VectorXd x;
  if (options.solver == Solver::cg) {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(options.tolerance);
    cg.setMaxIterations(std::max(1000, 4 * nfree));
    cg.compute(K);
    x = cg.solve(rhs);
    result.iterations = static_cast<int>(cg.iterations());
  } else {
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
    llt.compute(K);
    if (llt.info() != Eigen::Success) throw std::runtime_error("CHOLMOD factorization failed");
    x = llt.solve(rhs);
  }
  const double bnorm = rhs.norm();
  result.residual = bnorm > 0 ? (K * x - rhs).norm() / bnorm : (K * x - rhs).norm();

  result.values.assign(n, 0.0);
  result.min_free = 1, result.max_free = 0;
  for (int v = 0; v < n; ++v) {
    result.values[v] = fixed[v] >= 0 ? fixed[v] : x[free_index[v]];
    if (fixed[v] < 0) {
      result.min_free = std::min(result.min_free, result.values[v]);
      result.max_free = std::max(result.max_free, result.values[v]);
      if (result.values[v] < 0 || result.values[v] > 1) ++result.outside_range;
    }
  }
  // Strong maximum principle: a free vertex must have a neighbour above and one below (ties count as neither).
  std::vector<char> has_lower(n, 0), has_higher(n, 0);
  for (const auto& v : mesh.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        if (result.values[v[b]] < result.values[v[a]]) has_lower[v[a]] = 1;
        if (result.values[v[b]] > result.values[v[a]]) has_higher[v[a]] = 1;
      }
  for (int v = 0; v < n; ++v)
    if (fixed[v] < 0 && (!has_lower[v] || !has_higher[v])) ++result.interior_extrema;
  return result;
}

}  // namespace gsm::mesh
