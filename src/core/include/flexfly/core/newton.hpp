#pragma once
// One Newton-Raphson iteration for every solver. The solver brings the physics as callables
// (assemble the residual and its tangent, test convergence, solve for the correction, apply it);
// the driver brings the sequence, the iteration count and the verdict. It lives below the solvers
// so that they share it without knowing each other.
namespace flexfly::newton {

// What a convergence test, or the update after a correction, decides.
enum class Verdict { iterate, converged, failed };

struct Iterations {
  int first = 0;  // number of the first iteration (0: count the corrections, 1: the evaluations)
  int last = 0;   // number of the last iteration
  // Whether the last iteration still solves and applies a correction (which may converge by its
  // size); otherwise the last iteration only evaluates and tests.
  bool correct_last = false;
};

struct Result {
  int iterations = 0;  // number of the iteration that ended the loop (`last` when it failed)
  bool converged = false;
};

// For it = first..last: assemble(it); test(it) -> Verdict; then, unless it ends the loop,
// update(it, solve(it)) -> Verdict. The callables share the solver's state by capture; a
// callable may throw to stop with a message of its own.
template <class Assemble, class Test, class Solve, class Update>
Result iterate(const Iterations& n, Assemble&& assemble, Test&& test, Solve&& solve,
               Update&& update) {
  for (int it = n.first; it <= n.last; ++it) {
    assemble(it);
    const Verdict tested = test(it);
    if (tested != Verdict::iterate) return {it, tested == Verdict::converged};
    if (it == n.last && !n.correct_last) break;
    const Verdict updated = update(it, solve(it));
    if (updated != Verdict::iterate) return {it, updated == Verdict::converged};
  }
  return {n.last, false};
}

}  // namespace flexfly::newton
