// Fault-injection options of `pecman-sim run` (sim::FaultConfig, faults.hpp):
//   --drop-rate P              lose each shared-perception message and each
//                              dynamic-obstacle update with probability P
//   --kill-planner [A@]T[,...] agent A's (default 0) planner stops answering at T s
//   --restart [A@]T[,...]      ... and answers again at T s (one per killed agent)
//   --plan-timeout S           onboard e-stop on a plan older than S s (default 0.1)
#pragma once

#include "tools/sim/cli_args.hpp"
#include "tools/sim/faults.hpp"

namespace pecman::tools {

/// Help text lines for the options above.
extern const char* const kFaultOptionsHelp;

/// Reads the options; throws CliError naming the option on bad input
/// (agent indices are checked against `agents`).
sim::FaultConfig parseFaultOptions(CliArgs& a, int agents);

/// "drop 20%, planner 0 killed at 10 s" for logs ("" when no fault is set).
std::string describeFaults(const sim::FaultConfig& f);

}  // namespace pecman::tools
