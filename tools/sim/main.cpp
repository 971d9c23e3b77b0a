// pecman-sim: the simulator and experiment front end.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* help;
};

const Command kCommands[] = {
    {"plan", pecman::tools::cmdPlan,
     "grow a goal-rooted RRT* tree on a walls file and print the path"},
    {"smart-bench", pecman::tools::cmdSmartBench,
     "single-robot SMART benchmark: 15 moving discs in a 32 m room"},
    {"run", pecman::tools::cmdRun, "one multi-agent trial (scenario, real map or walls file)"},
    {"campaign", pecman::tools::cmdCampaign, "the Monte-Carlo campaign (trials.csv, summary, figures)"},
    {"campaign-merge", pecman::tools::cmdCampaignMerge, "merge campaign shard directories"},
    {"corridor", pecman::tools::cmdCorridor,
     "narrow-corridor stress test: King sequencing vs the ORCA baseline"},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: pecman-sim <command> [options]   (pecman-sim <command> --help)\n\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-12s %s\n", c.name, c.help);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc, argv);
    } catch (const pecman::tools::CliError& e) {
      std::fprintf(stderr, "pecman-sim %s: %s\n", c.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pecman-sim %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "pecman-sim: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}
