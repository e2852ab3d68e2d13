// lmsim soak: an hour (by default) of laps on a closed track; fails (exit 1)
// when something that must hold for the hour does not (sim/twin/soak.h).
#include <iostream>

#include "commands.h"
#include "sim/twin/soak.h"
#include "sim/world/robot_spec.h"

namespace lmsim::cli {
namespace {

struct SoakArgs {
  twin::SoakOptions o;
  std::string robot;
  bool json = false;
};

int run(SoakArgs& a) {
  if (!a.robot.empty()) a.o.twin.robot = world::load_robot_file(a.robot);
  const twin::SoakReport r = twin::run_soak(a.o);
  if (a.json) std::cout << twin::soak_json(r).dump() << "\n";
  else twin::print_soak(std::cout, r);
  return r.problems.empty() ? 0 : 1;
}

}  // namespace

Command add_soak(CLI::App& app) {
  auto a = std::make_shared<SoakArgs>();
  CLI::App* sub = app.add_subcommand("soak", "a long run: laps of a closed track for an hour; checks that nothing drifts, "
                                             "leaks or is missed (exit 1 if something is)");
  CLI::Option* minutes =
      sub->add_option("--minutes", a->o.minutes, "simulated minutes")->check(CLI::Range(1.0, 600.0))->capture_default_str();
  sub->add_option_function<double>(
         "--hours", [a](double h) { a->o.minutes = h * 60.0; }, "simulated hours (instead of --minutes)")
      ->check(CLI::Range(1.0 / 60.0, 10.0))
      ->excludes(minutes);
  sub->add_option("--track", a->o.twin.track, "a closed track: built-in oval or a JSON file that ends where it starts")
      ->capture_default_str();
  sub->add_option("--pwm", a->o.twin.base_pwm, "base PWM, 0..255")->check(CLI::Range(0, 255));
  sub->add_option("--config", a->o.twin.config, "tuned (default), paper, or a JSON file")->capture_default_str();
  sub->add_option("--robot", a->robot, "robot file (docs/twin.md)");
  sub->add_option("--seed", a->o.twin.seed, "noise seed")->capture_default_str();
  sub->add_flag("--json", a->json, "one JSON object, every lap in it");
  add_elf_option(sub, &a->o.twin.elf);
  return Command{sub, [a] { return run(*a); }};
}

}  // namespace lmsim::cli
