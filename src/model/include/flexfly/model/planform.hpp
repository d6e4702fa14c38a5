#pragma once
// Wing planform in the wing frame (design notes 3): x' spanwise from the wing base (origin) to the
// tip, y' chordwise with the leading edge on the +y' side, z' = x' cross y' normal to the
// undeformed planform. A planform is a closed, counter-clockwise polygon in the x'y' plane
// (metres); all its properties are the exact moments of that polygon.
#include <string>
#include <vector>

#include "flexfly/model/polygon_moments.hpp"

namespace flexfly::model {

// Chordwise cut of the planform at one span station x'.
struct ChordStation {
  double x = 0;          // span station x' (m)
  double chord = 0;      // total chord length: sum of the intervals inside the outline (m)
  double leading = 0;    // y' of the leading edge, the largest y' inside the outline (m)
  double trailing = 0;   // y' of the trailing edge, the smallest y' inside the outline (m)
  int intervals = 0;     // number of separate intervals (2 across a trailing-edge notch)
};

// Exact moments of a spanwise strip x0 <= x' <= x1 (or the whole wing): m[k] = int x'^k dA.
struct StripMoments {
  double x0 = 0, x1 = 0;
  double m[5] = {0, 0, 0, 0, 0};  // m[0] area (m^2), m[1] S1 (m^3), m[2] S2 (m^4), ...
  double y1 = 0;                  // int y' dA (m^3): chordwise first moment
  double xy = 0;                  // int x' y' dA (m^4)
};

class Planform {
public:
  // `outline`: closed polygon in the wing frame (metres), either orientation (stored
  // counter-clockwise). `R`: wing length (m), the distance from the base to the tip along x'.
  // Throws InputError if the polygon has fewer than 3 points, zero area, or R <= 0.
  Planform(std::string name, std::vector<Vec2> outline, double R);

  const std::string& name() const { return name_; }
  const std::vector<Vec2>& outline() const { return outline_; }

  double R() const { return R_; }                      // wing length (m)
  double area() const { return m_[0]; }                // S (m^2)
  double S1() const { return m_[1]; }                  // int x' dA (m^3)
  double S2() const { return m_[2]; }                  // int x'^2 dA (m^4)
  double S3() const { return m_[3]; }                  // int x'^3 dA (m^5)
  double mean_chord() const { return m_[0] / R_; }     // c_m = S / R (m)
  // Non-dimensional radii of the moments of area (Ellington 1984): r_k = (S_k / (S R^k))^(1/k).
  double r1() const;
  double r2() const;
  double r3() const;
  // Aspect ratio of the wing pair, Ellington 1984: AR = 4 R^2 / (2 S) = 2 R / c_m.
  double aspect_ratio() const { return 2 * R_ / mean_chord(); }
  double x_min() const { return x_min_; }              // most inboard x' of the outline (m)
  double x_max() const { return x_max_; }              // most outboard x' of the outline (m)

  // int x'^p y'^q dA over the planform (p + q <= 6).
  double moment(int p, int q) const { return polygon_moment(outline_, p, q); }
  // Chord, leading and trailing edge where the line x' = x cuts the outline.
  ChordStation station(double x) const;
  // Exact moments of the strip x0 <= x' <= x1.
  StripMoments strip(double x0, double x1) const;

private:
  std::string name_;
  std::vector<Vec2> outline_;
  double R_ = 0;
  double m_[4] = {0, 0, 0, 0};
  double x_min_ = 0, x_max_ = 0;
};

}  // namespace flexfly::model
