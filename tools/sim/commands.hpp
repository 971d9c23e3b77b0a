// pecman-sim subcommands. Each takes the full argv (options start at argv[2])
// and returns the process exit status: 0 ok, 2 bad usage or input, 3 the
// problem has no solution (e.g. unreachable goal), 1 anything else.
#pragma once

namespace pecman::tools {

int cmdPlan(int argc, char** argv);
int cmdSmartBench(int argc, char** argv);
int cmdCorridor(int argc, char** argv);   // tools/sim/cmd_corridor.cpp (Phase 4, issue 4)
int cmdRun(int argc, char** argv);
int cmdCampaign(int argc, char** argv);
int cmdCampaignMerge(int argc, char** argv);

}  // namespace pecman::tools
