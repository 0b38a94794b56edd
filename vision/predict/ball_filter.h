#pragma once
// Ball predictors (paper section 2.1, eqs. (5)-(6)): estimate the ball from
// time-stamped position measurements and predict where it will be, so the
// robot goes to where the ball will be, not where it was.
//
// Two filters behind one interface: the paper's g-h (alpha-beta) filter and a
// constant-velocity Kalman filter with the rolling deceleration as a known
// input. Both roll their estimate forward with RollBall (deceleration until
// rest, wall bounces), so PredictAt(now + actuation delay) compensates latency.

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/choice.h"
#include "common/field.h"
#include "common/types.h"
#include "common/world_state.h"
#include "vision/predict/roll.h"

namespace sb::predict {

/// Benedict-Bordner relation h = g²/(2 - g) (optimal for a velocity step, see notes).
constexpr double BenedictBordnerH(double g) { return g * g / (2.0 - g); }

/// The ball filters.
enum class PredictorKind {
  kKalman,  ///< Kalman filter with rolling friction and wall bounces
  kGh,      ///< the paper's g-h filter, eqs. (5)-(6)
};

/// Constant model of a ball predictor. Defaults are for T = 35 ms and σ = 2 mm.
struct PredictorConfig {
  FieldGeometry field;  ///< walls for the bounce model
  BallParams ball;      ///< radius, rolling deceleration, wall restitution
  // --- g-h filter (eqs. (5)-(6)) ---
  double g = 0.5;                    ///< position gain, steady state
  double h = BenedictBordnerH(0.5);  ///< velocity gain, steady state (= 1/6)
  bool startup_gains = true;  ///< least-squares (expanding-memory) gains for the first frames
  /// false: the paper's textbook predict x̄ = x̂ + T·v̂; true: predict with RollBall
  /// (deceleration and wall bounces) inside the recursion too.
  bool gh_rolling_model = false;
  // --- Kalman filter ---
  double meas_sigma_m = 0.002;  ///< measurement noise σ per axis
  double accel_sigma_mps2 =
      0.1;  ///< white-noise acceleration σ (model error; kicks: maneuver_chi2)
  double init_speed_sigma_mps = 2.0;  ///< velocity σ at (re-)initialisation
  double gate_chi2 = 16.0;      ///< Mahalanobis² beyond which a measurement may be an outlier
  double maneuver_chi2 = 16.0;  ///< accepted innovation beyond this: a kick, inflate P
  // --- both ---
  /// Outlier gate floor: a measurement is rejected only if it is this far from the
  /// prediction (and, for the Kalman filter, outside the Mahalanobis gate too).
  double gate_m = 0.15;
  int reinit_after = 3;         ///< consecutive rejections that mean a real jump: re-initialise
  double max_horizon_s = 15.0;  ///< TimeToReach gives up beyond this

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Counters of what a predictor ignored (for logs and tests).
struct PredictorStats {
  int updates = 0;       ///< Update() calls
  int accepted = 0;      ///< measurements fused
  int missed = 0;        ///< nullopt measurements (predict only)
  int nan_rejected = 0;  ///< measurements with NaN/inf coordinates (ignored)
  int outliers = 0;      ///< measurements rejected by the gate
  int reinits = 0;       ///< re-initialisations after consecutive rejections
  int bad_time = 0;      ///< calls with NaN time or time going backwards (ignored)
  int coasted = 0;       ///< updates of a running filter that fused no measurement (coasting)
  /// Exact equality.
  bool operator==(const PredictorStats&) const = default;
};

/// What an Update() call may do with its input (shared by the filters).
enum class Admission {
  kIgnore,       ///< bad time, or no usable measurement before the first one
  kInitialize,   ///< the first usable measurement: start the filter on it
  kPredictOnly,  ///< no usable measurement (missed frame or NaN): roll forward
  kFuse,         ///< a finite measurement for a running filter
};

/// Counts the call in *stats and classifies it: NaN time or time going backwards
/// is ignored, a NaN measurement counts as a missed frame.
Admission AdmitUpdate(const std::optional<Vec2>& measurement, double time_s, bool initialized,
                      double last_time_s, PredictorStats* stats);

/// PredictAt shared by the filters: rolls `estimate` (made at `last_time_s`) on to
/// `time_s` with deceleration and wall bounces; earlier or NaN times give the estimate.
BallState RollEstimate(const BallState& estimate, double last_time_s, double time_s,
                       const PredictorConfig& config);

/// TimeToReach shared by the filters: +inf for a non-finite point or radius.
double EstimateTimeToReach(const BallState& estimate, Vec2 point, double radius_m,
                           const PredictorConfig& config);

/// True when both coordinates are finite.
inline bool Finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// A ball state estimator + predictor fed with time-stamped measurements.
class BallPredictor {
 public:
  virtual ~BallPredictor() = default;
  /// Fuses a measurement stamped with its capture time; nullopt = missed frame (predict
  /// only). NaN coordinates are ignored and counted; NaN time or time going backwards
  /// ignores the call. Estimate() then refers to time_s.
  virtual void Update(std::optional<Vec2> measurement, double time_s) = 0;
  /// The state at the last update time (zero state before the first measurement).
  virtual BallState Estimate() const = 0;
  /// The state at time_s: rolls with deceleration until the ball stops and bounces off
  /// walls. Times at or before the last update return Estimate().
  virtual BallState PredictAt(double time_s) const = 0;
  /// Seconds from the last update until the ball centre is within radius_m of point
  /// (0 if already); +inf if never (or not initialised).
  virtual double TimeToReach(Vec2 point, double radius_m) const = 0;
  /// Forgets everything (next measurement initialises).
  virtual void Reset() = 0;
  /// True once a measurement has been fused.
  virtual bool initialized() const = 0;
  /// Time of the last update (0 before the first).
  virtual double last_time() const = 0;
  /// Counters of ignored input.
  virtual PredictorStats stats() const = 0;
  /// Which filter this is.
  virtual PredictorKind kind() const = 0;
  /// Updates since the last fused measurement (missed, NaN or rejected as outliers);
  /// 0 when the last update fused one or before the first.
  virtual int coast_frames() const = 0;
  /// Coasting: running on the model alone, the last update fused no measurement.
  bool coasting() const { return initialized() && coast_frames() > 0; }
};

/// The predictor of `kind`. The config is validated (std::invalid_argument naming the field).
std::unique_ptr<BallPredictor> MakeBallPredictor(PredictorKind kind, const PredictorConfig& config);

/// n ball positions ahead: PredictAt(t0 + k·dt_s).pos for k = 1..n (the controller's
/// ball_forecast).
std::vector<Vec2> Forecast(const BallPredictor& predictor, double t0_s, double dt_s, int n);

}  // namespace sb::predict

/// Names of the ball filters ("kalman", "gh").
template <>
struct sb::ChoiceTable<sb::predict::PredictorKind> {
  static constexpr std::array<std::pair<predict::PredictorKind, const char*>, 2> kNames{
      {{predict::PredictorKind::kKalman, "kalman"}, {predict::PredictorKind::kGh, "gh"}}};
};
