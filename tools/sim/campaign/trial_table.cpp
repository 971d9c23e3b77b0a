#include "tools/sim/campaign/trial_table.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

#include "shared/infra/file_input.hpp"

namespace pecman::sim::campaign {
namespace {

std::string num(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

template <class T>
bool parseNum(const std::string& s, T& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Notes must not break the CSV.
std::string clean(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

std::string TrialKey::id() const {
  return scenario + "/" + std::to_string(seed) + "/" + strategy + "/" + mode;
}

bool TrialKey::operator<(const TrialKey& o) const {
  return std::tie(scenario, seed, strategy, mode) < std::tie(o.scenario, o.seed, o.strategy, o.mode);
}

const std::string& csvHeader() {
  static const std::string h =
      "scenario,seed,agents,strategy,mode,status,success,team_time_s,agent_time_s,rebuilds,"
      "replans,replan_ms,collisions,ped_collisions,robot_collisions,steps,walls_discovered,"
      "walls_received,wall_ms,cpu_ms,note";
  return h;
}

std::string toCsv(const TrialRow& r) {
  std::string times;
  for (std::size_t i = 0; i < r.agent_time_s.size(); ++i) {
    if (i) times += ';';
    times += num(r.agent_time_s[i]);
  }
  std::ostringstream os;
  os << r.key.scenario << ',' << r.key.seed << ',' << r.agents << ',' << r.key.strategy << ','
     << r.key.mode << ',' << r.status << ',' << (r.success ? 1 : 0) << ',' << num(r.team_time_s)
     << ',' << times << ',' << r.rebuilds << ',' << r.replans << ',' << num(r.replan_ms) << ','
     << r.collisions << ',' << r.ped_collisions << ',' << r.robot_collisions << ',' << r.steps
     << ',' << r.walls_discovered << ',' << r.walls_received << ',' << num(r.wall_ms) << ',' << num(r.cpu_ms) << ','
     << clean(r.note);
  return os.str();
}

core::Result<TrialRow> parseCsv(const std::string& line) {
  const auto f = splitCsv(line);
  if (f.size() != 21) {
    return core::makeError("expected 21 columns, got " + std::to_string(f.size()));
  }
  TrialRow r;
  auto bad = [&](const char* col) { return core::makeError(std::string("bad value in column ") + col); };
  r.key.scenario = f[0];
  if (!parseNum(f[1], r.key.seed)) return bad("seed");
  if (!parseNum(f[2], r.agents)) return bad("agents");
  r.key.strategy = f[3];
  r.key.mode = f[4];
  r.status = f[5];
  if (f[6] != "0" && f[6] != "1") return bad("success");
  r.success = f[6] == "1";
  if (!parseNum(f[7], r.team_time_s)) return bad("team_time_s");
  if (!f[8].empty()) {
    std::size_t start = 0;
    while (start <= f[8].size()) {
      const auto semi = f[8].find(';', start);
      double v = 0.0;
      if (!parseNum(f[8].substr(start, semi == std::string::npos ? std::string::npos : semi - start), v)) {
        return bad("agent_time_s");
      }
      r.agent_time_s.push_back(v);
      if (semi == std::string::npos) break;
      start = semi + 1;
    }
  }
  if (!parseNum(f[9], r.rebuilds)) return bad("rebuilds");
  if (!parseNum(f[10], r.replans)) return bad("replans");
  if (!parseNum(f[11], r.replan_ms)) return bad("replan_ms");
  if (!parseNum(f[12], r.collisions)) return bad("collisions");
  if (!parseNum(f[13], r.ped_collisions)) return bad("ped_collisions");
  if (!parseNum(f[14], r.robot_collisions)) return bad("robot_collisions");
  if (!parseNum(f[15], r.steps)) return bad("steps");
  if (!parseNum(f[16], r.walls_discovered)) return bad("walls_discovered");
  if (!parseNum(f[17], r.walls_received)) return bad("walls_received");
  if (!parseNum(f[18], r.wall_ms)) return bad("wall_ms");
  if (!parseNum(f[19], r.cpu_ms)) return bad("cpu_ms");
  r.note = f[20];
  return r;
}

bool sameResult(const TrialRow& a, const TrialRow& b) {
  auto untimed = [](TrialRow r) {
    r.replan_ms = r.wall_ms = r.cpu_ms = 0.0;
    return toCsv(r);
  };
  return untimed(a) == untimed(b);
}

core::Result<void> TrialTable::add(TrialRow row, std::string at) {
  const auto [it, fresh] = index.emplace(row.key, rows.size());
  if (!fresh) {
    const std::size_t i = it->second;
    if (sameResult(rows[i], row)) {
      ++repeats;
      return {};
    }
    return core::makeError(at + ": trial " + row.key.id() + " (" + row.status +
                           ") was already recorded with " + "another result at " + where[i] + " (" +
                           rows[i].status + "); remove one of the two lines");
  }
  rows.push_back(std::move(row));
  where.push_back(std::move(at));
  return {};
}

core::Result<void> parseTrialsCsv(const std::string& text, const std::string& name,
                                  TrialTable& into) {
  if (text.empty())
    return core::makeError(name + ": empty (0 bytes), expected the trials.csv header");
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    ++line_no;
    const std::string line =
        text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    const std::string at = name + ":" + std::to_string(line_no);
    if (line_no == 1 && line != csvHeader() &&
        (nl != std::string::npos || csvHeader().compare(0, line.size(), line) != 0)) {
      return core::makeError(at + ": not a trials.csv header");
    }
    if (nl == std::string::npos) {  // interrupted write: no newline
      into.dropped_partial = true;
      break;
    }
    pos = nl + 1;
    if (line_no == 1 || line.empty()) continue;
    auto r = parseCsv(line);
    if (!r) return core::makeError(at + ": " + r.error().message);
    if (auto added = into.add(std::move(r).value(), at); !added) return added;
  }
  return {};
}

core::Result<void> readTrialsCsv(const std::string& path, TrialTable& into) {
  // Regular files only (a FIFO or device is refused); 28,000 trials are ~6 MB.
  auto read = infra::readRegularFile(path, std::size_t{256} << 20);
  if (!read) return read.error();
  return parseTrialsCsv(*read, path, into);
}

core::Result<std::vector<TrialRow>> readCsv(const std::string& path, bool* dropped_partial) {
  TrialTable t;
  if (auto r = readTrialsCsv(path, t); !r) return r.error();
  if (dropped_partial) *dropped_partial = t.dropped_partial;
  return std::move(t.rows);
}

std::vector<TrialKey> enumerateTrials(const std::vector<std::string>& scenarios, int trials,
                                      std::uint64_t first_seed,
                                      const std::vector<std::string>& strategies,
                                      const std::vector<std::string>& modes) {
  std::vector<TrialKey> out;
  for (const std::string& sc : scenarios) {
    for (int t = 0; t < trials; ++t) {
      for (const std::string& st : strategies) {
        for (const std::string& m : modes) out.push_back({sc, first_seed + static_cast<std::uint64_t>(t), st, m});
      }
    }
  }
  return out;
}

core::Result<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parseNum(text.substr(0, slash), s.index) ||
      !parseNum(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 0 || s.index >= s.count) {
    return core::makeError("--shard expects i/n with 0 <= i < n, got '" + text + "'");
  }
  return s;
}

std::vector<TrialKey> shardOf(const std::vector<TrialKey>& all, Shard s) {
  std::vector<TrialKey> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(s.count)) == s.index) out.push_back(all[i]);
  }
  return out;
}

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& x : v) out += (out.empty() ? "" : ",") + x;
  return out;
}

// "k=v k=v" -> (k, v) pairs in order; a word without '=' is its own key.
std::vector<std::pair<std::string, std::string>> planFields(const std::string& line) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) {
    const auto eq = w.find('=');
    out.emplace_back(w.substr(0, eq), eq == std::string::npos ? "" : w.substr(eq + 1));
  }
  return out;
}

std::string fieldOf(const std::vector<std::pair<std::string, std::string>>& fields,
                    const std::string& key) {
  for (const auto& [k, v] : fields) {
    if (k == key) return v;
  }
  return "(none)";
}

}  // namespace

std::string planLine(const std::vector<std::string>& scenarios, int trials,
                     std::uint64_t first_seed, const std::vector<std::string>& strategies,
                     const std::vector<std::string>& modes, Shard shard) {
  return "scenarios=" + joined(scenarios) + " trials=" + std::to_string(trials) +
         " seed-base=" + std::to_string(first_seed) + " strategies=" + joined(strategies) +
         " modes=" + joined(modes) + " shard=" + std::to_string(shard.index) + "/" +
         std::to_string(shard.count);
}

std::string planDifference(const std::string& recorded, const std::string& given) {
  const auto old_fields = planFields(recorded), new_fields = planFields(given);
  std::vector<std::string> keys;
  for (const auto& f : new_fields) keys.push_back(f.first);
  for (const auto& f : old_fields) {
    if (std::find(keys.begin(), keys.end(), f.first) == keys.end()) keys.push_back(f.first);
  }
  std::string out;
  for (const std::string& k : keys) {
    const std::string was = fieldOf(old_fields, k), now = fieldOf(new_fields, k);
    if (was != now) out += (out.empty() ? "" : "; ") + k + ": recorded " + was + ", given " + now;
  }
  return out;
}

}  // namespace pecman::sim::campaign
