#include "sim/experiment/runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "sim/error.h"
#include "sim/experiment/process_pool.h"
#include "sim/experiment/progress.h"
#include "sim/experiment/trial_json.h"
#include "sim/world/track.h"

namespace lmsim::experiment {
namespace {

// A rough cost of a trial in simulated seconds, to hand out the long ones
// first (the pool's last task then ends about when the others do).
double expected_s(const TrialSpec& s) {
  if (s.max_time_s > 0) return s.max_time_s;
  const double v = std::max(0.05, 0.003 * (s.base_pwm - 16.7));  // the twin's nominal speed, m/s
  return world::Track::from_json_text(s.track_json, "track_json").length_cm() / 100 / v;
}

// `indices` reordered longest first (ties in the given order).
std::vector<size_t> longest_first(std::vector<size_t> indices, const std::vector<double>& cost) {
  std::stable_sort(indices.begin(), indices.end(), [&cost](size_t a, size_t b) { return cost[a] > cost[b]; });
  return indices;
}

std::string failure_text(const std::string& raw) { return raw.empty() ? "no result" : raw.substr(1); }

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &tail) != 2 || s.count < 1 || s.index < 1 ||
      s.index > s.count)
    throw SimError("--shard: expected K/N with 1 <= K <= N (e.g. 2/4), got '" + text + "'");
  return s;
}

TrialList distinct_trials(const Plan& plan) {
  TrialList list;
  std::map<std::string, size_t> index_of, robot_of;
  for (const Group& g : plan.groups) {
    std::vector<size_t>& s = list.slots[g.name];
    for (const TrialSpec& t : g.trials) {
      ++list.requested;
      auto it = index_of.find(spec_key(t));
      if (it == index_of.end()) {
        it = index_of.emplace(spec_key(t), list.trials.size()).first;
        list.trials.push_back(t);
        const auto r = robot_of.emplace(calibration_key(t), robot_of.size()).first;
        list.robot.push_back(r->second);
        list.first_use.push_back(g.name + ":" + std::to_string(s.size()));
      }
      s.push_back(it->second);
    }
  }
  list.robots = robot_of.size();
  return list;
}

std::vector<size_t> shard_trials(const TrialList& list, Shard shard) {
  std::vector<size_t> out;
  for (size_t i = 0; i < list.trials.size(); ++i)
    if (static_cast<int>(list.robot[i] % static_cast<size_t>(shard.count)) == shard.index - 1) out.push_back(i);
  return out;
}

std::map<size_t, TrialRecord> run_trials(const TrialList& list, const std::vector<size_t>& which,
                                         const RunOptions& opt, RunStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  RunStats st;
  PoolOptions po;
  po.jobs = opt.jobs;

  // 1. One calibration per robot: its first trial's spec stands for it.
  std::map<size_t, size_t> first_of_robot;  // robot -> distinct trial
  for (size_t i : which) first_of_robot.emplace(list.robot[i], i);
  std::vector<size_t> robots, robot_trial;
  for (const auto& [robot, trial] : first_of_robot) {
    robots.push_back(robot);
    robot_trial.push_back(trial);
  }
  if (!opt.quiet) std::fprintf(stderr, "lmsim: calibrating %zu robots (cal auto on the mat, save)\n", robots.size());
  Progress cal_progress(robots.size(), opt.tty, opt.quiet);
  po.on_done = [&cal_progress](size_t done, size_t) { cal_progress.update(done); };
  const std::vector<std::string> cal_raw = run_in_processes(
      robots.size(),
      [&](size_t k) { return calibrated_to_json(calibrate_trial(list.trials[robot_trial[k]])).dump(); }, po);
  cal_progress.finish();
  std::map<size_t, twin::Calibrated> calibrated;  // robot -> its saved EEPROM
  std::map<size_t, std::string> cal_error;
  for (size_t k = 0; k < robots.size(); ++k) {
    try {
      if (!cal_raw[k].empty() && cal_raw[k][0] == '!') throw SimError(failure_text(cal_raw[k]));
      const twin::Calibrated c = calibrated_from_json(nlohmann::json::parse(cal_raw[k]));
      st.calibration_simulated_s += c.sim_time_s;
      st.worker_wall_s += c.wall_time_s;
      calibrated[robots[k]] = c;
    } catch (const std::exception& e) {
      cal_error[robots[k]] = std::string("calibration: ") + e.what();
    }
  }
  st.calibrations = robots.size();

  // 2. The trials, each booting with its robot's EEPROM; the long ones first.
  std::vector<double> cost(list.trials.size(), 0);
  for (size_t i : which) cost[i] = expected_s(list.trials[i]);
  const std::vector<size_t> order = longest_first(which, cost);
  if (!opt.quiet) std::fprintf(stderr, "lmsim: running %zu trials\n", order.size());
  Progress progress(order.size(), opt.tty, opt.quiet);
  po.on_done = [&progress](size_t done, size_t) { progress.update(done); };
  const std::vector<std::string> raw = run_in_processes(
      order.size(),
      [&](size_t k) {
        const size_t i = order[k];
        const auto c = calibrated.find(list.robot[i]);
        if (c == calibrated.end()) return "!" + cal_error.at(list.robot[i]);
        return record_to_json(run_trial(list.trials[i], &c->second)).dump();
      },
      po);
  progress.finish();

  std::map<size_t, TrialRecord> records;
  for (size_t k = 0; k < order.size(); ++k) {
    TrialRecord& r = records[order[k]];
    if (!raw[k].empty() && raw[k][0] == '!') {
      r.ok = false;
      r.error = failure_text(raw[k]);
    } else {
      try {
        r = record_from_json(nlohmann::json::parse(raw[k]));
      } catch (const std::exception& e) {
        r.ok = false;
        r.error = std::string("unreadable result: ") + e.what();
      }
    }
  }
  add_record_stats(list, records, st);
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats) *stats = st;
  return records;
}

void add_record_stats(const TrialList& list, const std::map<size_t, TrialRecord>& records, RunStats& st) {
  for (const auto& [i, r] : records) {  // in distinct order: the same failures listed whatever the pool did
    if (!r.ok) {
      ++st.trials_failed;
      if (st.failures.size() < 5) st.failures.push_back("--trial " + list.first_use.at(i) + ": " + r.error);
    }
    st.simulated_s += r.sim_time_s;
    st.worker_wall_s += r.wall_time_s;
  }
  st.trials_run += records.size();
}

Results assemble(const TrialList& list, const std::map<size_t, TrialRecord>& records) {
  Results res;
  for (const auto& [name, idx] : list.slots) {
    std::vector<TrialRecord>& out = res[name];
    for (size_t k = 0; k < idx.size(); ++k) {
      const auto it = records.find(idx[k]);
      if (it == records.end())
        throw SimError("no result for trial " + name + ":" + std::to_string(k) + " (a part of the run is missing)");
      out.push_back(it->second);
    }
  }
  return res;
}

Results run_plan(const Plan& plan, const RunOptions& opt, RunStats* stats) {
  const TrialList list = distinct_trials(plan);
  std::vector<size_t> all(list.trials.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  RunStats st;
  const Results res = assemble(list, run_trials(list, all, opt, &st));
  st.trials_requested = list.requested;
  if (stats) *stats = st;
  return res;
}

}  // namespace lmsim::experiment
