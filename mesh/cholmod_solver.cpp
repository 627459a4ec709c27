// SuiteSparse CHOLMOD through Eigen's CholmodSupport, on the active unknowns only (the fluid cells of
// the projection). The symbolic analysis (ordering and elimination tree) is redone only when the set
// of active cells, and with it the sparsity pattern, changes; the numeric factorisation every solve.
// Simplicial LL^T: on these 2D 5-point matrices it is 2 to 3 times faster than the supernodal one
// with Debian's reference BLAS (docs/performance.md).
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <stdexcept>

#include "mesh/solvers.hpp"

namespace gs::mesh {

namespace {

class CholmodSolver final : public LinearSolver {
 public:
  CholmodSolver() { llt_.setMode(Eigen::CholmodSimplicialLLt); }
  [[nodiscard]] std::string_view name() const override { return "cholmod"; }
  [[nodiscard]] std::string describe() const override {
    return "CHOLMOD simplicial Cholesky (symbolic analysis when the fluid cells change)";
  }
  [[nodiscard]] std::size_t analyses() const { return analyses_; }

  SolveReport solve(const PoissonSystem& s, std::vector<double>& p) override {
    const Grid& g = s.grid;
    const std::size_t cells = g.cells();
    const bool same_pattern = analyses_ > 0 && s.active == active_ && g.nx == grid_.nx && g.nz == grid_.nz &&
                              g.periodic_x == grid_.periodic_x && g.periodic_z == grid_.periodic_z;
    if (!same_pattern) {
      active_ = s.active;
      grid_ = g;
      index_.assign(cells, -1);
      Eigen::Index n = 0;
      for (std::size_t c = 0; c < cells; ++c)
        if (s.active[c]) index_[c] = n++;
      unknowns_ = n;
    }
    triplets_.clear();
    b_.resize(unknowns_);
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.cell(i, k);
        const Eigen::Index r = index_[c];
        if (r < 0) continue;
        triplets_.emplace_back(r, r, s.diag[c]);
        b_[r] = s.rhs[c];
        if (const int e = g.column(i + 1); e >= 0 && e != i) add_lower(r, index_[g.cell(e, k)], -s.east[c]);
        if (const int n = g.row(k + 1); n >= 0 && n != k) add_lower(r, index_[g.cell(i, n)], -s.north[c]);
      }
    matrix_.resize(unknowns_, unknowns_);
    matrix_.setFromTriplets(triplets_.begin(), triplets_.end());
    if (!same_pattern) {
      llt_.analyzePattern(matrix_);
      ++analyses_;
    }
    p.resize(cells);
    for (std::size_t c = 0; c < cells; ++c)
      if (index_[c] < 0) p[c] = s.diag[c] != 0.0 ? s.rhs[c] / s.diag[c] : 0.0;
    if (unknowns_ == 0) return {1, relative_residual(s, p)};
    llt_.factorize(matrix_);
    if (llt_.info() != Eigen::Success)
      throw std::runtime_error("cholmod: the pressure matrix is not positive definite");
    x_ = llt_.solve(b_);
    for (std::size_t c = 0; c < cells; ++c)
      if (index_[c] >= 0) p[c] = x_[index_[c]];
    return {1, relative_residual(s, p)};
  }

 private:
  // A coupling between two active unknowns, stored in the lower triangle (an inactive partner has
  // no coupling to store).
  void add_lower(Eigen::Index a, Eigen::Index b, double v) {
    if (b < 0) return;
    triplets_.emplace_back(std::max(a, b), std::min(a, b), v);
  }
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::VectorXd b_, x_;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
  std::vector<unsigned char> active_;
  std::vector<Eigen::Index> index_;
  Eigen::Index unknowns_ = 0;
  std::size_t analyses_ = 0;
  Grid grid_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_cholmod_solver() { return std::make_unique<CholmodSolver>(); }

}  // namespace gs::mesh
