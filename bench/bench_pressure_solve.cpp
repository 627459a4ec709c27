// Benchmark, not a test: the pressure solve of the incompressible scheme. Solves the manufactured
// strip of tests/manufactured_poisson.hpp (half of the cells fluid) on n x (n + 1) cells with each
// linear solver and prints the milliseconds per solve (best of --repeat, after one warm-up solve,
// which for CHOLMOD holds the symbolic analysis).
//
//   build/bench/bench_pressure_solve [--repeat 5]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "manufactured_poisson.hpp"
#include "mesh/linear_solver.hpp"

int main(int argc, char** argv) {
  int repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::stoi(argv[i + 1]);
  struct Variant {
    const char* solver;
    const char* options;
  };
  const Variant variants[] = {{"cholmod", ""}, {"petsc", ""}, {"petsc", "-pc_type gamg"}};
  std::printf("%-8s %-9s %-14s %10s %11s %10s\n", "cells", "fluid", "solver", "ms/solve", "iterations", "max error");
  for (const int n : {64, 128, 256}) {
    gs::testing::ManufacturedPoisson m(n);
    const std::size_t fluid = m.projection.fluid_cells();
    for (const Variant& v : variants) {
      const auto solver = gs::mesh::make_linear_solver(v.solver, v.options, true);
      std::vector<double> p;
      solver->solve(m.system, p);  // warm-up
      double best = 1e30;
      gs::mesh::SolveReport r;
      for (int k = 0; k < repeat; ++k) {
        p.assign(p.size(), 0.0);  // no head start from the previous solution
        const auto t0 = std::chrono::steady_clock::now();
        r = solver->solve(m.system, p);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      const std::string name = std::string(v.solver) + (v.options[0] ? " gamg" : (v.solver[0] == 'p' ? " hypre" : ""));
      std::printf("%-8zu %-9zu %-14s %10.2f %11d %10.2e\n", m.grid.cells(), fluid, name.c_str(), 1e3 * best,
                  r.iterations, m.max_error(p));
    }
  }
}
