// SuiteSparse CHOLMOD through Eigen's CholmodSupport: the lower triangle of the 5-point system, with
// every coupling of the grid stored (zeros included) so that the sparsity pattern, and with it the
// symbolic analysis, stays the same from step to step.
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <stdexcept>

#include "mesh/solvers.hpp"

namespace gs::mesh {

namespace {

class CholmodSolver final : public LinearSolver {
 public:
  [[nodiscard]] std::string_view name() const override { return "cholmod"; }
  [[nodiscard]] std::string describe() const override {
    return "CHOLMOD sparse Cholesky (symbolic analysis once per grid)";
  }

  SolveReport solve(const PoissonSystem& s, std::vector<double>& p) override {
    const Grid& g = s.grid;
    const auto n = static_cast<Eigen::Index>(g.cells());
    triplets_.clear();
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const auto c = static_cast<Eigen::Index>(g.cell(i, k));
        triplets_.emplace_back(c, c, s.diag[c]);
        if (const int e = g.column(i + 1); e >= 0 && e != i)
          add_lower(c, static_cast<Eigen::Index>(g.cell(e, k)), -s.east[c]);
        if (k + 1 < g.nz) add_lower(c, static_cast<Eigen::Index>(g.cell(i, k + 1)), -s.north[c]);
      }
    matrix_.resize(n, n);
    matrix_.setFromTriplets(triplets_.begin(), triplets_.end());
    const bool same_grid = analysed_ && g.nx == grid_.nx && g.nz == grid_.nz && g.periodic_x == grid_.periodic_x;
    if (!same_grid) {
      llt_.analyzePattern(matrix_);
      analysed_ = true;
      grid_ = g;
    }
    llt_.factorize(matrix_);
    if (llt_.info() != Eigen::Success)
      throw std::runtime_error("cholmod: the pressure matrix is not positive definite");
    const Eigen::Map<const Eigen::VectorXd> b(s.rhs.data(), n);
    Eigen::VectorXd x = llt_.solve(b);
    p.assign(x.data(), x.data() + n);
    return {1, relative_residual(s, p)};
  }

 private:
  void add_lower(Eigen::Index a, Eigen::Index b, double v) {
    triplets_.emplace_back(std::max(a, b), std::min(a, b), v);
  }
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
  bool analysed_ = false;
  Grid grid_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_cholmod_solver() { return std::make_unique<CholmodSolver>(); }

}  // namespace gs::mesh
