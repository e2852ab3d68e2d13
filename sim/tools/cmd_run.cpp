// lmsim run: one closed-loop run of the firmware on the digital twin.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "sim/twin/report.h"
#include "sim/world/robot_spec.h"
#include "sim/world/track.h"

namespace lmsim::cli {
namespace {

struct RunArgs {
  twin::TwinOptions opt;
  std::string robot, procedure = "config";
  std::string out;
  bool json = false, quiet = false;
};

void progress_bar(double fraction, double t_s) {
  const int width = 30;
  const int n = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r  [%-*s] %3.0f %%  %6.1f s simulated", width, std::string(std::min(n, width), '#').c_str(),
               100.0 * fraction, t_s);
  std::fflush(stderr);
}

int run(RunArgs& a) {
  const bool tty = isatty(STDERR_FILENO);
  if (!a.robot.empty()) a.opt.robot = world::load_robot_file(a.robot);
  a.opt.procedure = a.procedure == "auto"     ? twin::Procedure::Auto
                    : a.procedure == "manual" ? twin::Procedure::Manual
                    : a.procedure == "none"   ? twin::Procedure::None
                                              : twin::Procedure::FromConfig;
  if (!a.quiet && !a.json) {
    if (tty) a.opt.on_progress = progress_bar;
    else a.opt.on_progress = [last = -10.0](double f, double t) mutable {
        if (t - last >= 10) {
          std::fprintf(stderr, "  %.0f %% of the track, %.0f s simulated\n", 100 * f, t);
          last = t;
        }
      };
  }
  if (!a.out.empty()) prepare_out_dir(a.out);
  a.opt.keep_trace = !a.out.empty();
  const twin::TwinResult r = twin::run_twin(a.opt);
  if (tty && a.opt.on_progress) std::fprintf(stderr, "\r%60s\r", "");
  if (a.json) {
    nlohmann::json j = twin::twin_json(r);
    j["robot"] = a.opt.robot.name;
    std::cout << j.dump() << "\n";
  } else {
    twin::print_twin_table(std::cout, r);
    std::cout << "  robot                              " << a.opt.robot.name
              << (a.robot.empty() ? " (the nominal robot)" : " (" + a.robot + ")") << "\n";
  }
  if (!a.out.empty()) {
    twin::write_twin_outputs(a.out, r, a.opt.track);
    if (!a.json) std::cout << "  wrote " << a.out << "/{summary.json,telemetry.log,path.csv,path.png,error.png}\n";
  }
  return 0;
}

}  // namespace

Command add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "closed loop: the firmware drives the simulated robot around a track");
  sub->add_option("--track", a->opt.track, "built-in track (" + [] {
                    std::string s;
                    for (const auto& n : world::Track::builtin_names()) s += (s.empty() ? "" : ", ") + n;
                    return s;
                  }() + ") or a JSON file")
      ->capture_default_str();
  sub->add_option("--pwm", a->opt.base_pwm, "base PWM (v_base), 0..255")->check(CLI::Range(0, 255));
  sub->add_option("--controller", a->opt.controller, "pid or onoff")->check(CLI::IsMember({"pid", "onoff"}));
  sub->add_option("--config", a->opt.config, "tuned (default), paper, or a JSON file {\"defaults\":..,\"set\":{..}}")
      ->capture_default_str();
  sub->add_option("--robot", a->robot,
                  "robot file (sim/robots/nominal.json is the default robot; keys in docs/twin.md)");
  sub->add_option("--procedure", a->procedure,
                  "how the robot is prepared before go: config (what the configuration says: auto for tuned, manual "
                  "for paper), auto (the README's: cal auto on a straight calibration mat, then put at the start), "
                  "manual (the paper's: cal white, cal black), none (the firmware's defaults)")
      ->check(CLI::IsMember({"config", "auto", "manual", "none"}))
      ->capture_default_str();
  sub->add_option("--seed", a->opt.seed, "noise seed (same seed, same run)")->capture_default_str();
  sub->add_flag("--randomize", a->opt.randomize,
                "draw sensor levels, motor spread and start pose from the seed, around the robot's own values");
  sub->add_option("--laps", a->opt.laps, "laps of a closed track (oval), each reported")->check(CLI::Range(1, 100000));
  sub->add_option("--max-time-s", a->opt.max_time_s, "stop after this much simulated time (default: automatic)")
      ->check(CLI::Range(0.0, 36000.0));
  sub->add_option("--start-offset-cm", a->opt.start_lateral_cm, "start this far left (+) or right (-) of the line")
      ->check(CLI::Range(-200.0, 200.0));
  sub->add_option("--start-heading-deg", a->opt.start_heading_deg, "start turned by this much (+ = left)")
      ->check(CLI::Range(-180.0, 180.0));
  sub->add_option("--ambient-mv", a->opt.ambient_mv, "ambient infrared on the sensors (sunlight), mV")
      ->check(CLI::Range(0.0, 4000.0));
  sub->add_option("--set", a->opt.extra_commands, "extra firmware command before go, e.g. --set 'set kp 150'");
  sub->add_flag("--json", a->json, "print one JSON object instead of the table");
  sub->add_flag("--quiet", a->quiet, "no progress indication");
  sub->add_option("--out", a->out, "write summary.json, telemetry.log, path.csv and pictures here");
  add_elf_option(sub, &a->opt.elf);
  return Command{sub, [a] { return run(*a); }};
}

}  // namespace lmsim::cli
