#include "cli/montecarlo_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <filesystem>
#include <set>

#include "cli/montecarlo_table.hpp"
#include "cli/run_recorder.hpp"
#include "core/hex.hpp"
#include "core/simulator.hpp"
#include "core/statistics.hpp"
#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"
#ifdef UAVSIM_WITH_DDS
#include "cli/launch.hpp"
#endif

namespace uavsim::cli {
namespace {

struct Options {
  std::vector<std::string> scenarios;
  std::uint64_t runs = 100;
  std::uint64_t seed = 1;
  std::string modes = "interval";
  bool in_process = false;
  unsigned jobs = 0;
  std::string markdown;
  std::string runs_csv;
  bool no_perturb = false;
  std::string record;  // the runs go into this run record
#ifdef UAVSIM_WITH_DDS
  RunDistributedArgs dds;  // distributed: --domain, --profiles, -v ...
#endif
};

double NowUs() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The mode that keeps each scenario file's own algorithm section.
constexpr const char* kScenarioMode = "scenario";

std::vector<std::string> SplitModes(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

class Progress {
 public:
  explicit Progress(std::uint64_t total) : total_(total), tty_(isatty(STDERR_FILENO)), start_(NowUs()) {}
  void Tick() {
    const std::uint64_t done = ++done_;
    std::lock_guard<std::mutex> lock(mu_);
    const double elapsed_s = (NowUs() - start_) * 1e-6;
    const double eta_s = done ? elapsed_s / done * (total_ - done) : 0.0;
    const int pct = static_cast<int>(100 * done / total_);
    if (tty_) {
      const int width = 30, filled = width * pct / 100;
      std::fprintf(stderr, "\r[%s%s] %3d%% %llu/%llu runs, %.1f s elapsed, ETA %.1f s",
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), pct,
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), elapsed_s, eta_s);
      if (done == total_) std::fprintf(stderr, "\n");
    } else if (pct / 10 != last_decile_ || done == total_) {
      last_decile_ = pct / 10;
      std::fprintf(stderr, "montecarlo: %llu/%llu runs (%d%%), %.1f s elapsed, ETA %.1f s\n",
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), pct, elapsed_s,
                   eta_s);
    }
  }
  double ElapsedS() const { return (NowUs() - start_) * 1e-6; }

 private:
  std::uint64_t total_;
  bool tty_;
  double start_;
  std::atomic<std::uint64_t> done_{0};
  std::mutex mu_;
  int last_decile_ = -1;
};

// One in-process run. With a record, its steps are kept and written under
// `record_mu` once it is done (the runs of a study run in parallel; SQLite
// takes one writer at a time).
core::RunSummary RunOne(const core::Scenario& s, std::uint64_t seed, bool perturb, const std::string& record,
                        std::mutex& record_mu) {
  std::vector<double> compute;
  core::RunOptions o;
  o.keep_states = !record.empty();
  o.keep_decisions = !record.empty();
  o.perturb = perturb;
  o.now_us = NowUs;
  const core::RunResult r = core::RunInProcess(s, seed, o, [&](const core::StepRecord& rec) {
    if (rec.step == 0) return;
    for (std::size_t a = 0; a < rec.compute_us.size(); ++a) {
      // Agents that did not step (arrived) report 0 and are not counted.
      if (rec.compute_us[a] > 0.0) compute.push_back(rec.compute_us[a]);
    }
  });
  if (!record.empty()) {
    std::lock_guard<std::mutex> lock(record_mu);
    core::RunOptions replay = o;
    RunRecorder recorder(record, s, seed, replay);
    const auto add = recorder.OnStep();
    for (const core::StepRecord& rec : r.steps) add(rec);
    recorder.Finish(r);
  }
  return core::Summarize(r.outcome, std::move(compute));
}

// What one recorded run contributes to the table, from the run record.
core::RunSummary SummaryFromRecord(const record::RecordReader& reader, std::int64_t run_id) {
  const record::RunRow run = reader.Run(run_id);
  if (!run.outcome)
    throw std::runtime_error("run " + std::to_string(run_id) + " of " + reader.path() + " has no outcome");
  core::RunSummary s;
  s.seed = run.seed;
  s.agents = run.agent_count;
  s.collisions = run.outcome->collisions;
  s.waypoints_reached = run.outcome->waypoints_reached;
  s.waypoints_total = run.waypoints_total;
  s.state_hash = std::stoull(run.outcome->state_hash, nullptr, 16);
  for (const record::AgentRow& a : reader.Agents(run_id)) {
    if (a.collisions > 0) ++s.agents_in_collision;
  }
  const auto pairs = reader.Pairs(run_id);
  s.min_clearance_m = pairs.empty() ? 0.0 : pairs.front().min_clearance_m;
  for (const auto& p : pairs) s.min_clearance_m = std::min(s.min_clearance_m, p.min_clearance_m);
  for (const core::StepRecord& rec : reader.Steps(run_id)) {
    if (rec.step == 0) continue;
    for (double us : rec.compute_us) {
      if (us > 0.0) s.compute_us.push_back(us);
    }
  }
  return s;
}

int PrintTable(const Options& opt, std::vector<TableRow>& rows,
               const std::vector<std::vector<core::RunSummary>>& results, const std::string& how, double wall_s);

#ifdef UAVSIM_WITH_DDS
// Distributed: per scenario and mode, one set of processes (the monitor, an
// agent process per agent, the world) serves all the runs, so discovery is
// paid once per cell. The monitor writes every run into the run record
// (a temporary one without --record); the table is computed from it, and
// each run's recorded hash is checked against the world's.
int RunDistributedStudy(const Options& opt, const std::vector<core::Scenario>& cells,
                        std::vector<std::vector<core::RunSummary>>& results) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("uavsim-montecarlo-" + std::to_string(::getpid()));
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } cleanup{tmp};
  fs::create_directories(tmp);
  const std::string record = opt.record.empty() ? (tmp / "runs.db").string() : opt.record;
  Progress progress(cells.size() * opt.runs);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string path = (tmp / ("cell-" + std::to_string(c) + ".yaml")).string();
    {
      std::ofstream f(path);
      f << loader::ScenarioToYaml(cells[c]);
      if (!f) throw std::runtime_error("cannot write " + path);
    }
    RunDistributedArgs a = opt.dds;
    a.scenario_path = path;
    a.seed = opt.seed;
    a.runs = static_cast<std::uint32_t>(opt.runs);
    a.perturb = !opt.no_perturb;
    a.record_path = record;
    a.out_dir = (tmp / "out").string();
    a.step_progress = false;
    std::vector<OutcomeFields> outcomes;
    const int rc = LaunchDistributed(a, outcomes, [&](const OutcomeFields&) { progress.Tick(); });
    if (rc != 0 || outcomes.size() != opt.runs) {
      std::cerr << "uavsim: error: montecarlo: " << cells[c].name << ": the distributed study stopped after "
                << outcomes.size() << " of " << opt.runs << " runs (exit " << rc << ")\n";
      return rc != 0 ? rc : 1;
    }
    const record::RecordReader reader(record);
    std::map<std::string, std::int64_t> by_source;
    for (const record::RunRow& row : reader.Runs()) by_source[row.source_run_id] = row.run_id;
    for (std::uint64_t i = 0; i < opt.runs; ++i) {
      const OutcomeFields& o = outcomes[i];
      const std::string run = core::Hex16(o.run_id);
      const auto it = by_source.find(run);
      if (it == by_source.end()) {
        std::cerr << "uavsim: error: montecarlo: run " << run << " (seed " << o.seed << ") is not in " << record
                  << "\n";
        return 1;
      }
      core::RunSummary summary = SummaryFromRecord(reader, it->second);
      if (o.state_hash != summary.state_hash || o.seed != opt.seed + i) {
        std::cerr << "uavsim: error: montecarlo: run " << run << ": the record says seed " << summary.seed << " hash "
                  << core::Hex16(summary.state_hash) << ", the world seed " << o.seed << " hash "
                  << core::Hex16(o.state_hash) << "\n";
        return 1;
      }
      const auto gaps = reader.Gaps(it->second);
      if (!gaps.empty()) {
        std::cerr << "uavsim: warning: montecarlo: run " << run << " (seed " << o.seed << ") has " << gaps.size()
                  << " gap(s) in " << record << "; its compute times are partial\n";
      }
      results[c][i] = std::move(summary);
    }
  }
  return 0;
}
#endif

int Run(const Options& opt) {
#ifndef UAVSIM_WITH_DDS
  if (!opt.in_process) {
    std::cerr << "uavsim: error: montecarlo: only --in-process is available in this build\n";
    return 2;
  }
#endif
  const std::vector<std::string> modes = SplitModes(opt.modes);
  if (modes.empty()) {
    std::cerr << "uavsim: error: montecarlo: --modes is empty\n";
    return 2;
  }
  for (const std::string& m : modes) {
    if (m != kScenarioMode && !core::PresetConfig(m)) {
      std::cerr << "uavsim: error: montecarlo: --modes: unknown mode '" << m
                << "' (known: off, point, orca, interval-paper, interval-greedy, interval-free-heading, interval-v4, "
                   "interval-v5, interval, "
                   "scenario)\n";
      return 2;
    }
  }
  if (opt.runs == 0) {
    std::cerr << "uavsim: error: montecarlo: --runs must be >= 1\n";
    return 2;
  }
  // Load everything first: a bad file stops before any run.
  std::vector<core::Scenario> scenarios;
  for (const std::string& p : opt.scenarios) scenarios.push_back(loader::LoadScenarioFile(p));

  struct Job {
    std::size_t cell;  // scenario x mode
    std::uint64_t run;
  };
  std::vector<core::Scenario> cells;
  std::vector<TableRow> rows;
  for (const core::Scenario& s : scenarios) {
    for (const std::string& m : modes) {
      core::Scenario c = s;
      if (m != kScenarioMode) {
        c.algorithm = *core::PresetConfig(m);
        c.algorithm.sensor = s.algorithm.sensor;  // the scenario's sensors, the mode's algorithm
      }
      cells.push_back(c);
      rows.push_back({s.name, m, static_cast<std::uint32_t>(s.agents.size()), {}});
    }
  }
  std::vector<std::vector<core::RunSummary>> results(cells.size(), std::vector<core::RunSummary>(opt.runs));
#ifdef UAVSIM_WITH_DDS
  if (!opt.in_process) {
    const double start_us = NowUs();
    const int rc = RunDistributedStudy(opt, cells, results);
    if (rc != 0) return rc;
    return PrintTable(opt, rows, results, "distributed (an agent process per agent)", (NowUs() - start_us) * 1e-6);
  }
#endif
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (std::uint64_t i = 0; i < opt.runs; ++i) jobs.push_back({c, i});
  }
  const unsigned threads = opt.jobs ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex err_mu;
  std::mutex record_mu;
  std::string error;
  auto worker = [&]() {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        results[jobs[j].cell][jobs[j].run] =
            RunOne(cells[jobs[j].cell], opt.seed + jobs[j].run, !opt.no_perturb, opt.record, record_mu);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_mu);
        error = e.what();
      }
      progress.Tick();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (!error.empty()) {
    std::cerr << "uavsim: error: montecarlo: a run failed: " << error << "\n";
    return 1;
  }
  return PrintTable(opt, rows, results, "in-process on " + std::to_string(threads) + " threads", progress.ElapsedS());
}

int PrintTable(const Options& opt, std::vector<TableRow>& rows,
               const std::vector<std::vector<core::RunSummary>>& results, const std::string& how, double wall_s) {
  for (std::size_t c = 0; c < rows.size(); ++c) rows[c].stats = core::Aggregate(results[c]);
  std::ostringstream header;
  header << "Monte Carlo: " << opt.runs << " runs per scenario and mode, seeds " << opt.seed << ".."
         << opt.seed + opt.runs - 1 << (opt.no_perturb ? ", unperturbed" : ", perturbed initial states") << ", " << how;
  if (wall_s > 0.0) header << ", " << wall_s << " s wall";
  if (!opt.record.empty()) header << "; runs recorded in " << opt.record;
  header << "\n\n";
  const std::string table = header.str() + FormatMarkdownTable(rows);
  std::cout << table;
  if (!opt.markdown.empty()) {
    const std::string tmp = opt.markdown + ".tmp";
    {
      std::ofstream f(tmp);
      f << table;
      if (!f) {
        std::cerr << "uavsim: error: montecarlo: cannot write " << opt.markdown << "\n";
        return 1;
      }
    }
    std::rename(tmp.c_str(), opt.markdown.c_str());  // nothing half-written
  }
  if (!opt.runs_csv.empty()) {
    // One line per run: what the pictures of docs/RESULTS.md are drawn from.
    const std::string tmp = opt.runs_csv + ".tmp";
    {
      std::ofstream f(tmp);
      f << "scenario,mode,seed,collisions,waypoints_reached,waypoints_total,min_clearance_m\n";
      for (std::size_t c = 0; c < rows.size(); ++c) {
        for (const core::RunSummary& r : results[c]) {
          f << rows[c].scenario << ',' << rows[c].mode << ',' << r.seed << ',' << r.collisions << ','
            << r.waypoints_reached << ',' << r.waypoints_total << ',' << r.min_clearance_m << '\n';
        }
      }
      if (!f) {
        std::cerr << "uavsim montecarlo: cannot write " << opt.runs_csv << "\n";
        return 1;
      }
    }
    std::rename(tmp.c_str(), opt.runs_csv.c_str());
  }
  return 0;
}

}  // namespace

std::function<int()> AddMonteCarloCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("montecarlo", "Monte-Carlo study: many perturbed runs per scenario and mode");
  cmd->add_option("scenarios", opt->scenarios, "Scenario YAML files")->required();  // the loader checks them
  // Bad values are usage errors (CLI11 prints the usage, exit 2) before any file is read.
  cmd->add_option("--runs", opt->runs, "Runs per scenario and mode (1..1000000)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000}))
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Seed of the first run (run i uses seed + i)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--modes", opt->modes,
                  "Comma-separated: off, point, orca, interval-paper, interval-greedy, interval-free-heading, "
                  "interval-v4, interval-v5, interval, scenario (the file's own algorithm)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            const std::vector<std::string> modes = SplitModes(value);
            if (modes.empty()) return "--modes is empty";
            for (const std::string& m : modes) {
              if (m != kScenarioMode && !core::PresetConfig(m)) {
                return "unknown mode '" + m +
                       "' (known: off, point, orca, interval-paper, interval-greedy, interval-free-heading, "
                       "interval-v4, interval-v5, interval, "
                       "scenario)";
              }
            }
            return "";
          },
          "MODE[,MODE...]"))
      ->capture_default_str();
  cmd->add_flag("--in-process", opt->in_process,
                "Run in this process on all cores (default: distributed, an agent process per agent)");
  cmd->add_option("--jobs", opt->jobs, "Threads (default: all cores; at most 256)")->check(CLI::Range(0u, 256u));
  cmd->add_option("--markdown", opt->markdown, "Also write the table to this Markdown file");
  cmd->add_option("--runs-csv", opt->runs_csv,
                  "Also write one CSV line per run (seed, collisions, way-points, min clearance)");
  cmd->add_flag("--no-perturb", opt->no_perturb, "Do not perturb the initial states (noise only)");
  cmd->add_option("--record", opt->record, "Write every run into this SQLite run record (created or appended to)");
#ifdef UAVSIM_WITH_DDS
  cmd->add_option("--domain", opt->dds.domain_id,
                  "Distributed: DDS domain id (default: from the pid, 1..99; the tests use 100..232)")
      ->check(CLI::Range(0, 232));
  dds::AddSharedNodeOptions(*cmd, opt->dds.node);
  cmd->add_flag("-v", opt->dds.verbosity, "Distributed: more output from the processes (repeatable)");
#endif
  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
