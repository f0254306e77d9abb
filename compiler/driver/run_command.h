// `btgc run FILE --task T`: plan the task (or load a BehaviorTree.CPP XML tree), build the
// simulated world from the task set's scene, tick the tree until it succeeds or fails, and print
// a timeline of actions and sensed state changes. Exit 0 on success, 4 when the task fails at
// run time, 3 when it cannot be planned, 1 for errors in the input.
#pragma once

#include <cstdint>
#include <string>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

struct RunCommandOptions {
  std::string file;
  std::string task;           // --task
  std::string task_set;       // --tasks: needed only when several task sets have the task
  std::string tree;           // --tree bt.xml: run this tree instead of planning
  std::string system;         // --system DIR/system.json: a grounded system (replaces FILE)
  std::uint64_t seed = 0;     // --seed: for setting the scene up when it does not match init
  std::string record;         // --record trace.jsonl
  double max_time = 120;      // --max-time: simulated seconds before the run gives up
  double tick_period = 0.05;  // --tick: simulated seconds between BT ticks
  CompileOptions compile;
};

int RunRun(const RunCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
