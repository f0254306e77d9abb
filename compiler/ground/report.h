// The grounding report: what a user reads after `btgc ground` (and what bench/ground parses).
//
// Text: a summary line (complete and consistent, or what is missing), the paper's metrics per
// task set (ASR, CSR, FC), one block per action (status, model, policy and hyperparameters,
// trial statistics per template), every refinement with its evidence, the tasks with their
// plans, and for an incomplete system a precise account of what is missing.
// JSON: the same facts as data.
#pragma once

#include <string>

#include "compiler/ground/ground.h"

namespace btgc::ground {

struct ReportOptions {
  bool timings = true;  // false: no wall times (golden tests)
};

std::string reportText(const GroundResult& result, const GroundOptions& options,
                       const ReportOptions& report = {});
std::string reportJson(const GroundResult& result, const GroundOptions& options,
                       const ReportOptions& report = {});

// One JSON line per trial (DIR/trials.jsonl): the action and binding, the template and its
// hyperparameters, the start literals asked for, the sensed start and end, the policy's status,
// failure reason and errors: the execution contexts the engine learned from.
std::string trialLogJsonl(const GroundResult& result);

// Per task set: tasks planned / tasks, and whether all are (CSR).
struct TaskSetMetrics {
  std::string name;
  std::size_t tasks = 0, planned = 0;
  double asr() const { return tasks ? double(planned) / double(tasks) : 0; }
  bool csr() const { return tasks > 0 && planned == tasks; }
};
std::vector<TaskSetMetrics> taskSetMetrics(const GroundResult& result);

// "Pick(r: arm, x: block, s: surface)".
std::string signature(const model::Domain& domain, const model::ActionSchema& schema);
// "top_grasp(approach=0.1m, yaw=0rad)".
std::string policyCall(const model::Domain& domain, model::PolicyId policy,
                       const std::vector<double>& hyperparameters);

}  // namespace btgc::ground
