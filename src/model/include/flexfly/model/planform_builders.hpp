#pragma once
// The ways to make a wing planform (design notes 3): a polar Fourier outline, an outline
// point list, Ellington's beta-distribution planform, and an ellipse (for verification).
// Every builder scales the shape to the case's wing length R and mean chord c_m: the span
// (base to tip, along x') to R, the chord affinely (y' multiplied by one factor) so that the
// area is c_m * R. Base at the origin; r1, r2, r3 do not change under this scaling.
#include <string>
#include <vector>

#include "flexfly/model/fourier_outline.hpp"
#include "flexfly/model/planform.hpp"

namespace flexfly::model {

struct PlanformScale {
  double R = 0.0505;     // wing length (m), > 0; default: thesis ch. 2 revolving wing, 5.05 cm
  double c_m = 0.0183;   // mean chord S/R (m), > 0; default: thesis ch. 2, 1.83 cm
};

// Polar Fourier outline -> wing frame: x' = s_span * y_file (base y_file = 0 at the origin,
// s_span = R / max y_file), y' = s_chord * x_file (the leading edge, +x_file, goes to +y';
// x_file = 0, the file's pivot line, becomes the span axis x'). Sampled at `points` angles
// (>= 64, default 8192; polygon moments differ from the smooth curve's by O(points^-2), about
// 1e-7 relative at the default).
Planform make_fourier_planform(const FourierOutline& f, const PlanformScale& scale,
                               int points = 8192);

// Outline point list (a closed polygon, first point not repeated, either orientation), in the
// wing-frame convention: x = spanwise from the base (x = 0 is the pivot), y = chordwise with the
// leading edge at +y, any length unit. Scaled: x' = x * R / max x, y' = y * s with s chosen so
// that the area is c_m R. Throws InputError with `source` (file name) in the message if there
// are fewer than 3 points, the area is zero, or max x <= 0.
Planform make_polygon_planform(const std::vector<Vec2>& points, const PlanformScale& scale,
                               const std::string& source = "outline");

// Ellington (1984, "The aerodynamics of hovering insect flight. II. Morphological parameters",
// Phil. Trans. R. Soc. Lond. B 305, 17-40) beta-distribution chord:
//   c(r) = c_m * rh^(p-1) (1-rh)^(q-1) / B(p, q),  rh = r/R,
//   p = r1 [r1 (1 - r1) / (r2^2 - r1^2) - 1],   q = (1 - r1) [r1 (1 - r1) / (r2^2 - r1^2) - 1],
// with r2 = 0.929 r1^0.732 (Ellington's empirical relation) unless r2_hat is given.
struct BetaPlanformParams {
  double r1_hat = 0.436;  // non-dimensional radius of the first moment, in (0, 1); default
                          // the hawkmoth outline's value (data/hawkmoth_wing.toml)
  double r2_hat = 0;      // second-moment radius, in (r1_hat, sqrt(r1_hat)); 0 = Ellington's
                          // relation r2 = 0.929 r1^0.732
  double leading_edge = 0.25;  // y' of the straight leading edge, in mean chords (any real;
                               // 0 puts the leading edge on the span axis)
};
struct BetaShape {  // the distribution's parameters and exact moments
  double p = 0, q = 0, r1 = 0, r2 = 0, r3 = 0;
};
BetaShape beta_shape(const BetaPlanformParams& b);
// Outline sampled at `points` (>= 64) span stations clustered at root and tip.
Planform make_beta_planform(const BetaPlanformParams& b, const PlanformScale& scale,
                            int points = 8192);

// Ellipse with its span axis on x' from the base (x' = 0) to the tip (x' = R), semi-axes R/2 and
// 2 c_m / pi (so that S = c_m R), centred chordwise on y' = 0. Exact moments (for checks):
// S = pi R b / 2, S1 = S R/2, S2 = 5 S R^2/16, S3 = 7 S R^3/32 with b the chordwise semi-axis.
Planform make_ellipse_planform(const PlanformScale& scale, int points = 8192);

}  // namespace flexfly::model
