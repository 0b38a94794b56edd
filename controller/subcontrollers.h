#pragma once
// The paper's proportional control laws in the paper's units: distance in cm, angles in
// degrees, wheel speeds in cm/s. Callers convert from SI at the MotionController boundary.

namespace sb::controller {

/// Left and right wheel speeds in cm/s (the paper's units).
struct WheelSpeedsCmps {
  double left = 0.0;   ///< cm/s, + drives forward
  double right = 0.0;  ///< cm/s, + drives forward
};

/// Gains and near-target shaping of the sub-controllers (paper units).
struct MotionGains {
  double k_d = 0.85;       ///< distance gain, (cm/s)/cm, eqs. (10), (14) and (2)
  double k_a = 0.12;       ///< heading gain of forward/backward, (cm/s)/deg, eqs. (10), (14)
  double k_a_turn = 0.20;  ///< heading gain of the turning controller, (cm/s)/deg, eq. (16)
  /// Minimum useful translation speed (cm/s). The pure law k_d*d decays with a 1.2 s time
  /// constant, so the last centimetres take seconds; below creep_speed/k_d (~6 cm) the
  /// translation term is max(k_d*d, min(creep_speed, creep_gain*d)). 0 disables it.
  double creep_speed_cmps = 5.0;
  /// Slope of the creep term near d = 0 ((cm/s)/cm); kept small enough (< ~3.3/s) that the
  /// robot cannot orbit the target at the creep speed when the target is abeam.
  double creep_gain_per_s = 2.0;
  /// Proportional controller's own stop, used only under ArrivalRule::kController (an
  /// ablation level; by default the task's Arrival decides for every law): inside this
  /// radius it stops translating and turns to the desired heading, cm.
  double arrive_radius_cm = 1.0;
  /// Fuzzy controller under the task's arrival: its rule base's Near term becomes a ramp
  /// from Near = 1 at the arrival radius to Far = 1 at radius + near_band_cm, the band in
  /// which rule 1's turn blends with the translation rules (the shipped 1.70-1.75 cm
  /// step). 0: no blend, the turn starts at the radius as a step.
  double near_band_cm = 0.05;

  /// Throws std::invalid_argument naming the field if a value is negative or not finite.
  void Validate() const;
};

/// Scales both wheels by the same factor so neither exceeds max_cmps (keeps the ratio, hence
/// the curvature); NaN-free inputs give NaN-free outputs.
WheelSpeedsCmps SaturateKeepRatio(WheelSpeedsCmps w, double max_cmps);

/// Translation term in cm/s for a distance d_cm: k_d*d plus the creep floor (see MotionGains).
double TranslationCmps(double d_cm, const MotionGains& g);

/// Forward sub-controller, eqs. (7)-(10): theta_e = wrap(theta_t - theta_r);
/// V_L = k_d*d - k_a*theta_e, V_R = k_d*d + k_a*theta_e. d is the Euclidean distance in cm
/// (the paper prints the square, which is not unit consistent with k_d). Saturated.
WheelSpeedsCmps ForwardControl(double d_cm, double theta_t_deg, double theta_r_deg,
                               const MotionGains& g, double max_cmps);

/// Backward sub-controller, eqs. (11)-(14). theta_e is the error to the robot's REAR heading,
/// wrap(theta_t - (theta_r + 180)); V_L = -(k_d*d + k_a*theta_e), V_R = -(k_d*d - k_a*theta_e).
/// Then V_R - V_L = 2*k_a*theta_e: a positive error turns the robot CCW, which swings the rear
/// towards the target, and both wheels negative drive it there. Saturated.
WheelSpeedsCmps BackwardControl(double d_cm, double theta_t_deg, double theta_r_deg,
                                const MotionGains& g, double max_cmps);

/// Turning sub-controller, eqs. (15)-(16): theta_e = wrap(theta_d - theta_r);
/// V_L = -k_a_turn*theta_e, V_R = k_a_turn*theta_e. Saturated.
WheelSpeedsCmps TurnControl(double theta_d_deg, double theta_r_deg, const MotionGains& g,
                            double max_cmps);

/// The baseline proportional law, eq. (2) of section 1, with k_theta = k_a:
/// v_l = k_d*d_e - k_theta*theta_e, v_r = k_d*d_e + k_theta*theta_e (forward only), where
/// theta_e = wrap(theta_t - theta_r). Identical to ForwardControl; kept separate by name.
WheelSpeedsCmps ProportionalControl(double d_cm, double theta_t_deg, double theta_r_deg,
                                    const MotionGains& g, double max_cmps);

}  // namespace sb::controller
