// WorkerPool: runs trials in forked worker processes so that a crash or a
// hang in one trial is recorded as such and never stops the campaign.
//
// Design: J children, each with a task pipe (parent -> child: a trial index
// per line) and a result pipe (child -> parent: one CSV row per line). The
// parent polls the result pipes with the earliest trial deadline as timeout.
// A child that dies mid-trial yields a `crash` row (with the signal), one
// that overruns its deadline is killed and yields a `timeout` row; either way
// a fresh child takes its place. The parent is single-threaded (fork-safe).
#pragma once

#include <functional>
#include <vector>

#include "tools/sim/campaign/trial_table.hpp"

namespace pecman::sim::campaign {

struct PoolOptions {
  int jobs = 2;
  double trial_timeout_s = 3600.0;  ///< wall-clock limit per trial
};

/// Runs in the child for one trial.
using TrialFn = std::function<TrialRow(const TrialKey&)>;
/// Runs in the parent for each finished trial (any status). Return false to stop.
using RowFn = std::function<bool(const TrialRow&)>;

/// Runs every key; returns false if interrupted (SIGINT/SIGTERM or RowFn).
bool runTrials(const std::vector<TrialKey>& keys, const TrialFn& trial, const RowFn& on_row,
               const PoolOptions& opt);

}  // namespace pecman::sim::campaign
