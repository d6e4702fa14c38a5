#pragma once
// Progress and time left of a simulation, as an observer (core/simulation.hpp): `measure` says
// how far the run is (in the units of Progress's total) and what to show beside the bar.
#include <functional>
#include <string>
#include <utility>

#include "flexfly/core/progress.hpp"
#include "flexfly/core/simulation.hpp"

namespace flexfly {

template <class Sim>
class ProgressObserver : public Observer<Sim> {
public:
  using Measure = std::function<std::pair<double, std::string>(const Sim&)>;
  // `total` and `begin` as for Progress (begin: what a restarted run had done already).
  ProgressObserver(std::string label, double total, double begin, Measure measure)
      : progress_(std::move(label), total, true, begin), measure_(std::move(measure)) {}
  void after_step(const Sim& sim) override {
    const auto [done, extra] = measure_(sim);
    progress_.update(done, extra);
  }
  void end(const Sim&) override { progress_.finish(); }

private:
  Progress progress_;
  Measure measure_;
};

}  // namespace flexfly
