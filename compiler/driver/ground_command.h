// `btgc ground FILE`: construct a complete and consistent BT system for the file's task sets
// (the CABTO loop of compiler/ground), with trials in the Simbody simulation. Writes into -o DIR
// (default build/ground/<domain>/), each file atomically:
//   system.json          the grounded system (btgc run --system executes it)
//   <file>.btg           the input with holes filled and corrections applied
//   trees/<Set>_<task>.xml, .dot   one behavior tree per task (BehaviorTree.CPP v4, Graphviz)
//   report.txt, report.json        ASR, CSR, FC, trials, success rates, every refinement
//   trials.jsonl         every trial's execution context, one JSON object per line
//   cache.json           verified actions by content hash (--fresh ignores it)
// Prints the report on stdout; progress on stderr when it is a terminal. Exit 0 when the system
// is complete and consistent, 3 when not (the report says what is missing), 1 for input errors.
#pragma once

#include <cstdint>
#include <string>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

enum class GroundWorld { Simulation, Symbolic };
enum class GroundReportFormat { Text, Json };

struct GroundCommandOptions {
  std::string file;
  std::string output_dir;          // -o DIR
  std::uint64_t seed = 1;
  unsigned jobs = 0;               // 0: one per hardware thread
  std::size_t max_trials = 12;     // N_max per candidate model
  double budget = 0;               // wall seconds; 0: none
  bool fresh = false;              // ignore the cache of verified actions
  std::string proposer = "contextual";  // or "llm"
  std::string llm_endpoint, llm_model;
  bool no_planning_contexts = false;   // ablations of the paper
  bool no_execution_contexts = false;
  GroundWorld world = GroundWorld::Simulation;
  GroundReportFormat report_format = GroundReportFormat::Text;
  bool quiet = false;              // no report on stdout (the files are still written)
  bool no_timings = false;         // reports without wall times (reproducible output)
  bool trace = false;              // every proposal, induction and verdict on stderr
  CompileOptions compile;
};

int RunGround(const GroundCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
