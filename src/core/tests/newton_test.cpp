#include <gtest/gtest.h>

#include <cmath>

#include "flexfly/core/newton.hpp"

using namespace flexfly;

namespace {

// Newton on x^2 = 2 from x = 1, counting what the driver calls.
struct Sqrt2 {
  double x = 1, r = 0;
  int assembled = 0, solved = 0;
  newton::Result run(const newton::Iterations& n, double tol) {
    return newton::iterate(
        n,
        [&](int) {
          r = x * x - 2;
          ++assembled;
        },
        [&](int) {
          return std::abs(r) <= tol ? newton::Verdict::converged : newton::Verdict::iterate;
        },
        [&](int) {
          ++solved;
          return -r / (2 * x);
        },
        [&](int, double dx) {
          x += dx;
          return newton::Verdict::iterate;
        });
  }
};

}  // namespace

TEST(Newton, ConvergesAndCountsFromFirst) {
  Sqrt2 a;
  const newton::Result ra = a.run({0, 20, false}, 1e-14);
  EXPECT_TRUE(ra.converged);
  EXPECT_NEAR(a.x, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(ra.iterations, a.solved);  // numbered from 0: the corrections
  Sqrt2 b;
  const newton::Result rb = b.run({1, 20, true}, 1e-14);
  EXPECT_EQ(rb.iterations, b.assembled);  // numbered from 1: the evaluations
  EXPECT_EQ(a.x, b.x);
}

TEST(Newton, LastIterationCorrectsOnlyWhenAsked) {
  Sqrt2 a, b;
  const newton::Result ra = a.run({0, 2, false}, 0);
  const newton::Result rb = b.run({0, 2, true}, 0);
  EXPECT_FALSE(ra.converged);
  EXPECT_FALSE(rb.converged);
  EXPECT_EQ(ra.iterations, 2);
  EXPECT_EQ(a.assembled, 3);
  EXPECT_EQ(a.solved, 2);
  EXPECT_EQ(b.solved, 3);
}

TEST(Newton, UpdateVerdictEndsTheLoop) {
  int calls = 0;
  const newton::Result r = newton::iterate(
      {1, 10, true}, [](int) {}, [](int) { return newton::Verdict::iterate; },
      [](int) { return 0.0; },
      [&](int it, double) {
        ++calls;
        return it == 3 ? newton::Verdict::failed : newton::Verdict::iterate;
      });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(calls, 3);
}
