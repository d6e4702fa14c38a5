#pragma once
// Keys of the free-flight case ([freeflight]): the hawkmoth body (beam/) flying with
// quasi-steady wings and the PD controller (coupling/free_flight.hpp).
#include "flexfly/io/schema.hpp"

namespace flexfly::cli {

void add_freeflight_keys(io::Schema& s);

}  // namespace flexfly::cli
