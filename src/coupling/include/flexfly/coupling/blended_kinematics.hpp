#pragma once
// The wing's kinematics at the start of a wingbeat whose parameters the controller changed:
// the previous wingbeat's kinematics, continued, blend into the new one over the first
// `duration` seconds, so that the wing's pose and its rates stay continuous. Without the blend
// a new positional offset or stroke plane angle moves the wing by that angle within one step;
// the quasi-steady model takes that, a fluid grid does not (its wall would jump through the
// air). Rotation: R = R_old exp(w log(R_old^T R_new)) with the quintic smoothstep
// w = 10 x^3 - 15 x^4 + 6 x^5, x = t / duration (w, w', w'' continuous); the angular velocity
// and acceleration by central differences of R; the angles blend linearly with w.
#include <memory>
#include <string>

#include "flexfly/model/kinematics.hpp"

namespace flexfly::coupling {

class BlendedKinematics final : public model::Kinematics {
public:
  // `previous`: the last wingbeat's kinematics, at local time previous_period + t here;
  // `next`: the new wingbeat's, at t. Throws InputError for a duration <= 0 or a
  // non-periodic previous wingbeat.
  BlendedKinematics(std::shared_ptr<const model::Kinematics> previous, std::shared_ptr<const model::Kinematics> next,
                    double duration);
  Pose pose(double t) const override;
  model::StrokeAngles angles(double t) const override;
  double period() const override { return next_->period(); }
  double end_time() const override { return next_->end_time(); }
  std::string kind() const override { return next_->kind() + " (blended from the last wingbeat)"; }

private:
  double weight(double t) const;
  Mat3 rotation(double t) const;
  std::shared_ptr<const model::Kinematics> previous_, next_;
  double offset_ = 0, duration_ = 0;
};

}  // namespace flexfly::coupling
