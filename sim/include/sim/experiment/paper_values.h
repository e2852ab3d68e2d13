// The paper's published results (Tables IV-VIII, the Fig. legend and the
// Ziegler-Nichols section), exactly as printed, for the comparison tables.
//
//   for (const auto& row : lmsim::experiment::paper::kSpeed) use(row.pwm, row.mean_cm);
#pragma once
#include <array>

namespace lmsim::experiment::paper {

struct TrackingRow {
  const char* control;
  double mean_cm, sd_cm, min_cm, max_cm, ci_low_cm, ci_high_cm;
};
// Table IV, base PWM 150, n = 50 per condition.
inline constexpr int kTrackingPwm = 150;
inline constexpr TrackingRow kOnOff{"on-off", 2.08, 0.52, 1.2, 3.5, 1.94, 2.22};
inline constexpr TrackingRow kPid{"PID", 1.18, 0.34, 0.6, 2.2, 1.06, 1.30};
inline constexpr int kTrackingN = 50;
inline constexpr double kImprovementMeanPct = 43.3, kImprovementSdPct = 34.6;
inline constexpr double kCohensD = 2.34;
inline constexpr int kDf = 98;
inline constexpr double kPOneTailedBelow = 0.001;  // printed "p < 0.001"
// The Fig.: a 10 s run with two 90 degree curves, 11 points 1 s apart; the
// PID stays within 0.6 cm, on-off swings +-2.5 cm.
inline constexpr double kFigDurationS = 10, kFigCurveDeg = 90;
inline constexpr int kFigCurves = 2, kFigPoints = 11;
inline constexpr double kFigPointSpacingS = 1;
inline constexpr double kFigRmsePidCm = 0.32, kFigRmseOnOffCm = 1.84;
inline constexpr double kFigPidWithinCm = 0.6, kFigOnOffSwingCm = 2.5;

struct SpeedRow {
  int pwm;
  double speed_m_s, mean_cm, sd_cm, max_cm, rmse_cm;
};
// Table V, n = 40 per setting.
inline constexpr std::array<SpeedRow, 5> kSpeed{{{100, 0.25, 0.80, 0.27, 1.5, 0.89},
                                                 {125, 0.32, 0.96, 0.30, 1.8, 1.05},
                                                 {150, 0.40, 1.18, 0.34, 2.2, 1.28},
                                                 {175, 0.47, 1.52, 0.41, 2.9, 1.65},
                                                 {200, 0.55, 1.89, 0.49, 3.7, 2.04}}};
inline constexpr int kSpeedN = 40;

struct ObstacleRow {
  int distance_cm;
  double detection_pct, false_positive_pct, response_ms, ci_low_ms, ci_high_ms;
  int samples;
};
// Table VI, n = 25 per distance; overall 96.7 % detection, 0.7 % false positives, 51 ms.
inline constexpr std::array<ObstacleRow, 4> kObstacle{{{10, 99.2, 0.3, 45, 44.2, 45.8, 25},
                                                       {20, 98.5, 0.4, 48, 47.1, 48.9, 25},
                                                       {30, 95.7, 0.8, 52, 51.0, 53.0, 25},
                                                       {40, 89.6, 1.4, 58, 56.8, 59.2, 25}}};
inline constexpr double kOverallDetectionPct = 96.7, kOverallFalsePositivePct = 0.7, kOverallResponseMs = 51;

struct FsmRow {
  const char* metric;
  double mean_s, sd_s, success_pct, ci_low_s, ci_high_s;
  int trials;
};
// Table VII, n = 50.
inline constexpr std::array<FsmRow, 4> kFsm{{{"Detect to avoid", 1.2, 0.15, 100, 1.16, 1.24, 50},
                                             {"Avoid completion", 3.1, 0.3, 98, 3.02, 3.18, 50},
                                             {"Line reacquisition", 2.8, 0.5, 96, 2.66, 2.94, 50},
                                             {"Recovery from loss", 3.5, 0.8, 94, 3.28, 3.72, 50}}};

struct PowerRow {
  const char* mode;
  double current_ma, power_w, duty_pct, weighted_ma;
};
// Table VIII; weighted average 412 mA -> 5.2 h on 2200 mAh.
inline constexpr std::array<PowerRow, 5> kPower{{{"Following (straight)", 380, 1.90, 60, 228},
                                                 {"Following (curves)", 450, 2.25, 25, 112.5},
                                                 {"Obstacle avoidance", 520, 2.60, 8, 41.6},
                                                 {"Search/rotation", 480, 2.40, 5, 24},
                                                 {"Idle", 85, 0.425, 2, 1.7}}};
inline constexpr double kWeightedMa = 412, kRuntimeH = 5.2, kBatteryMah = 2200;
inline constexpr double kPackV = 7.4;  // the motors' battery pack
inline constexpr int kEnduranceH = 72;  // the operation the paper reports

// Ziegler-Nichols (section "PID Controller Design and Tuning").
inline constexpr double kKu = 8.5, kTuS = 0.4;
inline constexpr double kZnKp = 5.1, kZnKi = 25.5, kZnKd = 0.255;
inline constexpr double kFineKp = 4.8, kFineKi = 22.0, kFineKd = 0.18;

}  // namespace lmsim::experiment::paper
