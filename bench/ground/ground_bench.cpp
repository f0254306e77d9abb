// The paper's three grounding experiments, reproduced with btgc ground (bench/ground/run.sh):
//   table1  model proposal: ASR, CSR and FC per task set, without and with planning contexts,
//           for the models left as holes and for no models at all (examples/<set>_{holes,bare});
//           `--inputs defects` also for the models written with defects (<set>_defects), `full`
//           for the models written in full (<set>.btg)
//   table2  policy sampling: consistent executions of Pick, Place, Open, Close and Toggle, one
//           blind draw of the hyperparameters vs up to three draws guided by execution contexts
//   table3  cross-level refinement: the five defects of Table 3 (examples/*_defects.btg),
//           repaired from execution evidence
// Every number is averaged over --seeds seeds. --world symbolic (default) runs trials in the
// symbolic household (compiler/ground/testing), --world sim in Simbody (task sets with a scene).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/ground/contrast.h"
#include "compiler/ground/ground.h"
#include "compiler/ground/grounding_context.h"
#include "compiler/ground/policy_sampler.h"
#include "compiler/ground/start_states.h"
#include "compiler/ground/testing/fake_trial_runner.h"
#include "compiler/ground/testing/tabletop_world.h"
#include "runtime/trial/sim_trial_runner.h"

using namespace btgc;

namespace {

struct Args {
  std::string table;
  int seeds = 10;
  bool sim = false;
  unsigned jobs = 2;
  std::vector<std::string> sets = {"cover", "blocks", "pour", "handover", "storage", "tidy_home",
                                   "cook_meal"};
  std::vector<std::string> inputs = {"holes", "bare"};
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string part;
  for (char c : s) {
    if (c == ',') {
      if (!part.empty()) out.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) out.push_back(part);
  return out;
}

// A checked example and a trial runner for it (the symbolic world, or the simulation).
struct Example {
  std::shared_ptr<const model::Domain> domain;
  SourceMap sources;
  std::unique_ptr<ground::testing::TabletopWorld> world;
  std::unique_ptr<ground::TrialRunner> runner;

  static std::unique_ptr<Example> load(const std::string& name, bool sim,
                                       ground::testing::TabletopRules rules = {}) {
    auto e = std::make_unique<Example>();
    RealFileSystem fs;
    DiagnosticSink diags;
    CheckOptions options;
    options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
    CheckResult r = Check(std::string(BTGC_SOURCE_ROOT) + "/examples/" + name + ".btg", fs,
                          e->sources, options, diags);
    if (!r.domain) {
      std::fprintf(stderr, "examples/%s.btg does not check\n", name.c_str());
      return nullptr;
    }
    e->domain = r.domain;
    if (sim) {
      bool scene = false;
      for (const model::TaskSet& t : e->domain->task_sets) scene = scene || t.scene != model::kNone;
      if (!scene) return nullptr;
      e->runner = trial::SimTrialRunner::create(*e->domain, fs, e->sources, diags);
      if (!e->runner) return nullptr;
    } else {
      e->world = std::make_unique<ground::testing::TabletopWorld>(*e->domain, rules);
      e->runner = std::make_unique<ground::testing::FakeTrialRunner>(*e->world);
    }
    return e;
  }
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

std::string pct(double v) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f%%", 100 * v);
  return b;
}

// ---------------------------------------------------------------- Table 1

struct Cell {
  std::vector<double> asr, csr, fc, acts, conds, steps, trials, seconds;
};

void append(Cell& to, const Cell& from) {
  for (auto [t, f] : {std::make_pair(&to.asr, &from.asr), std::make_pair(&to.csr, &from.csr),
                      std::make_pair(&to.fc, &from.fc), std::make_pair(&to.acts, &from.acts),
                      std::make_pair(&to.conds, &from.conds), std::make_pair(&to.steps, &from.steps),
                      std::make_pair(&to.trials, &from.trials),
                      std::make_pair(&to.seconds, &from.seconds)})
    t->insert(t->end(), f->begin(), f->end());
}

Cell groundSeeds(Example& e, const Args& args, bool contexts) {
  Cell c;
  for (int seed = 1; seed <= args.seeds; ++seed) {
    ground::GroundOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.jobs = args.jobs;
    o.use_planning_contexts = contexts;
    auto t0 = std::chrono::steady_clock::now();
    ground::GroundResult r = ground::Ground(*e.domain, *e.runner, o);
    c.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    c.asr.push_back(r.asr());
    c.csr.push_back(r.complete ? 1 : 0);
    c.fc.push_back(double(r.feedback_cycles));
    c.trials.push_back(double(r.trials));
    // The attributes of the solution: actions the plans use, condition predicates, plan length.
    std::set<std::string> acts;
    std::set<model::PredicateId> conds;
    std::vector<double> steps;
    for (const ground::TaskOutcome& t : r.tasks) {
      if (!t.planned) continue;
      steps.push_back(double(t.plan.size()));
      for (const std::string& p : t.plan) acts.insert(p.substr(0, p.find('(')));
    }
    for (const ground::GroundedAction& a : r.actions)
      if (a.status == ground::ActionStatus::Verified && acts.count(a.schema.name(*r.domain)))
        for (const auto* clause : {&a.model.pre, &a.model.add, &a.model.del})
          for (const model::Literal& l : *clause) conds.insert(l.predicate);
    c.acts.push_back(double(acts.size()));
    c.conds.push_back(double(conds.size()));
    c.steps.push_back(mean(steps));
  }
  return c;
}

int table1(const Args& args) {
  for (const std::string& input : args.inputs) {
    const char* models = input == "holes"     ? "left as holes"
                         : input == "defects" ? "written with defects"
                         : input == "full"    ? "written in full"
                                              : "absent";
    std::printf("\nTable 1: high-level model proposal, action models %s (%s world, %d seeds)\n",
                models, args.sim ? "Simbody" : "symbolic", args.seeds);
    std::printf("%-10s %5s %5s %5s  %-18s %-16s %4s  %7s %7s\n", "Task set", "Acts", "Conds",
                "Steps", "ASR (w/o -> w)", "CSR (w/o -> w)", "FC", "trials", "time/s");
    Cell total_wo, total_w;
    for (const std::string& set : args.sets) {
      // The full models are the example itself (blocks.btg), the other inputs its variants.
      std::unique_ptr<Example> e = Example::load(input == "full" ? set : set + "_" + input, args.sim);
      if (!e) {
        std::printf("%-10s (skipped: %s)\n", set.c_str(),
                    args.sim ? "no scene to simulate yet" : "does not load");
        continue;
      }
      Cell wo = groundSeeds(*e, args, false), w = groundSeeds(*e, args, true);
      std::printf("%-10s %5.1f %5.1f %5.1f  %7s -> %-7s  %4.0f%% -> %-4.0f%%  %4.1f  %7.1f %7.2f\n",
                  set.c_str(), mean(w.acts), mean(w.conds), mean(w.steps), pct(mean(wo.asr)).c_str(),
                  pct(mean(w.asr)).c_str(), 100 * mean(wo.csr), 100 * mean(w.csr), mean(w.fc),
                  mean(w.trials), mean(w.seconds));
      std::fflush(stdout);
      append(total_wo, wo);
      append(total_w, w);
    }
    std::printf("%-10s %5.1f %5.1f %5.1f  %7s -> %-7s  %4.0f%% -> %-4.0f%%  %4.1f  %7.1f %7.2f\n",
                "Total", mean(total_w.acts), mean(total_w.conds), mean(total_w.steps),
                pct(mean(total_wo.asr)).c_str(), pct(mean(total_w.asr)).c_str(),
                100 * mean(total_wo.csr), 100 * mean(total_w.csr), mean(total_w.fc),
                mean(total_w.trials), mean(total_w.seconds));
  }
  return 0;
}

// ---------------------------------------------------------------- Table 2

// The working ranges of the symbolic world's motions (what a hyperparameter must hit).
ground::testing::TabletopRules sensitiveRules() {
  ground::testing::TabletopRules r;
  r.good_ranges = {{"top_grasp", "approach", 0.07, 0.13},
                   {"place_on", "clearance", 0.0, 0.01},
                   {"place_on", "approach", 0.06, 0.16},
                   {"open_door", "angle", 1.45, 1.95},
                   {"close_door", "angle", -1.95, -1.45},
                   {"press_switch", "approach", 0.02, 0.06}};
  return r;
}

struct Subject {
  std::string label, file, action;
};

int table2(const Args& args) {
  const std::vector<Subject> subjects = {{"Pick(obj)", "blocks", "Pick"},
                                         {"Place(obj, loc)", "blocks", "PutDown"},
                                         {"Open(container)", "tidy_home", "Open"},
                                         {"Close(container)", "tidy_home", "Close"},
                                         {"Toggle(switch)", "cook_meal", "SwitchOn"}};
  std::printf("\nTable 2: low-level policy sampling (%s world, %d episodes per action)\n",
              args.sim ? "Simbody" : "symbolic", args.seeds);
  std::printf("%-18s %-12s %-22s\n", "Action", "blind (1)", "with contexts (<= 3)");
  double blind_total = 0, ctx_total = 0;
  int n_total = 0;
  for (const Subject& subject : subjects) {
    std::unique_ptr<Example> e = Example::load(subject.file, args.sim, sensitiveRules());
    if (!e) {
      std::printf("%-18s (skipped)\n", subject.label.c_str());
      continue;
    }
    int blind_ok = 0, ctx_ok = 0;
    for (int episode = 1; episode <= args.seeds; ++episode) {
      for (bool contexts : {false, true}) {
        ground::GroundOptions o;
        o.seed = static_cast<std::uint64_t>(1000 * episode + (contexts ? 1 : 0));
        o.use_execution_contexts = contexts;
        ground::GroundingContext ctx(*e->domain, *e->runner, o, nullptr);
        std::uint32_t schema = 0;
        for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
          if (ctx.schemas[i].schema.name(ctx.domain) == subject.action) schema = i;
        const ground::Schema& s = ctx.schemas[schema].schema;
        ground::ActionModel model = s.given();
        model::PolicyId policy = s.decl.policies.front();
        bool success = false;
        for (int attempt = 0; attempt < (contexts ? 3 : 1) && !success; ++attempt) {
          ground::StartQuery q;
          q.schema = schema;
          q.holds = model.pre;
          q.count = 1;
          q.random_fraction = 1.0;
          std::vector<ground::Start> starts = ground::chooseStarts(ctx, q, ctx.rng);
          if (starts.empty()) break;
          ground::TrialPlan p;
          p.schema = schema;
          p.task_set = starts[0].task_set;
          p.binding = starts[0].binding;
          p.policy = policy;
          p.hyperparameters = contexts && attempt == 0 ? ctx.sampler.incumbent(schema, policy)
                                                      : ctx.sampler.sample(schema, policy, ctx.rng);
          p.start = starts[0].literals;
          p.randomize_others = true;
          p.purpose = "table 2";
          std::vector<std::size_t> ids = ctx.run({p});
          ground::JudgedTrial j = ground::judgeTrials(ctx, schema, model, ids).front();
          double error = 0;
          for (const auto& [name, v] : j.record->result.errors) error += v;
          ctx.sampler.feedback(schema, policy, j.record->hyperparameters,
                               ground::trialScore(j.verdict.consistent,
                                                  j.record->result.policy_succeeded, error));
          success = j.verdict.consistent;
        }
        (contexts ? ctx_ok : blind_ok) += success;
      }
    }
    std::printf("%-18s %2d/%-9d %2d/%d\n", subject.label.c_str(), blind_ok, args.seeds, ctx_ok,
                args.seeds);
    blind_total += blind_ok;
    ctx_total += ctx_ok;
    n_total += args.seeds;
  }
  std::printf("%-18s %-12s %s\n", "Total", pct(blind_total / std::max(1, n_total)).c_str(),
              pct(ctx_total / std::max(1, n_total)).c_str());
  return 0;
}

// ---------------------------------------------------------------- Table 3

struct Defect {
  std::string label, file, action, kind, change;
};

int table3(const Args& args) {
  const std::vector<Defect> defects = {
      {"PutIn(obj, container)  pre: missing IsOpen(container)", "tidy_home_defects", "PutIn",
       "added precondition", "IsOpen(c)"},
      {"Stack(obj_a, obj_b)    pre: missing Clear(obj_b)", "blocks_defects", "Stack",
       "added precondition", "Clear(s)"},
      {"Lift(box, r1, r2)      pre: missing Holding(r2, box)", "storage_defects", "Lift",
       "added precondition", "Holding(b, x)"},
      {"Pick(robot, obj)       pre: unverified InReach(robot, obj)", "cover_defects", "Pick",
       "added precondition", "InReach(r, x)"},
      {"Put(obj, loc)          del: stale On(obj, loc_old)", "cover_defects", "Put",
       "added stale delete", "On(x, _)"}};
  std::printf("\nTable 3: cross-level refinement of defective action models (%s world, %d seeds)\n",
              args.sim ? "Simbody" : "symbolic", args.seeds);
  std::printf("%-58s %-14s %-8s %s\n", "Action and defect", "repaired", "Avg. FC", "trials");
  double total = 0;
  int n = 0;
  std::vector<double> fcs;
  for (const Defect& d : defects) {
    std::unique_ptr<Example> e = Example::load(d.file, args.sim);
    if (!e) {
      std::printf("%-58s (skipped: %s)\n", d.label.c_str(),
                  args.sim ? "no scene to simulate yet" : "does not load");
      continue;
    }
    int ok = 0;
    std::vector<double> fc, trials;
    std::vector<std::string> misses;  // per seed not repaired: what the grounding said
    for (int seed = 1; seed <= args.seeds; ++seed) {
      ground::GroundOptions o;
      o.seed = static_cast<std::uint64_t>(seed);
      o.jobs = args.jobs;
      ground::GroundResult r = ground::Ground(*e->domain, *e->runner, o);
      bool refined = false;
      std::size_t rounds = 0;
      for (const ground::Refinement& ref : r.refinements)
        if (ref.action == d.action) {
          ++rounds;
          refined = refined || (ref.kind == d.kind && ref.change == d.change);
        }
      bool verified = false;
      std::string note;
      for (const ground::GroundedAction& a : r.actions)
        if (a.schema.name(*r.domain) == d.action) {
          verified = a.status == ground::ActionStatus::Verified &&
                     modelText(*r.domain, a.schema.decl, a.model).find(d.change) != std::string::npos;
          note = a.note;
        }
      ok += refined && verified;
      if (!(refined && verified))
        misses.push_back("seed " + std::to_string(seed) + ": " +
                         (refined ? "repaired, not verified" : "not repaired") +
                         (note.empty() ? "" : " (" + note + ")"));
      fc.push_back(double(rounds));
      trials.push_back(double(r.trials));
    }
    std::printf("%-58s %2d/%-11d %-8.1f %.0f\n", d.label.c_str(), ok, args.seeds, mean(fc),
                mean(trials));
    for (const std::string& m : misses) std::printf("    %s\n", m.c_str());
    total += ok;
    n += args.seeds;
    fcs.insert(fcs.end(), fc.begin(), fc.end());
  }
  std::printf("%-58s %-14s %-8.1f\n", "Total", pct(total / std::max(1, n)).c_str(), mean(fcs));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--seeds") args.seeds = std::max(1, std::atoi(value().c_str()));
    else if (a == "--world") args.sim = value() == "sim";
    else if (a == "--jobs") args.jobs = static_cast<unsigned>(std::max(1, std::atoi(value().c_str())));
    else if (a == "--sets") args.sets = split(value());
    else if (a == "--inputs") args.inputs = split(value());
    else if (args.table.empty() && a[0] != '-') args.table = a;
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (args.table == "table1") return table1(args);
  if (args.table == "table2") return table2(args);
  if (args.table == "table3") return table3(args);
  std::fprintf(stderr,
               "usage: btgc_bench_ground table1|table2|table3 [--seeds N] [--world symbolic|sim]\n"
               "       [--jobs N] [--sets cover,blocks,...] [--inputs holes,bare,defects,full]\n");
  return 2;
}
