#pragma once
// The slicing options `gsm slices` and `gsm run` share: the mesh, its pins, the spacing, TetGen, the solver and the
// curve fit, declared once so the two commands cannot drift apart.
#include <CLI/CLI.hpp>
#include <string>

namespace gsm::mesh {
struct SlicesOptions;
}

namespace gsm::cli {

// `solver` receives "cg" or "cholmod"; apply_solver sets it in the options after parsing.
void add_slicing_options(CLI::App& sub, mesh::SlicesOptions& options, std::string& solver);
void apply_solver(mesh::SlicesOptions& options, const std::string& solver);

}  // namespace gsm::cli
