#pragma once
// The one conversion between SI and the fluid solver's non-dimensional units (design notes 3):
// length c_m, velocity U_ref, density rho, time c_m / U_ref, pressure rho U_ref^2.

namespace flexfly {

struct Scales {
  double length = 1;     // m
  double velocity = 1;   // m/s
  double density = 1;    // kg/m^3
  double viscosity = 1;  // kinematic, m^2/s

  double time() const { return length / velocity; }                    // s
  double pressure() const { return density * velocity * velocity; }    // Pa
  double force() const { return pressure() * length * length; }        // N
  double moment() const { return force() * length; }                   // N m
  double power() const { return force() * velocity; }                  // W
  double reynolds() const { return velocity * length / viscosity; }
};

// Throws InputError naming the offending quantity when a scale is not positive and finite.
void validate(const Scales& s);

}  // namespace flexfly
