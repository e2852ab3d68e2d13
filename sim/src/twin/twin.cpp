#include "sim/twin/twin.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "sim/board.h"
#include "sim/error.h"
#include "sim/twin/run_config.h"
#include "sim/world/robot.h"
#include "sim/world/sonar_model.h"
#include "sim/world/tcrt5000.h"
#include "sim/world/track.h"
#include "sim/world/world_params.h"

extern "C" {
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_time.h>
}

namespace lmsim::twin {
namespace {

using world::Pose;
using world::Vec2;

constexpr double kPhysicsDtS = 0.001;
constexpr double kMetCm = 30;         // "met": the obstacle came this close to the sonar
constexpr double kDetectCm = 40;      // a DETECT/AVOID counts for an obstacle within this
constexpr double kStuckS = 30;        // no progress for this long ends the run
constexpr double kCompleteMarginCm = 2;
constexpr int kWhyMs = 100;  // after the run stopped: time for the firmware's `# fault:`/`# lost:` line

// The firmware's last `# fault: ...` or `# lost: ...` line since line `from`, without the "# ".
std::string stop_message(const UartLink& uart, size_t from) {
  std::string why = "it did not say why";
  for (const char* prefix : {"# fault: ", "# lost: "})
    for (const std::string& l : uart.find(prefix, from)) why = l.substr(2);
  return why;
}

double nominal_speed_m_s(int pwm) { return std::max(0.05, 0.003 * (pwm - 16.7)); }

// Everything one run owns; the cycle-timer callbacks reach it through `this`.
class Run {
 public:
  explicit Run(const TwinOptions& opt);
  TwinResult go();
  Calibrated calibrate();
  void start_live();  // boot and prepare the robot at the start, as go() does before `go` (LiveTwin)
  void place_at_start();
  Board& board() { return *board_; }
  const world::Robot& robot() const { return robot_; }
  const world::Track& track() const { return track_; }

 private:
  std::vector<std::string> commands(const RunConfig& cfg) const;  // what to send before `go`
  std::string send(const RunConfig& cfg, const std::string& command);  // its reply; throws unless OK
  void physics();
  void camera();
  void arm_timers();
  void on_row(const TimedRow& r);
  void end_lap(double t_s);
  void calibrate_sensors();
  void calibrate_on_mat();
  void boot();
  void prepare(const RunConfig& cfg, const std::vector<std::string>& commands);  // the procedure
  Pose placed(const world::Track& t, double s_cm, bool at_start);
  bool on_curve(double s_cm) const;
  double ir_level_mv(const world::Tcrt5000& s, double black_fraction, std::mt19937& rng) const;

  const TwinOptions& opt_;
  world::Track track_;
  world::Track mat_;
  const world::Track* floor_;  // what the robot stands on: the mat, then the track
  world::WorldParams wp_;
  std::mt19937 rng_world_, rng_motor_, rng_ir_, rng_sonar_;
  world::Robot robot_;
  world::Tcrt5000 ir_l_, ir_r_;
  world::SonarModel sonar_;
  std::unique_ptr<Board> board_;
  TwinResult res_;

  double calibrate_fraction_ = -1;  // >= 0: both sensors see this much black (calibration)
  lm::RunState state_ = lm::RunState::Idle;
  size_t go_line_ = 0;  // serial lines before `go`
  bool started_ = false;
  bool ran_ = false;                // the firmware has left IDLE since `go`
  double go_t_s_ = 0;
  double cam_next_ = 0;             // next camera frame, in cycles (fractional)
  double s_hint_ = 0;
  double last_progress_t_s_ = 0;
  double last_progress_cm_ = 0;
  double lap_start_t_s_ = 0;
  size_t lap_start_sample_ = 0;  // index into tracking_
  std::vector<double> tracking_;
  double signed_sum_ = 0;
  WorldStep step_;  // for opt_.hooks.step
};

Run::Run(const TwinOptions& opt)
    : opt_(opt),
      track_(opt.track_json.empty() ? world::Track::load(opt.track)
                                    : world::Track::from_json_text(opt.track_json, "track_json")),
      mat_(world::Track::from_spec(world::TrackSpec{"mat", track_.line_width_cm(), {}, {world::SegmentSpec::straight(kMatCm)}, {}},
                                   "calibration mat")),
      floor_(&track_),
      rng_world_(opt.seed),
      rng_motor_(opt.seed * 4 + 1),
      rng_ir_(opt.seed * 4 + 2),
      rng_sonar_(opt.seed * 4 + 3) {
  world::apply(opt.robot, wp_);
  if (opt.randomize) wp_.randomize(rng_world_);
  wp_.ir.ambient_mv = opt.ambient_mv;
  if (opt.tweak_world) opt.tweak_world(wp_);
  robot_ = world::Robot(wp_.robot);
  ir_l_ = world::Tcrt5000(wp_.ir_sensor(0));
  ir_r_ = world::Tcrt5000(wp_.ir_sensor(1));
  sonar_ = world::SonarModel(wp_.sonar);
  for (int i = 0; i < 2; ++i) {  // the levels a fault hook offsets from: fixed for the run
    const world::Tcrt5000& s = i == 0 ? ir_l_ : ir_r_;
    step_.ir_white_mv[i] = s.level_mv(0);
    step_.ir_black_mv[i] = s.level_mv(1);
  }

  robot_.reset(placed(track_, 0, true));
  robot_.set_obstacles(&track_.obstacles());

  board_ = std::make_unique<Board>(opt.elf, [this] {
    Hcsr04::Response r;
    const std::optional<double> d = sonar_.measure_cm(robot_.sonar_pose(), floor_->obstacles(), rng_sonar_);
    if (d.has_value()) {
      r.kind = Hcsr04::Response::Kind::Distance;
      r.value = d.value();
    }
    if (opt_.hooks.ping) opt_.hooks.ping(r);
    return r;
  });
  board_->keep_rows(false);
  board_->on_row([this](const TimedRow& r) { on_row(r); });
  board_->mcu.on_reset([this] { arm_timers(); });
  for (const auto& o : track_.obstacles()) {
    ObstacleReport rep;
    rep.at_cm = o.at_cm;
    res_.obstacles.push_back(rep);
  }
  arm_timers();
}

// Put down by hand at s on t: at the start displaced by the options, and,
// randomised, within 1.5 cm and 5 degrees of the line.
Pose Run::placed(const world::Track& t, double s_cm, bool at_start) {
  double lateral = at_start ? opt_.start_lateral_cm : 0, heading_deg = at_start ? opt_.start_heading_deg : 0;
  if (opt_.randomize) {
    lateral += std::uniform_real_distribution<double>(-1.5, 1.5)(rng_world_);
    heading_deg += std::uniform_real_distribution<double>(-5, 5)(rng_world_);
  }
  const Pose s = s_cm > 0 ? t.point_at(s_cm) : t.start();
  return Pose{s.x_cm - std::sin(s.heading_rad) * lateral, s.y_cm + std::cos(s.heading_rad) * lateral,
              s.heading_rad + heading_deg * world::kPi / 180.0};
}

void Run::arm_timers() {
  avr_t* avr = board_->mcu.avr();
  avr_cycle_timer_register(
      avr, Mcu::us_to_cycles(1000),
      [](avr_t* a, avr_cycle_count_t when, void* self) -> avr_cycle_count_t {
        static_cast<Run*>(self)->physics();
        return when + avr_usec_to_cycles(a, 1000);
      },
      this);
  cam_next_ = static_cast<double>(board_->mcu.cycle()) + Mcu::kFrequencyHz / opt_.camera_hz;
  avr_cycle_timer_register(
      avr, static_cast<avr_cycle_count_t>(Mcu::kFrequencyHz / opt_.camera_hz),
      [](avr_t*, avr_cycle_count_t, void* self) -> avr_cycle_count_t {
        Run* r = static_cast<Run*>(self);
        r->camera();
        r->cam_next_ += Mcu::kFrequencyHz / r->opt_.camera_hz;
        return static_cast<avr_cycle_count_t>(r->cam_next_);
      },
      this);
}

double Run::ir_level_mv(const world::Tcrt5000& s, double f, std::mt19937& rng) const {
  const double v = s.level_mv(f) + std::normal_distribution<double>(0, s.params().noise_sigma_mv)(rng);
  return std::clamp(v, 0.0, 5000.0);
}

void Run::physics() {
  WheelCommand command = board_->bridge.command();
  if (opt_.hooks.drive) opt_.hooks.drive(command);
  robot_.step(kPhysicsDtS, command, rng_motor_);
  if (opt_.hooks.step) {
    step_.t_s = board_->mcu.time_s();
    step_.started = started_;
    step_.state = state_;
    step_.x_cm = robot_.pose().x_cm;
    step_.y_cm = robot_.pose().y_cm;
    step_.heading_rad = robot_.pose().heading_rad;
    step_.collisions = robot_.collisions();
  }
  uint16_t l, r;
  if (calibrate_fraction_ >= 0) {
    l = static_cast<uint16_t>(std::lround(ir_level_mv(ir_l_, calibrate_fraction_, rng_ir_)));
    r = static_cast<uint16_t>(std::lround(ir_level_mv(ir_r_, calibrate_fraction_, rng_ir_)));
  } else {
    l = ir_l_.read_mv(*floor_, robot_.ir_sensor_position(0), rng_ir_);
    r = ir_r_.read_mv(*floor_, robot_.ir_sensor_position(1), rng_ir_);
  }
  if (opt_.hooks.step) {
    step_.ir_mv[0] = l;
    step_.ir_mv[1] = r;
    opt_.hooks.step(*board_, step_);
    l = step_.ir_mv[0];
    r = step_.ir_mv[1];
  }
  board_->ir.set_mv(l, r);
}

bool Run::on_curve(double s_cm) const {
  for (const auto& seg : track_.segments())
    if (s_cm >= seg.s0_cm && s_cm < seg.s0_cm + seg.length_cm) return seg.is_arc();
  return false;
}

void Run::camera() {
  const double t = board_->mcu.time_s();
  const world::Quad q = robot_.footprint();
  Vec2 c{0, 0};
  for (const Vec2& v : q) {
    c.x_cm += v.x_cm / 4;
    c.y_cm += v.y_cm / 4;
  }
  const world::Track::Projection p = track_.project_near(c, s_hint_, 60);
  s_hint_ = p.s_cm;
  if (opt_.hooks.step) {
    step_.line_distance_cm = p.distance_cm;
    step_.line_heading_rad = track_.point_at(p.s_cm).heading_rad;
  }
  const double dt = 1.0 / opt_.camera_hz;
  if (started_) {
    if (p.distance_cm < 15 && p.s_cm > res_.progress_cm) res_.progress_cm = p.s_cm;
    if (res_.progress_cm > last_progress_cm_ + 5) {
      last_progress_cm_ = res_.progress_cm;
      last_progress_t_s_ = t;
    }
    res_.modes.add(mode_of(ran_ ? state_ : lm::RunState::Idle, on_curve(p.s_cm)), dt);
    if (lm::is_following(state_)) {
      tracking_.push_back(p.distance_cm);
      signed_sum_ += p.lateral_cm;
    }
    // Obstacles: met, detected, got past.
    const Pose sp = robot_.sonar_pose();
    for (size_t i = 0; i < track_.obstacles().size(); ++i) {
      ObstacleReport& o = res_.obstacles[i];
      const world::Obstacle& ob = track_.obstacles()[i];
      const std::optional<double> d = sonar_.true_distance_cm(sp, {ob});
      const bool close = (d.has_value() && d.value() < kMetCm) || robot_.touching();
      if (!o.met && close) {
        o.met = true;
        o.met_t_s = t;
      }
      const bool obstacle_state = state_ == lm::RunState::Detect || state_ == lm::RunState::Avoid;
      if (!o.detected && obstacle_state && d.has_value() && d.value() < kDetectCm) {
        o.detected = true;
        o.detect_t_s = t;
      }
      if (o.detected && o.avoid_t_s < 0 && state_ == lm::RunState::Avoid) o.avoid_t_s = t;
      if (o.met && !o.avoided && state_ == lm::RunState::Follow && p.distance_cm < 3 &&
          p.s_cm > ob.at_cm + ob.depth_cm / 2 + 10) {
        o.avoided = o.detected && robot_.collisions() == 0;
        o.passed_t_s = t;
      }
    }
  }
  if (opt_.keep_trace)
    res_.samples.push_back(Sample{t, robot_.pose().x_cm, robot_.pose().y_cm, robot_.pose().heading_rad, p.s_cm,
                                  p.lateral_cm, ran_ ? state_ : lm::RunState::Idle});
}

// A closed track's start line crossed: the lap's figures, and progress from 0 again.
void Run::end_lap(double t_s) {
  LapReport lap;
  lap.time_s = t_s - lap_start_t_s_;
  const std::vector<double> in_lap(tracking_.begin() + static_cast<std::ptrdiff_t>(lap_start_sample_), tracking_.end());
  const stats::Summary s = stats::summarize(in_lap);
  lap.mean_cm = s.mean;
  lap.max_cm = s.max;
  res_.laps.push_back(lap);
  lap_start_t_s_ = t_s;
  lap_start_sample_ = tracking_.size();
  res_.progress_cm = 0;
  last_progress_cm_ = 0;
  last_progress_t_s_ = t_s;
  s_hint_ = 0;
}

void Run::on_row(const TimedRow& r) {
  ++res_.telemetry_rows;
  const lm::RunState s = r.row.state;
  if (started_ && s != lm::RunState::Idle) ran_ = true;
  if (s != state_) {
    if (s == lm::RunState::Search) ++res_.line_lost_events;
    if (started_) res_.states.push_back(StateChange{r.t_s, s});
    state_ = s;
  }
}

// What goes before `cal auto`: the preset, and the settings it uses itself.
bool is_calibration_command(const std::string& c) {
  if (c.rfind("defaults ", 0) == 0) return true;
  for (const char* key : {"set cal_", "set track_mm", "set robot_measured", "set spin_"})
    if (c.rfind(key, 0) == 0) return true;
  return false;
}

void Run::calibrate_sensors() {
  // The paper's threshold calibration, as a user does it: sensors over white,
  // `cal white`; over black, `cal black`.
  calibrate_fraction_ = 0;
  board_->run_ms(100);
  const std::string w = board_->command("cal white", 10000);
  if (w.rfind("OK", 0) != 0) throw SimError("calibration on white failed: " + w);
  calibrate_fraction_ = 1;
  board_->run_ms(100);
  const std::string b = board_->command("cal black", 10000);
  calibrate_fraction_ = -1;
  if (b.rfind("OK", 0) != 0) throw SimError("calibration on black failed: " + b);
  res_.procedure_replies = {w, b};
}

// The README's procedure: put the robot down on a straight line, centred,
// `cal auto`; it spins both ways and drives along the line, then answers.
// Then it is picked up and put at the start of the track.
void Run::calibrate_on_mat() {
  floor_ = &mat_;
  robot_.set_obstacles(&mat_.obstacles());
  robot_.reset(placed(mat_, kMatStartCm, false));
  board_->run_ms(200);
  // Two turns at up to 12 s each, then the 4 s straight.
  const std::string reply = board_->command("cal auto", 30000);
  res_.procedure_replies.push_back(reply);
  if (reply.rfind("OK", 0) != 0) throw SimError("cal auto on the calibration mat failed: " + reply);
  board_->run_ms(300);  // it has stopped: let it settle before it is lifted
  place_at_start();
  board_->run_ms(200);
}

// Boots; a robot calibrated before finds its saved record in EEPROM.
void Run::boot() {
  if (!opt_.eeprom.empty()) board_->mcu.set_eeprom(opt_.eeprom);
  const size_t from = board_->uart.lines().size();
  board_->boot();
  if (opt_.eeprom.empty()) return;
  const std::vector<SerialLine>& lines = board_->uart.lines();
  for (size_t i = from; i < lines.size(); ++i)
    if (lines[i].text.rfind("# eeprom:", 0) == 0 && lines[i].text.rfind("# eeprom: ok", 0) != 0)
      throw SimError("the firmware did not load the saved calibration: " + lines[i].text);
}

// The configuration's commands (not for a robot booted from its saved record:
// that has them), then base_pwm, controller and the extra commands.
std::vector<std::string> Run::commands(const RunConfig& cfg) const {
  std::vector<std::string> commands = opt_.eeprom.empty() ? cfg.commands : std::vector<std::string>{};
  if (opt_.base_pwm > 0) commands.push_back("set base_pwm " + std::to_string(opt_.base_pwm));
  if (!opt_.controller.empty()) commands.push_back("set controller " + opt_.controller);
  commands.insert(commands.end(), opt_.extra_commands.begin(), opt_.extra_commands.end());
  return commands;
}

std::string Run::send(const RunConfig& cfg, const std::string& c) {
  const std::string reply = board_->command(c);
  if (reply.rfind("OK", 0) != 0) throw SimError(cfg.name + ": the firmware refused '" + c + "': " + reply);
  return reply;
}

// The procedure the options (or else the configuration) name, and the commands around it.
void Run::prepare(const RunConfig& cfg, const std::vector<std::string>& commands) {
  Procedure procedure = opt_.procedure;
  if (procedure == Procedure::FromConfig)
    procedure = cfg.procedure == "manual" ? Procedure::Manual : cfg.procedure == "none" ? Procedure::None : Procedure::Auto;
  if (procedure == Procedure::Auto) {
    // As a user does it: the preset and what the calibration itself uses
    // (cal_pwm, track_mm, ...), `cal auto` on the shipped controller, then
    // every other change, so that a configuration that cannot follow a line
    // (an ablation) is still calibrated.
    // The README's first step: the wheel track, measured with a ruler to the millimetre.
    res_.procedure_replies.push_back(send(cfg, "set track_mm " + std::to_string(std::lround(wp_.robot.wheel_track_cm * 10))));
    std::vector<std::string> after;
    for (const std::string& c : commands)
      if (is_calibration_command(c)) send(cfg, c);
      else after.push_back(c);
    calibrate_on_mat();
    for (const std::string& c : after) send(cfg, c);
  } else {
    for (const std::string& c : commands) send(cfg, c);
    if (procedure == Procedure::Manual) calibrate_sensors();
  }
}

Calibrated Run::calibrate() {
  const auto wall0 = std::chrono::steady_clock::now();
  boot();
  const RunConfig cfg = load_run_config(opt_.config);
  prepare(cfg, cfg.commands);
  // `save` answers once the record is written (~0.3 s).
  const std::string saved = board_->command("save", 3000);
  if (saved.rfind("OK", 0) != 0) throw SimError("save after the calibration failed: " + saved);
  res_.procedure_replies.push_back(saved);
  Calibrated c;
  c.eeprom = board_->mcu.eeprom();
  c.procedure_replies = res_.procedure_replies;
  c.sim_time_s = board_->mcu.time_s();
  c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return c;
}

// Boot, then the procedure (or, booted from a saved record, only the commands).
void Run::start_live() {
  boot();
  const RunConfig cfg = load_run_config(opt_.config);
  res_.config = cfg.name;
  if (opt_.eeprom.empty()) {
    prepare(cfg, commands(cfg));
  } else {
    for (const std::string& c : commands(cfg)) send(cfg, c);
  }
}

void Run::place_at_start() {
  floor_ = &track_;
  robot_.set_obstacles(&track_.obstacles());
  robot_.reset(placed(track_, 0, true));
}

TwinResult Run::go() {
  const auto wall0 = std::chrono::steady_clock::now();
  res_.track = track_.name();
  res_.track_length_cm = track_.length_cm();
  if (opt_.laps > 1 && !track_.closed())
    throw SimError("track '" + track_.name() + "' does not end where it starts: laps need a closed track (e.g. oval)");
  start_live();
  const int pwm = board_->get_int("base_pwm");
  board_->start_streaming();
  go_line_ = board_->uart.lines().size();
  board_->uart.send("go");
  started_ = true;
  go_t_s_ = board_->mcu.time_s();
  last_progress_t_s_ = go_t_s_;
  lap_start_t_s_ = go_t_s_;
  const double max_s = opt_.max_time_s > 0
                           ? opt_.max_time_s
                           : 3.0 * std::max(1, opt_.laps) * track_.length_cm() / 100.0 / nominal_speed_m_s(pwm) + 30.0;
  double next_report = go_t_s_ + 1.0;
  while (true) {
    board_->run_ms(10);
    const double t = board_->mcu.time_s();
    if (res_.progress_cm >= track_.length_cm() - kCompleteMarginCm) {
      const bool lapping = opt_.laps > 1;
      if (lapping) end_lap(t);
      if (!lapping || static_cast<int>(res_.laps.size()) >= opt_.laps) {
        res_.completed = true;
        res_.end_reason = lapping ? std::to_string(res_.laps.size()) + " laps completed" : "completed";
        break;
      }
    }
    if (opt_.hooks.step && step_.end) {
      res_.end_reason = "ended by the fault hook";
      break;
    }
    if (board_->mcu.resets() > 0 && !opt_.hooks.step) {
      res_.end_reason = "watchdog reset";
      break;
    }
    if (ran_ && state_ == lm::RunState::Idle && !opt_.hooks.step) {
      // The firmware says why right after the row that shows IDLE.
      board_->run_ms(kWhyMs);
      res_.end_reason = "gave up (the firmware stopped: " + stop_message(board_->uart, go_line_) + ")";
      break;
    }
    if (t - last_progress_t_s_ > kStuckS) {
      res_.end_reason = std::string("stuck (no progress for 30 s, state ") + lm::run_state_text(state_) + ")";
      break;
    }
    if (t - go_t_s_ > max_s) {
      res_.end_reason = "timeout";
      break;
    }
    if (board_->mcu.crashed()) {
      res_.end_reason = "MCU crashed";
      break;
    }
    if (opt_.on_progress && t >= next_report) {
      opt_.on_progress(res_.progress_cm / track_.length_cm(), t - go_t_s_);
      next_report += 1.0;
    }
  }
  if (opt_.hooks.end) opt_.hooks.end(*board_);
  if (opt_.status_at_end) {
    try {
      res_.final_status = board_->command("status", 1000);
    } catch (const SimError&) {  // a hung or crashed firmware: no answer is the answer
    }
  }
  const double end_t = board_->mcu.time_s();
  res_.sim_time_s = end_t;
  res_.run_time_s = end_t - go_t_s_;
  res_.tracking = stats::summarize(tracking_);
  res_.tracking_signed_mean_cm = tracking_.empty() ? 0 : signed_sum_ / tracking_.size();
  // Time per state, from the state changes since `go`.
  for (size_t i = 0; i < res_.states.size(); ++i) {
    const double until = i + 1 < res_.states.size() ? res_.states[i + 1].t_s : end_t;
    res_.state_time_s[res_.states[i].state] += until - res_.states[i].t_s;
  }
  for (uint8_t i = 0; i < lm::kStateCount; ++i)  // every FSM state listed, 0 if never entered
    res_.state_time_s[lm::run_state(static_cast<lm::State>(i), true)] += 0;
  const double follow_s = res_.state_time_s[lm::RunState::Follow] + res_.state_time_s[lm::RunState::Detect];
  res_.mean_speed_m_s = follow_s > 0 ? res_.progress_cm / 100.0 / res_.run_time_s : 0;
  res_.collisions = robot_.collisions();
  res_.resets = board_->mcu.resets();
  res_.avg_current_ma = res_.modes.average_current_ma();
  res_.battery_runtime_h = runtime_h(res_.avg_current_ma);
  if (opt_.keep_trace) res_.serial = board_->uart.lines();
  res_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res_.realtime_factor = res_.wall_time_s > 0 ? res_.sim_time_s / res_.wall_time_s : 0;
  return res_;
}

}  // namespace

TwinResult run_twin(const TwinOptions& opt) {
  Run run(opt);
  return run.go();
}

Calibrated calibrate_robot(const TwinOptions& opt) {
  TwinOptions o = opt;
  o.eeprom.clear();
  o.start_lateral_cm = o.start_heading_deg = 0;
  Run run(o);
  return run.calibrate();
}

namespace {
TwinOptions without_trace(TwinOptions o) {  // a live twin runs for hours: keep no samples
  o.keep_trace = false;
  return o;
}
}  // namespace

struct LiveTwin::Impl {
  explicit Impl(const TwinOptions& o) : opt(without_trace(o)), run(opt) {}
  TwinOptions opt;  // Run keeps a reference: it lives here
  Run run;
};

LiveTwin::LiveTwin(const TwinOptions& opt) : impl_(std::make_unique<Impl>(opt)) { impl_->run.start_live(); }
LiveTwin::~LiveTwin() = default;
void LiveTwin::run_ms(double ms) { impl_->run.board().run_ms(ms); }
Board& LiveTwin::board() { return impl_->run.board(); }
const world::Robot& LiveTwin::robot() const { return impl_->run.robot(); }
const world::Track& LiveTwin::track() const { return impl_->run.track(); }
double LiveTwin::time_s() const { return impl_->run.board().mcu.time_s(); }
void LiveTwin::place_at_start() { impl_->run.place_at_start(); }

}  // namespace lmsim::twin
