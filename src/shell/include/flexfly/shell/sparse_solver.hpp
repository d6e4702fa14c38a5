#pragma once
// Sparse direct solver: CHOLMOD supernodal Cholesky for symmetric positive definite systems,
// UMFPACK LU otherwise (and as the fallback when Cholesky finds the matrix indefinite).
#include <memory>

#include "flexfly/shell/model.hpp"

namespace flexfly::shell {

class SparseSolver {
public:
  explicit SparseSolver(bool symmetric);
  ~SparseSolver();
  SparseSolver(SparseSolver&&) noexcept;
  SparseSolver& operator=(SparseSolver&&) noexcept;

  // Throws SolverError naming `what` if the matrix is singular.
  void factorize(const SpMat& a, const char* what = "shell system");
  VecX solve(const VecX& b) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexfly::shell
