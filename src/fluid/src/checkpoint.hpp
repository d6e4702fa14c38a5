#pragma once
// Binary checkpoint of the solver state: everything a restarted run needs to continue
// bit for bit (node levels n+1 and n, volumes, pressure, velocity levels n+1 and n).
#include <string>
#include <vector>

#include "flexfly/fluid/block.hpp"

namespace flexfly::fluid {

// last_good: write the state at the start of the step in progress (levels n and n-1), the
// one to keep when the step diverged.
// dt_last: the length of the step between the two levels written (the BDF2 step ratio).
void write_checkpoint_file(const std::string& path, const std::vector<Block>& blocks, double time, int step,
                           double dt_last, bool last_good);
// Throws InputError naming the file when it is not a checkpoint of these blocks. dt_last is 0
// from files written before it was recorded (read: a constant step).
void read_checkpoint_file(const std::string& path, std::vector<Block>& blocks, double& time, int& step,
                          double& dt_last);

}  // namespace flexfly::fluid
