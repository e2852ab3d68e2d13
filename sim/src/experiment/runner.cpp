#include "sim/experiment/runner.h"

#include <chrono>

#include "sim/experiment/process_pool.h"
#include "sim/experiment/progress.h"
#include "sim/experiment/trial_json.h"

namespace lmsim::experiment {

Results run_plan(const Plan& plan, const RunOptions& opt, RunStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const TrialSpec*> unique;
  std::map<std::string, size_t> index_of;
  std::map<std::string, std::vector<size_t>> slots;  // group -> unique index per trial
  std::vector<std::string> first_use;                  // unique index -> "group:k", for --trial
  size_t requested = 0;
  for (const Group& g : plan.groups) {
    std::vector<size_t>& s = slots[g.name];
    for (const TrialSpec& t : g.trials) {
      ++requested;
      const std::string key = spec_key(t);
      auto it = index_of.find(key);
      if (it == index_of.end()) {
        it = index_of.emplace(key, unique.size()).first;
        unique.push_back(&t);
        first_use.push_back(g.name + ":" + std::to_string(s.size()));
      }
      s.push_back(it->second);
    }
  }

  Progress progress(unique.size(), opt.tty, opt.quiet);
  PoolOptions po;
  po.jobs = opt.jobs;
  po.on_done = [&progress](size_t done, size_t) { progress.update(done); };
  const std::vector<std::string> raw = run_in_processes(
      unique.size(), [&unique](size_t i) { return record_to_json(run_trial(*unique[i])).dump(); }, po);
  progress.finish();

  std::vector<TrialRecord> records(raw.size());
  RunStats st;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!raw[i].empty() && raw[i][0] == '!') {
      records[i].ok = false;
      records[i].error = raw[i].substr(1);
    } else {
      try {
        records[i] = record_from_json(nlohmann::json::parse(raw[i]));
      } catch (const std::exception& e) {
        records[i].ok = false;
        records[i].error = std::string("unreadable result: ") + e.what();
      }
    }
    if (!records[i].ok) {
      ++st.trials_failed;
      if (st.failures.size() < 5) st.failures.push_back("--trial " + first_use[i] + ": " + records[i].error);
    }
    st.simulated_s += records[i].sim_time_s;
    st.worker_wall_s += records[i].wall_time_s;
  }
  Results res;
  for (const auto& [name, idx] : slots) {
    std::vector<TrialRecord>& out = res[name];
    for (size_t i : idx) out.push_back(records[i]);
  }
  st.trials_requested = requested;
  st.trials_run = unique.size();
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats) *stats = st;
  return res;
}

}  // namespace lmsim::experiment
