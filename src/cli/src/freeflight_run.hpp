#pragma once
// `flexfly run` for a free-flight case (freeflight.enabled = true): coupling::run_free_flight
// with the case's body, wing, kinematics, aerodynamics and controller.
#include <memory>
#include <optional>
#include <string>

#include "flexfly/coupling/flight_checkpoint.hpp"
#include "flexfly/coupling/free_flight.hpp"
#include "flexfly/io/case.hpp"

namespace flexfly::cli {

bool is_free_flight_case(const io::Case& c);
// The parameters of the case; InputError (file, line, key) for cross-key errors.
coupling::FreeFlightParams free_flight_params(const io::Case& c);
// The case's aerodynamics (aero: quasi-steady, cfd with the [cfd] keys, none); `dir`: the run's
// output folder.
// `restart`: the checkpoint the run continues (freeflight.restart).
std::unique_ptr<coupling::FlightAerodynamics> case_flight_aerodynamics(
    const io::Case& c, const model::Planform& wing, const std::string& dir,
    const std::optional<coupling::FlightCheckpoint>& restart = std::nullopt);
// Runs the case into the output folder (file: the case file; output: --output). Returns 0, or
// 128 + the signal that stopped it.
int run_free_flight_case(const io::Case& c, const std::string& file, const std::string& output);

}  // namespace flexfly::cli
