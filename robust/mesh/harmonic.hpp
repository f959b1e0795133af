#pragma once
// P1 finite-element harmonic function on a tet mesh with Dirichlet values 0 and 1 (paper Sec. 4).
#include <string>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

enum class Solver { cg, cholmod };

struct HarmonicOptions {
  Solver solver = Solver::cg;
  double tolerance = 1e-10;  // relative residual for CG
};

struct HarmonicResult {
  std::vector<double> values;           // one per tet-mesh vertex; exactly 0 / 1 on the constraint sets
  double residual = 0;                  // ||K_FF f_F + K_FB f_B|| / ||K_FB f_B|| over free vertices
  int iterations = 0;                   // CG iterations (0 for CHOLMOD)
  double min_free = 0, max_free = 0;    // range over free vertices
  std::size_t outside_range = 0;        // free vertices outside [0, 1] (weak maximum principle violations)
  std::size_t interior_extrema = 0;     // free vertices that are strict local extrema among their neighbours
};

// zero_set / one_set: vertex ids, disjoint and non-empty (checked by the caller; see slices.hpp).
HarmonicResult solve_harmonic(const TetMesh& mesh, const std::vector<int>& zero_set, const std::vector<int>& one_set,
                              const HarmonicOptions& options);

// |grad f| per tet for the piecewise linear f.
std::vector<double> tet_gradient_norms(const TetMesh& mesh, const std::vector<double>& f);

}  // namespace gsm::mesh
