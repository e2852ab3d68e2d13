#include "sim/world/robot_envelope.h"

namespace lmsim::world {
namespace {

// A member of the robot as an envelope parameter's accessors.
#define LM_ROBOT(member)                                              \
  [](Build& b, double v) { b.robot.member = v; }, [](const Build& b) { \
    return b.robot.member;                                            \
  }
#define LM_BOTH(member)                                                               \
  [](Build& b, double v) { b.robot.member = {v, v}; }, [](const Build& b) { \
    return b.robot.member[0];                                                         \
  }

}  // namespace

const std::vector<EnvelopeParam>& envelope() {
  static const std::vector<EnvelopeParam> list = {
      {"motor_gain.left", "", 1.0, 0.85, 1.15,
       "TT gear motors of one batch differ 10-20 % in speed at the same voltage (issue 13); +-15 % per motor puts a "
       "pair 0-30 % apart, 10 % on average",
       LM_ROBOT(motor_gain[0])},
      {"motor_gain.right", "", 1.0, 0.85, 1.15, "as the left motor, drawn independently", LM_ROBOT(motor_gain[1])},
      {"battery_v", "V", 7.4, 6.5, 8.4,
       "2S Li-ion: 8.4 V freshly charged (4.2 V a cell), 7.4 V nominal, about 6.5 V under load when it wants charging",
       LM_ROBOT(battery_v)},
      {"bridge_drop_v", "V", 2.0, 1.6, 2.6,
       "the paper's ~2 V; the L298's two bipolar switches drop 1.8 V (typical, at 1 A) and more when hot, less at a TT "
       "motor's few hundred mA",
       LM_ROBOT(bridge_drop_v)},
      {"dead_band_v", "V", 0.367, 0.2, 0.8,
       "the fit of the paper's speed table gives 17 PWM; gearbox grease, tyres and weight move it (an estimate: up to "
       "about twice the fit)",
       LM_ROBOT(dead_band_v)},
      {"motor_lag_s", "s", 0.08, 0.04, 0.15,
       "not measured: the mechanical time constant of a small geared motor carrying a ~0.5 kg robot (an estimate)",
       LM_ROBOT(motor_lag_s)},
      {"wheel_diameter_cm", "cm", 6.5, 6.3, 6.8, "the paper's 65 mm wheels; kit wheels and their rubber tyres vary by a "
       "few mm", LM_ROBOT(wheel_diameter_cm)},
      {"wheel_track_cm", "cm", 14.0, 12.0, 18.0,
       "chassis geometry: tyres tucked under a 15 cm plate give 12-14 cm, wheels outside it on TT motors about 18 cm",
       LM_ROBOT(wheel_track_cm)},
      {"sensor_ahead_cm", "cm", 8.0, 5.0, 12.0,
       "chassis geometry: anywhere between the axle and the front edge (14 cm ahead of it on the 20 cm plate); issue 13 "
       "tried 5",
       LM_ROBOT(sensor_ahead_cm)},
      {"sensor_spacing_cm", "cm", 3.0, 2.5, 4.0,
       "the paper's 3 cm; two TCRT5000 modules side by side, or a little apart (issue 13 tried 4)",
       LM_ROBOT(sensor_spacing_cm)},
      {"chassis_width_cm", "cm", 15.0, 13.0, 18.0, "the paper's 15 x 20 cm plate; 2WD kit plates are 13-18 cm wide",
       LM_ROBOT(chassis_width_cm)},
      {"sonar_ahead_cm", "cm", 14.0, 11.0, 16.0,
       "the HC-SR04 on the front edge, set back on a bracket (3 cm) or sticking out (2 cm)", LM_ROBOT(sonar_ahead_cm)},
      {"ir_white_mv", "mV", 700, 500, 1100,
       "the floor: white paper, card or painted board reflect differently (less reflection reads higher)",
       LM_BOTH(ir_white_mv)},
      {"ir_black_mv", "mV", 3900, 3000, 4500,
       "the tape: matte or glossy PVC tape, and the sensor's height (paper: 2.5 +- 0.3 mm)", LM_BOTH(ir_black_mv)},
      {"ir_noise_mv", "mV", 10, 5, 20, "1-4 LSB after the 100 pF input capacitor; the paper's sigma < 8 LSB check passes "
       "across it", LM_ROBOT(ir_noise_mv)},
      {"line_width_cm", "cm", 2.0, 1.8, 2.5,
       "the tape: 19 mm (3/4 in) electrical tape, the paper's 2 cm, 25 mm (1 in) tape",
       [](Build& b, double v) { b.line_width_cm = v; }, [](const Build& b) { return b.line_width_cm; }},
  };
  return list;
}

#undef LM_ROBOT
#undef LM_BOTH

const EnvelopeParam* envelope_param(const std::string& key) {
  for (const EnvelopeParam& p : envelope())
    if (p.key == key) return &p;
  return nullptr;
}

Build draw_build(std::mt19937& rng, const std::string& name) {
  Build b;
  b.robot.name = name;
  for (const EnvelopeParam& p : envelope()) p.set(b, std::uniform_real_distribution<double>(p.lo, p.hi)(rng));
  return b;
}

}  // namespace lmsim::world
