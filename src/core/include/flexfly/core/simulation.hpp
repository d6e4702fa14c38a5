#pragma once
// The one shape of every simulation (design notes 2): participants advanced by `step()`, and a
// schedule of observers that read the simulation after each step. A step computes; it never
// writes a file. Output (CSV rows, VTK, checkpoints, progress, averages) is an observer.
//
// A simulation type `Sim` provides
//   bool finished() const;   // the end of the run is reached
//   void step();             // one time step of the coupled algorithm
// and whatever read access its observers need.
#include <atomic>
#include <memory>
#include <vector>

namespace flexfly {

template <class Sim>
class Observer {
public:
  virtual ~Observer() = default;
  virtual void begin(const Sim&) {}          // before the first step (a restart: its state)
  virtual void after_step(const Sim&) = 0;   // after every step
  virtual void end(const Sim&) {}            // after the last step, or the one a stop ended
};

template <class Sim>
using Observers = std::vector<std::unique_ptr<Observer<Sim>>>;

// The time loop. Returns true when `stop` (set from a signal handler, say) ended the run
// before `finished()`: the step in progress completes and the observers see it and `end`.
template <class Sim>
bool run_simulation(Sim& sim, const Observers<Sim>& observers, const std::atomic<bool>* stop = nullptr) {
  for (const auto& o : observers) o->begin(sim);
  bool stopped = false;
  while (!sim.finished()) {
    sim.step();
    for (const auto& o : observers) o->after_step(sim);
    if (stop && stop->load()) {
      stopped = true;
      break;
    }
  }
  for (const auto& o : observers) o->end(sim);
  return stopped;
}

}  // namespace flexfly
