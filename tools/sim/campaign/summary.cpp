#include "tools/sim/campaign/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "shared/core/rng.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::sim::campaign {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string groupKey(const TrialKey& k) { return k.scenario + "|" + k.strategy + "|" + k.mode; }

// Median by selection (reorders v).
double medianInPlace(std::vector<double>& v) {
  const std::size_t n = v.size();
  if (n == 0) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (n % 2) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

// Numbers the PECMAN paper states in its text (figures give no values).
struct PaperNumber {
  const char* scenario;
  const char* what;
  double value;
};
const PaperNumber kPaper[] = {
    {"hospital", "rebuilds lazy-eager", 34.0}, {"hospital", "rebuilds swift", 102.7},
    {"campus", "rebuilds lazy-eager", 54.9},   {"campus", "rebuilds swift", 121.3},
    {"university", "rebuilds shared", 22.8},   {"university", "rebuilds independent", 11.3},
    {"university", "team time shared", 140.6}, {"university", "team time independent", 148.1},
};

std::string fmt(double v, int prec = 1) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

}  // namespace

std::map<std::string, GroupStats> aggregate(const std::vector<TrialRow>& rows) {
  struct Acc {
    std::vector<double> team, rebuilds, replans, replan_ms, wall_ms, cpu_ms;
    std::vector<std::vector<double>> per_agent;
    int ok = 0, failed = 0, success = 0, coll = 0, ped = 0, rob = 0;
  };
  std::map<std::string, Acc> acc;
  // Sums in key order: the same table gives the same bits whatever order its
  // rows were written in (jobs, shards, resumes).
  std::vector<const TrialRow*> sorted;
  for (const TrialRow& r : rows) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const TrialRow* a, const TrialRow* b) { return a->key < b->key; });
  for (const TrialRow* rp : sorted) {
    const TrialRow& r = *rp;
    Acc& a = acc[groupKey(r.key)];
    if (r.status != "ok") {
      ++a.failed;
      continue;
    }
    ++a.ok;
    a.success += r.success;
    a.team.push_back(r.team_time_s);
    a.rebuilds.push_back(r.rebuilds);
    a.replans.push_back(r.replans);
    a.replan_ms.push_back(r.replan_ms);
    a.wall_ms.push_back(r.wall_ms);
    a.cpu_ms.push_back(r.cpu_ms);
    a.coll += r.collisions;
    a.ped += r.ped_collisions;
    a.rob += r.robot_collisions;
    if (a.per_agent.size() < r.agent_time_s.size()) a.per_agent.resize(r.agent_time_s.size());
    for (std::size_t i = 0; i < r.agent_time_s.size(); ++i) a.per_agent[i].push_back(r.agent_time_s[i]);
  }
  std::map<std::string, GroupStats> out;
  for (auto& [key, a] : acc) {
    GroupStats g;
    g.trials = a.ok;
    g.failed = a.failed;
    g.success_rate = a.ok ? static_cast<double>(a.success) / a.ok : 0.0;
    g.team_time_median = median(a.team);
    g.team_time_mean = mean(a.team);
    g.rebuilds_mean = mean(a.rebuilds);
    g.rebuilds_median = median(a.rebuilds);
    g.replans_mean = mean(a.replans);
    g.replan_ms_mean = mean(a.replan_ms);
    g.wall_ms_mean = mean(a.wall_ms);
    g.cpu_ms_mean = mean(a.cpu_ms);
    g.collisions = a.coll;
    g.ped_collisions = a.ped;
    g.robot_collisions = a.rob;
    // Fairness gap: slowest minus fastest agent *median* completion time.
    double lo = 0.0, hi = 0.0;
    bool first = true;
    for (const auto& times : a.per_agent) {
      const double m = median(times);
      lo = first ? m : std::min(lo, m);
      hi = first ? m : std::max(hi, m);
      first = false;
    }
    g.fairness_gap = hi - lo;
    out[key] = g;
  }
  return out;
}

std::map<std::string, PairStats> perceptionPairs(const std::vector<TrialRow>& rows) {
  // (scenario|strategy) -> seed -> (shared, independent) team time.
  std::map<std::string, std::map<std::uint64_t, std::pair<double, double>>> by;
  std::map<std::string, std::map<std::uint64_t, int>> have;  // bit 1 shared, bit 2 independent
  for (const TrialRow& r : rows) {
    if (r.status != "ok" || (r.key.mode != "shared" && r.key.mode != "independent")) continue;
    const std::string k = r.key.scenario + "|" + r.key.strategy;
    auto& cell = by[k][r.key.seed];
    (r.key.mode == "shared" ? cell.first : cell.second) = r.team_time_s;
    have[k][r.key.seed] |= r.key.mode == "shared" ? 1 : 2;
  }
  std::map<std::string, PairStats> out;
  for (const auto& [k, seeds] : by) {
    std::vector<double> sh, in, diff;  // seed order: deterministic
    for (const auto& [seed, t] : seeds) {
      if (have[k][seed] != 3) continue;
      sh.push_back(t.first);
      in.push_back(t.second);
      diff.push_back(t.first - t.second);
    }
    if (sh.empty()) continue;
    PairStats p;
    p.pairs = static_cast<int>(sh.size());
    p.median_shared = median(sh);
    p.median_independent = median(in);
    p.diff_of_medians = p.median_shared - p.median_independent;
    p.median_paired_diff = median(diff);
    p.shared_faster = static_cast<double>(std::count_if(diff.begin(), diff.end(), [](double d) { return d < 0; })) /
                      static_cast<double>(diff.size());
    core::Rng rng(0xB007);
    constexpr int kResamples = 2000;
    std::vector<double> stats, a(sh.size()), b(sh.size());
    stats.reserve(kResamples);
    for (int i = 0; i < kResamples; ++i) {
      for (std::size_t j = 0; j < sh.size(); ++j) {
        const std::size_t pick = static_cast<std::size_t>(rng.below(sh.size()));
        a[j] = sh[pick];
        b[j] = in[pick];
      }
      stats.push_back(medianInPlace(a) - medianInPlace(b));
    }
    std::sort(stats.begin(), stats.end());
    p.ci_low = stats[static_cast<std::size_t>(0.025 * (kResamples - 1))];
    p.ci_high = stats[static_cast<std::size_t>(0.975 * (kResamples - 1))];
    out[k] = p;
  }
  return out;
}

nlohmann::json summaryJson(const std::vector<TrialRow>& rows, const RunInfo& info) {
  nlohmann::json j;
  j["trials_total"] = rows.size();
  int ok = 0;
  for (const auto& r : rows) ok += r.status == "ok";
  j["trials_ok"] = ok;
  j["wall_clock_s"] = info.wall_clock_s;
  j["wall_clock_total_s"] = info.wall_clock_total_s;
  j["runs"] = info.runs;
  j["jobs"] = info.jobs;
  j["command"] = info.command;
  j["machine"] = info.machine;
  if (info.interrupted) {  // only then: a finished campaign's summary is unchanged
    j["interrupted"] = true;
    j["trials_planned"] = info.planned;
  }
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& [key, g] : aggregate(rows)) {
    const auto p1 = key.find('|'), p2 = key.rfind('|');
    groups.push_back({{"scenario", key.substr(0, p1)},
                      {"strategy", key.substr(p1 + 1, p2 - p1 - 1)},
                      {"mode", key.substr(p2 + 1)},
                      {"trials", g.trials},
                      {"failed", g.failed},
                      {"success_rate", g.success_rate},
                      {"team_time_median_s", g.team_time_median},
                      {"team_time_mean_s", g.team_time_mean},
                      {"rebuilds_mean", g.rebuilds_mean},
                      {"rebuilds_median", g.rebuilds_median},
                      {"replans_mean", g.replans_mean},
                      {"fairness_gap_s", g.fairness_gap},
                      {"collisions", g.collisions},
                      {"ped_collisions", g.ped_collisions},
                      {"robot_collisions", g.robot_collisions},
                      {"replan_ms_mean", g.replan_ms_mean},
                      {"wall_ms_mean", g.wall_ms_mean}, {"cpu_ms_mean", g.cpu_ms_mean}});
  }
  j["groups"] = groups;
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& [key, p] : perceptionPairs(rows)) {
    const auto bar = key.find('|');
    pairs.push_back({{"scenario", key.substr(0, bar)},
                     {"strategy", key.substr(bar + 1)},
                     {"pairs", p.pairs},
                     {"median_shared_s", p.median_shared},
                     {"median_independent_s", p.median_independent},
                     {"diff_of_medians_s", p.diff_of_medians},
                     {"diff_ci95_s", {p.ci_low, p.ci_high}},
                     {"median_paired_diff_s", p.median_paired_diff},
                     {"shared_faster_fraction", p.shared_faster}});
  }
  j["perception_pairs"] = pairs;
  nlohmann::json paper = nlohmann::json::array();
  for (const PaperNumber& p : kPaper) paper.push_back({{"scenario", p.scenario}, {"what", p.what}, {"value", p.value}});
  j["paper"] = paper;
  return j;
}

std::string reportMarkdown(const nlohmann::json& s) {
  auto find = [&](const std::string& sc, const std::string& st, const std::string& m) -> const nlohmann::json* {
    for (const auto& g : s["groups"]) {
      if (g["scenario"] == sc && g["strategy"] == st && g["mode"] == m) return &g;
    }
    return nullptr;
  };
  auto paper = [&](const std::string& sc, const std::string& what) {
    for (const auto& p : s["paper"]) {
      if (p["scenario"] == sc && p["what"] == what) return fmt(p["value"].get<double>());
    }
    return std::string("—");
  };
  std::ostringstream os;
  os << "# Campaign report\n\n";
  os << "Trials: " << s["trials_ok"].get<int>() << " completed of " << s["trials_total"].get<std::size_t>()
     << "; wall-clock " << fmt(s["wall_clock_s"].get<double>() / 60.0) << " min with "
     << s["jobs"].get<int>() << " jobs";
  if (!s["machine"].get<std::string>().empty()) os << " on " << s["machine"].get<std::string>();
  os << ".";
  if (s.contains("trials_planned")) {  // written only for an interrupted run
    os << " **Interrupted** (SIGINT/SIGTERM): " << s["trials_total"].get<std::size_t>() << " of "
       << s["trials_planned"].get<std::size_t>()
       << " planned trials are recorded; `--resume` runs the rest.";
  }
  if (s.contains("runs") && s["runs"].get<int>() > 1) {
    os << " Over all " << s["runs"].get<int>() << " runs on this directory (runs.csv, resumed): "
       << fmt(s["wall_clock_total_s"].get<double>() / 3600.0, 2) << " h.";
  }
  os << "\n\nCommand: `" << s["command"].get<std::string>() << "`\n\n";
  std::vector<std::string> scenarios;
  for (const auto& spec : scenarioSpecs()) scenarios.push_back(spec.name);
  for (const auto& g : s["groups"]) {
    const std::string sc = g["scenario"];
    if (std::find(scenarios.begin(), scenarios.end(), sc) == scenarios.end()) scenarios.push_back(sc);
  }
  os << "## Lazy Eager vs Swift (shared perception)\n\n"
     << "| scenario | median team time LE [s] | Swift [s] | mean rebuilds LE | Swift | Swift/LE | paper rebuilds LE | paper Swift |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& sc : scenarios) {
    const auto* le = find(sc, "lazy-eager", "shared");
    const auto* sw = find(sc, "swift", "shared");
    if (!le || !sw) continue;
    const double r_le = (*le)["rebuilds_mean"], r_sw = (*sw)["rebuilds_mean"];
    os << "| " << sc << " | " << fmt((*le)["team_time_median_s"]) << " | " << fmt((*sw)["team_time_median_s"])
       << " | " << fmt(r_le, 2) << " | " << fmt(r_sw, 2) << " | "
       << (r_le > 0 ? fmt(r_sw / r_le, 2) + "x" : std::string("—")) << " | "
       << paper(sc, "rebuilds lazy-eager") << " | " << paper(sc, "rebuilds swift") << " |\n";
  }
  os << "\n## Shared perception vs independent (Lazy Eager)\n\n"
     << "| scenario | median team time shared [s] | independent [s] | reduction | fairness gap shared [s] | independent [s] | mean rebuilds shared | independent | paper time shared / indep. | paper rebuilds shared / indep. |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& sc : scenarios) {
    const auto* sh = find(sc, "lazy-eager", "shared");
    const auto* in = find(sc, "lazy-eager", "independent");
    if (!sh || !in) continue;
    const double ts = (*sh)["team_time_median_s"], ti = (*in)["team_time_median_s"];
    os << "| " << sc << " | " << fmt(ts) << " | " << fmt(ti) << " | "
       << (ti > 0 ? fmt(100.0 * (ti - ts) / ti) + " %" : std::string("—")) << " | "
       << fmt((*sh)["fairness_gap_s"]) << " | " << fmt((*in)["fairness_gap_s"]) << " | "
       << fmt((*sh)["rebuilds_mean"], 2) << " | " << fmt((*in)["rebuilds_mean"], 2) << " | "
       << paper(sc, "team time shared") << " / " << paper(sc, "team time independent") << " | "
       << paper(sc, "rebuilds shared") << " / " << paper(sc, "rebuilds independent") << " |\n";
  }
  if (s.contains("perception_pairs") && !s["perception_pairs"].empty()) {
    os << "\n## Shared vs independent, paired by seed\n\n"
       << "Team time shared minus independent (negative: shared faster). The interval is a 95 % "
          "bootstrap interval of the difference of the medians (2,000 resamples of the seeds).\n\n"
       << "| scenario | strategy | seeds | median shared [s] | independent [s] | difference [s] | 95 % interval [s] | median paired difference [s] | shared faster in |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& sc : scenarios) {
      for (const auto& p : s["perception_pairs"]) {
        if (p["scenario"] != sc) continue;
        os << "| " << sc << " | " << p["strategy"].get<std::string>() << " | " << p["pairs"].get<int>() << " | "
           << fmt(p["median_shared_s"]) << " | " << fmt(p["median_independent_s"]) << " | "
           << fmt(p["diff_of_medians_s"]) << " | " << fmt(p["diff_ci95_s"][0]) << " … " << fmt(p["diff_ci95_s"][1])
           << " | " << fmt(p["median_paired_diff_s"]) << " | " << fmt(100.0 * p["shared_faster_fraction"].get<double>(), 0)
           << " % |\n";
      }
    }
  }
  os << "\n## Every group\n\n"
     << "| scenario | strategy | mode | trials | failed | success | median team [s] | mean team [s] | mean rebuilds | mean replans | fairness gap [s] | wall coll. | ped. contacts | robot contacts | mean replan [ms] | mean trial wall [ms] | mean trial CPU [ms] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : s["groups"]) {
    os << "| " << g["scenario"].get<std::string>() << " | " << g["strategy"].get<std::string>() << " | "
       << g["mode"].get<std::string>() << " | " << g["trials"].get<int>() << " | " << g["failed"].get<int>()
       << " | " << fmt(100.0 * g["success_rate"].get<double>()) << " % | " << fmt(g["team_time_median_s"])
       << " | " << fmt(g["team_time_mean_s"]) << " | " << fmt(g["rebuilds_mean"], 2) << " | "
       << fmt(g["replans_mean"]) << " | " << fmt(g["fairness_gap_s"]) << " | " << g["collisions"].get<int>()
       << " | " << g["ped_collisions"].get<int>() << " | " << g["robot_collisions"].get<int>() << " | "
       << fmt(g["replan_ms_mean"]) << " | " << fmt(g["wall_ms_mean"], 0) << " | "
       << fmt(g["cpu_ms_mean"], 0) << " |\n";
  }
  os << "\nThe paper's figures carry no printed values; the paper columns give the numbers its text\n"
     << "states (hospital and campus rebuilds, university shared vs independent). Contacts count\n"
     << "control steps in contact, not distinct events.\n";
  return os.str();
}

std::vector<std::string> writeOutputs(const std::string& dir, const std::vector<TrialRow>& rows,
                                      const RunInfo& info, bool plots) {
  std::vector<std::string> problems;
  const nlohmann::json s = summaryJson(rows, info);
  {
    std::ofstream f(dir + "/summary.json");
    f << s.dump(2) << "\n";
    if (!f) problems.push_back(dir + "/summary.json: write failed");
  }
  {
    std::ofstream f(dir + "/REPORT.md");
    f << reportMarkdown(s);
    if (!f) problems.push_back(dir + "/REPORT.md: write failed");
  }
  if (plots) {
    const std::string script = std::string(PECMAN_SOURCE_DIR) + "/tools/sim/campaign/plots.py";
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir + "/summary.json' '" + dir + "' 2>&1";
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
      char buf[512];
      std::string out;
      while (std::fgets(buf, sizeof buf, p)) out += buf;
      const int rc = ::pclose(p);
      if (rc != 0) problems.push_back("plots: " + (out.empty() ? std::string("plot script failed") : out));
    } else {
      problems.push_back("plots: cannot run " + script);
    }
  }
  return problems;
}

}  // namespace pecman::sim::campaign
