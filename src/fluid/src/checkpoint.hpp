#pragma once
// Binary checkpoint of the solver state: everything a restarted run needs to continue
// bit for bit (node levels n+1 and n, volumes, pressure, velocity levels n+1 and n), with the
// settings that define the discretisation, a fingerprint of every block's grid and a checksum.
#include <string>
#include <vector>

#include "flexfly/fluid/block.hpp"

namespace flexfly::fluid {

// last_good: write the state at the start of the step in progress (levels n and n-1), the
// one to keep when the step diverged.
// dt_last: the length of the step between the two levels written (the BDF2 step ratio).
void write_checkpoint_file(const std::string& path, const std::vector<Block>& blocks, const FluidSettings& s,
                           double time, int step, double dt_last, bool last_good);
// Throws InputError naming the file and what differs when it is not a checkpoint of these blocks
// and settings: damaged (checksum), another grid (fingerprint), another discretisation (the
// setting named), non-finite state or time. dt_last is 0 from files written before it was
// recorded (read: a constant step).
void read_checkpoint_file(const std::string& path, std::vector<Block>& blocks, const FluidSettings& s,
                          double& time, int& step, double& dt_last);

}  // namespace flexfly::fluid
