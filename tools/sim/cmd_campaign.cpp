// pecman-sim campaign / campaign-merge: the paper's Monte-Carlo campaign.
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include "tools/sim/campaign/progress.hpp"
#include "tools/sim/campaign/summary.hpp"
#include "tools/sim/campaign/trial_runner.hpp"
#include "tools/sim/campaign/worker_pool.hpp"
#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"

namespace pecman::tools {
namespace {

namespace cp = sim::campaign;

constexpr const char* kHelp = R"(usage: pecman-sim campaign --scenarios all|NAME,... --trials N --out DIR
          [--strategies lazy-eager,swift] [--modes shared,independent] [--jobs J]
          [--shard i/n] [--resume] [--agents 4] [--pedestrians 30] [--seed-base 1]
          [--trial-timeout S] [--time-limit S] [--king on|off] [--no-timing] [--no-plots]
       pecman-sim campaign-merge --out DIR IN_DIR... [--no-plots]

Runs every (scenario, seed, strategy, mode) combination in worker processes
(--jobs, default: the number of CPUs) and appends one row per trial to
DIR/trials.csv as it finishes; a crash or timeout in one trial is recorded and
the campaign goes on. --resume skips trials already in DIR/trials.csv.
--shard i/n runs every n-th trial (a Slurm array task); campaign-merge joins
shard directories. At the end: DIR/summary.json, DIR/REPORT.md and the
figures DIR/fig3_strategies.png and DIR/fig4_perception.png.
Results depend only on each trial's key, never on --jobs or sharding.
)";

std::string machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " CPUs";
}

std::string commandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s.push_back(' ');
    s.append(argv[i]);
  }
  return s;
}

// A name given twice would run (or count) its trials twice: refused.
void refuseRepeats(const std::vector<std::string>& names, const std::string& option) {
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (!seen.insert(n).second)
      throw CliError(option + ": '" + n + "' is given twice (list each once)");
  }
}

std::vector<std::string> scenarioList(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    if (n == "all") {
      for (const auto& spec : sim::scenarioSpecs()) out.push_back(spec.name);
    } else if (!sim::findScenario(n)) {
      throw CliError("--scenarios: unknown scenario '" + n + "'");
    } else {
      out.push_back(n);
    }
  }
  refuseRepeats(out, "--scenarios");
  return out;
}

// Appends this invocation to DIR/runs.csv (a campaign resumed over several
// sessions keeps its true wall-clock) and returns the total over all lines.
std::pair<double, int> recordRun(const std::string& dir, std::time_t started, double wall_s, std::size_t trials,
                                 int jobs) {
  const std::string path = dir + "/runs.csv";
  const bool fresh = !std::filesystem::exists(path);
  {
    std::ofstream f(path, std::ios::app);
    if (fresh) f << "started_utc,wall_s,trials,jobs\n";
    char when[32];
    std::tm tm{};
    ::gmtime_r(&started, &tm);
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
    f << when << "," << wall_s << "," << trials << "," << jobs << "\n";
  }
  std::ifstream in(path);
  std::string line;
  double total = 0.0;
  int runs = 0;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto c1 = line.find(',');
    if (c1 == std::string::npos) continue;
    try {
      total += std::stod(line.substr(c1 + 1));
      ++runs;
    } catch (const std::exception&) {  // a hand-edited or cut line: not counted
    }
  }
  return {total, runs};
}

// Reads a trials.csv into `table` (one row per key); a conflict is an error.
void readTable(const std::string& csv, cp::TrialTable& table) {
  const std::size_t repeats = table.repeats;
  if (auto r = cp::readTrialsCsv(csv, table); !r) throw CliError(r.error().message);
  if (table.repeats > repeats) {
    std::fprintf(stderr,
                 "pecman-sim campaign: %s: %zu repeated rows of the same trial counted once\n",
                 csv.c_str(), table.repeats - repeats);
  }
}

void finishOutputs(const std::string& dir, const cp::RunInfo& info, bool plots) {
  cp::TrialTable table;
  readTable(dir + "/trials.csv", table);
  for (const std::string& p : cp::writeOutputs(dir, table.rows, info, plots)) {
    std::fprintf(stderr, "pecman-sim campaign: %s\n", p.c_str());
  }
}

// Rewrites a trials.csv with `rows` only (through a temporary file, so an
// interruption leaves the old file whole).
void rewriteTable(const std::string& csv, const std::vector<cp::TrialRow>& rows) {
  const std::string tmp = csv + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << cp::csvHeader() << "\n";
    for (const auto& r : rows) f << cp::toCsv(r) << "\n";
    if (!f.flush()) throw std::runtime_error(tmp + ": cannot write");
  }
  std::filesystem::rename(tmp, csv);
}

// --resume: the trials of `keys` that DIR/trials.csv does not hold yet.
// Refuses a directory recorded with another plan, rows that are not trials
// of this plan and conflicting rows (each named by file and line); an empty
// file or an interrupted last line holds nothing and is started afresh.
std::vector<cp::TrialKey> resumeTodo(const std::string& dir, const std::vector<cp::TrialKey>& keys,
                                     const std::string& plan) {
  const std::string csv = dir + "/trials.csv";
  std::ifstream pf(dir + "/campaign.plan");
  std::string old_plan;
  if (std::getline(pf, old_plan)) {
    if (const std::string diff = cp::planDifference(old_plan, plan); !diff.empty()) {
      throw CliError(
          "--resume: " + dir + "/campaign.plan records another trial plan (" + diff +
          "); resume with the recorded options, or run the new plan in another --out and "
          "join them with campaign-merge");
    }
  }
  cp::TrialTable table;
  if (!std::filesystem::is_regular_file(csv))
    throw CliError(csv + ": not a regular file (expected a trials.csv)");
  if (std::filesystem::file_size(csv) == 0) {
    std::fprintf(
        stderr,
        "pecman-sim campaign: %s is empty (0 bytes, no trial recorded): starting it afresh\n",
        csv.c_str());
  } else {
    readTable(csv, table);
  }
  const std::set<cp::TrialKey> wanted(keys.begin(), keys.end());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (!wanted.count(table.rows[i].key)) {
      throw CliError("--resume: " + table.where[i] + ": trial " + table.rows[i].key.id() +
                     " is not one of this campaign's trials (" + plan + ")");
    }
  }
  if (table.dropped_partial || table.repeats > 0 || table.rows.empty()) {
    rewriteTable(csv, table.rows);
    if (table.dropped_partial) {
      std::fprintf(stderr, "pecman-sim campaign: dropped an incomplete last line of %s\n",
                   csv.c_str());
    }
  }
  std::vector<cp::TrialKey> todo;
  for (const auto& k : keys) {
    if (!table.index.count(k)) todo.push_back(k);
  }
  std::fprintf(stderr, "pecman-sim campaign: resuming, %zu of %zu trials already done\n",
               keys.size() - todo.size(), keys.size());
  return todo;
}

}  // namespace

int cmdCampaign(int argc, char** argv) {
  CliArgs a(argc, argv, 2);
  if (a.flag("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto scenarios = scenarioList(a.list("--scenarios", {"all"}));
  const auto trials = a.integer("--trials", 1, 1'000'000);
  if (!trials) throw CliError("missing required option --trials N");
  const auto strategies = a.list("--strategies", {"lazy-eager", "swift"});
  for (const auto& s : strategies) {
    if (auto p = planner::parseStrategy(s); !p) throw CliError("--strategies: " + p.error().message);
  }
  refuseRepeats(strategies, "--strategies");
  const auto modes = a.list("--modes", {"shared", "independent"});
  refuseRepeats(modes, "--modes");
  for (const auto& m : modes) {
    if (m != "shared" && m != "independent") throw CliError("--modes: expected shared or independent, got '" + m + "'");
  }
  const int jobs = static_cast<int>(a.integer("--jobs", std::max(1u, std::thread::hardware_concurrency()), 1, 512));
  const std::string out = a.requiredText("--out");
  cp::Shard shard;
  if (auto s = a.text("--shard")) {
    auto parsed = cp::parseShard(*s);
    if (!parsed) throw CliError(parsed.error().message);
    shard = *parsed;
  }
  const bool resume = a.flag("--resume");
  const bool timing = !a.flag("--no-timing");
  const bool plots = !a.flag("--no-plots");
  const auto seed_base = static_cast<std::uint64_t>(a.integer("--seed-base", 1, 0, 1'000'000'000'000LL));
  const double trial_timeout = a.number("--trial-timeout", 3600.0);
  // The world options every trial shares (the key fills in the rest).
  WorldOptions base;
  base.agents = static_cast<int>(a.integer("--agents", 4, 1, 4));
  base.config.pedestrians = static_cast<int>(a.integer("--pedestrians", 30, 0, 10000));
  base.config.time_limit = a.number("--time-limit", base.config.time_limit);
  const std::string king = a.text("--king", "on");
  if (king != "on" && king != "off") throw CliError("--king expects on or off");
  base.king = king == "on";
  a.finish();
  if (!(trial_timeout > 0)) throw CliError("--trial-timeout must be > 0 s");

  std::filesystem::create_directories(out);
  const std::string csv = out + "/trials.csv";
  auto keys = cp::shardOf(cp::enumerateTrials(scenarios, static_cast<int>(*trials), seed_base, strategies, modes), shard);
  // The options every row depends on; a resume with other options would mix
  // incomparable trials in one table.
  const std::string settings = "agents=" + std::to_string(base.agents) +
                               " pedestrians=" + std::to_string(base.config.pedestrians) +
                               " time-limit=" + std::to_string(base.config.time_limit) +
                               " king=" + king + " timing=" + (timing ? "on" : "off");
  const std::string settings_file = out + "/campaign.settings";
  const std::size_t planned = keys.size();
  const std::string plan =
      cp::planLine(scenarios, static_cast<int>(*trials), seed_base, strategies, modes, shard);
  if (std::filesystem::exists(csv)) {
    if (!resume) throw CliError(csv + " exists: add --resume to continue it, or choose another --out");
    std::ifstream sf(settings_file);
    std::string old_settings;
    std::getline(sf, old_settings);
    if (sf && old_settings != settings) {
      throw CliError("--resume: " + csv + " was made with " + old_settings + ", not " + settings);
    }
    keys = resumeTodo(out, keys, plan);
  } else {
    std::ofstream f(csv);
    f << cp::csvHeader() << "\n";
  }
  std::ofstream(out + "/campaign.plan", std::ios::trunc) << plan << "\n";
  std::ofstream(settings_file, std::ios::trunc) << settings << "\n";
  std::FILE* f = std::fopen(csv.c_str(), "a");
  if (!f) throw std::runtime_error("cannot append to " + csv);
  const auto start = std::chrono::steady_clock::now();
  const std::time_t started = std::time(nullptr);
  std::map<std::string, int> counts;
  std::size_t done = 0;
  cp::Progress progress(keys.size(), stderr);
  auto extra = [&] {
    return "ok " + std::to_string(counts["ok"]) + ", crash " + std::to_string(counts["crash"]) +
           ", timeout " + std::to_string(counts["timeout"]) + ", error " + std::to_string(counts["error"]);
  };
  // Each worker process gets its own copy (fork) of the empty cache.
  sim::PlannerCache cache;
  // Workers allocate and free planners of tens of MB per trial. Keeping the
  // freed memory in the process instead of handing it back to the kernel
  // spares the next trial its page faults (11 % less CPU measured on
  // University trials; the results cannot change). Inherited by the forks.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  const bool completed = cp::runTrials(
      keys, [&](const cp::TrialKey& k) { return cp::runCampaignTrial(k, base, timing, &cache); },
      [&](const cp::TrialRow& row) {
        std::fputs((cp::toCsv(row) + "\n").c_str(), f);
        std::fflush(f);
        ++counts[row.status];
        progress.update(++done, extra());
        return true;
      },
      cp::PoolOptions{jobs, trial_timeout});
  progress.finish(done, extra());
  ::fsync(::fileno(f));
  std::fclose(f);
  cp::RunInfo info;
  info.wall_clock_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::tie(info.wall_clock_total_s, info.runs) = recordRun(out, started, info.wall_clock_s, done, jobs);
  info.jobs = jobs;
  info.interrupted = !completed;
  info.planned = planned;
  info.command = commandLine(argc, argv);
  info.machine = machine();
  finishOutputs(out, info, plots);
  std::printf("campaign: %zu trials run (%s) in %s -> %s/\n", done, extra().c_str(),
              cp::formatDuration(info.wall_clock_s).c_str(), out.c_str());
  return completed ? 0 : 130;
}

int cmdCampaignMerge(int argc, char** argv) {
  std::string out;
  std::vector<std::string> inputs;
  bool plots = true;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--no-plots") {
      plots = false;
    } else if (arg == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (arg.rfind("--", 0) == 0) {
      throw CliError("unknown option " + arg);
    } else {
      inputs.push_back(arg);
    }
  }
  if (out.empty()) throw CliError("missing required option --out DIR");
  if (inputs.empty()) throw CliError("give at least one input directory");
  // Shards of one campaign share its settings; rows made with other options
  // must not be mixed into one table.
  std::string settings;
  for (const std::string& in : inputs) {
    std::ifstream sf(in + "/campaign.settings");
    std::string line;
    if (!std::getline(sf, line)) continue;  // older directories have none
    if (settings.empty()) settings = line;
    if (line != settings) {
      throw CliError(in + " was made with " + line + ", the others with " + settings);
    }
  }
  // One row per trial over all inputs; the same trial with two results is
  // an error naming both lines.
  cp::TrialTable merged;
  for (const std::string& in : inputs) {
    merged.dropped_partial = false;
    readTable(in + "/trials.csv", merged);
    if (merged.dropped_partial) {
      std::fprintf(stderr,
                   "pecman-sim campaign-merge: ignored an incomplete last line of %s/trials.csv\n",
                   in.c_str());
    }
  }
  std::filesystem::create_directories(out);
  std::vector<cp::TrialRow> sorted;
  for (const auto& [key, i] : merged.index) sorted.push_back(merged.rows[i]);
  if (!settings.empty()) std::ofstream(out + "/campaign.settings", std::ios::trunc) << settings << "\n";
  rewriteTable(out + "/trials.csv", sorted);
  cp::RunInfo info;
  info.command = commandLine(argc, argv);
  finishOutputs(out, info, plots);
  std::printf("campaign-merge: %zu trials from %zu directories -> %s/\n", sorted.size(), inputs.size(), out.c_str());
  return 0;
}

}  // namespace pecman::tools
