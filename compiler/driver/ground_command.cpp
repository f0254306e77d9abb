#include "compiler/driver/ground_command.h"

#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <thread>

#include "compiler/base/atomic_file.h"
#include "compiler/check/check.h"
#include "compiler/emit/emit.h"
#include "compiler/ground/cache.h"
#include "compiler/ground/ground.h"
#include "compiler/ground/report.h"
#include "compiler/ground/system_file.h"
#include "compiler/ground/testing/fake_trial_runner.h"
#include "compiler/ground/testing/tabletop_world.h"
#include "runtime/trial/sim_trial_runner.h"

namespace btgc::driver {

namespace {

// Ctrl-C: the first one asks the engine to stop at the next trial boundary (the cache and a
// partial report are still written); a second one ends the process as usual.
std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);
}

class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted.store(false);
    previous_ = std::signal(SIGINT, onInterrupt);
  }
  ~InterruptScope() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }

 private:
  void (*previous_)(int) = SIG_DFL;
};

// One status line on a terminal, rewritten in place.
class TerminalProgress : public ground::ProgressSink {
 public:
  explicit TerminalProgress(std::ostream& err) : err_(err) {}
  ~TerminalProgress() override {
    if (shown_) err_ << "\r\033[K" << std::flush;
  }
  void onProgress(const ground::Progress& p) override {
    char head[160];
    std::snprintf(head, sizeof head, "[%5.1fs] cycle %zu  %-7s  candidates %zu/%zu  trials %zu (%zu consistent)  ",
                  p.seconds, p.cycle, p.phase.c_str(), p.verified, p.candidates, p.trials,
                  p.consistent);
    std::string line = head + p.detail;
    if (line.size() > 118) line = line.substr(0, 115) + "...";
    err_ << "\r\033[K" << line << std::flush;
    shown_ = true;
  }

 private:
  std::ostream& err_;
  bool shown_ = false;
};

std::string stem(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string dirOf(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string treeFileStem(const model::Domain& d, const model::BehaviorTree& t) {
  const model::TaskSet& set = d.task_sets.at(t.task_set);
  std::string s = d.nameOf(set.name) + "_" + d.nameOf(set.tasks.at(t.task).name);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return s;
}

}  // namespace

int RunGround(const GroundCommandOptions& options, DriverContext& context) {
  if (options.proposer != "contextual" && options.proposer != "llm")
    return context.usageError("ground", "--proposer " + options.proposer +
                                            ": expected contextual or llm");
  if (options.proposer == "llm" && (options.llm_endpoint.empty() || options.llm_model.empty()))
    return context.usageError("ground", "--proposer llm needs --llm-endpoint and --llm-model");
  if (options.max_trials == 0) return context.usageError("ground", "--max-trials must be at least 1");

  // ---- the input
  SourceMap sources;
  DiagnosticSink diagnostics;
  DiagnosticReporter reporter(context, options.compile);
  CheckResult checked = Check(options.file, context.fs, sources, context.checkOptions(options.compile),
                              diagnostics);
  reporter.add(sources, diagnostics, options.file);
  reporter.finish();
  if (!checked.domain || reporter.errorCount() > 0) return static_cast<int>(ExitCode::InputErrors);
  const model::Domain& domain = *checked.domain;
  if (domain.task_sets.empty()) {
    context.err << "btgc ground: " << options.file << " declares no task set: nothing to ground\n";
    return static_cast<int>(ExitCode::InputErrors);
  }

  // ---- the world trials run in
  std::unique_ptr<ground::TrialRunner> runner;
  std::unique_ptr<ground::testing::TabletopWorld> symbolic_world;
  if (options.world == GroundWorld::Symbolic) {
    symbolic_world = std::make_unique<ground::testing::TabletopWorld>(domain);
    runner = std::make_unique<ground::testing::FakeTrialRunner>(*symbolic_world);
  } else {
    DiagnosticSink sim_diagnostics;
    DiagnosticReporter sim_reporter(context, options.compile);
    runner = trial::SimTrialRunner::create(domain, context.fs, sources, sim_diagnostics);
    sim_reporter.add(sources, sim_diagnostics, options.file);
    sim_reporter.finish();
    if (!runner) return static_cast<int>(ExitCode::InputErrors);
  }

  // ---- where the outputs go, and the cache that is there
  std::string name = domain.name.valid() ? domain.nameOf(domain.name) : stem(options.file);
  std::string out_dir = options.output_dir.empty() ? "build/ground/" + name : options.output_dir;
  while (out_dir.size() > 1 && out_dir.back() == '/') out_dir.pop_back();
  std::string error;
  if (!createDirectories(out_dir + "/trees", error)) {
    context.err << "btgc ground: cannot create " << out_dir << ": " << error << "\n";
    return static_cast<int>(ExitCode::InputErrors);
  }
  ground::VerifiedCache cache;
  const std::string cache_path = out_dir + "/cache.json";
  if (!options.fresh) {
    FileSystem::Status status;
    std::string reason;
    if (std::optional<std::string> text = context.fs.read(cache_path, status, reason))
      if (!cache.parse(*text, &error))
        context.err << "btgc ground: ignoring " << cache_path << ": " << error << "\n";
  }

  ground::GroundOptions ground_options;
  ground_options.seed = options.seed;
  ground_options.jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  ground_options.max_trials = options.max_trials;
  ground_options.budget_seconds = options.budget;
  ground_options.proposer = options.proposer == "llm" ? ground::ProposerKind::Llm
                                                     : ground::ProposerKind::Contextual;
  ground_options.use_planning_contexts = !options.no_planning_contexts;
  ground_options.use_execution_contexts = !options.no_execution_contexts;
  ground_options.llm.endpoint = options.llm_endpoint;
  ground_options.llm.model = options.llm_model;
  if (const char* key = std::getenv("OPENAI_API_KEY")) ground_options.llm.api_key = key;
  ground_options.llm.fs = &context.fs;  // answers are checked against the input they edit
  ground_options.llm.root = options.file;
  ground_options.llm.import_paths = context.checkOptions(options.compile).import_paths;
  ground_options.stop = &g_interrupted;
  if (options.trace) ground_options.trace = &context.err;

  // ---- grounding
  ground::GroundResult result;
  {
    InterruptScope interrupt;
    std::unique_ptr<TerminalProgress> progress;
    if (context.environment.stderr_is_terminal && !options.quiet)
      progress = std::make_unique<TerminalProgress>(context.err);
    try {
      result = ground::Ground(domain, *runner, ground_options, progress.get(), &cache);
    } catch (const std::invalid_argument& e) {
      return context.usageError("ground", e.what());
    }
  }

  // ---- outputs, each written atomically
  ground::ReportOptions report_options{!options.no_timings};
  ground::SystemPaths paths;
  const std::string source_name = stem(options.file) + ".btg";
  paths.source = source_name;
  std::vector<std::pair<std::string, std::string>> files;
  for (const ground::TaskOutcome& t : result.tasks) {
    if (!t.tree) continue;
    std::string base = "trees/" + treeFileStem(*result.domain, *t.tree);
    files.push_back({base + ".xml", emit::BtcppXml(*result.domain, {*t.tree})});
    files.push_back({base + ".dot", emit::Dot(*result.domain, {*t.tree})});
    paths.trees[t.name] = base + ".xml";
  }
  ground::GroundedSourceInput source_input;
  source_input.root = &sources.file(checked.files.at(0).file);
  source_input.root_ast = &checked.files.at(0);
  source_input.root_dir = dirOf(context.fs.normalize(options.file));
  source_input.output_dir = context.fs.normalize(out_dir);
  source_input.fs = &context.fs;
  files.push_back({source_name, ground::groundedSource(result, source_input)});
  files.push_back({"system.json", ground::systemJson(result, ground_options, paths)});
  const std::string report_text = ground::reportText(result, ground_options, report_options);
  const std::string report_json = ground::reportJson(result, ground_options, report_options);
  files.push_back({"report.txt", report_text});
  files.push_back({"report.json", report_json});
  files.push_back({"trials.jsonl", ground::trialLogJsonl(result)});
  files.push_back({"cache.json", cache.serialize()});
  bool written = true;
  for (const auto& [file, text] : files)
    if (!writeFileAtomically(out_dir + "/" + file, text, error)) {
      context.err << "btgc ground: " << error << "\n";
      written = false;
    }

  if (!options.quiet)
    context.out << (options.report_format == GroundReportFormat::Json ? report_json : report_text);
  if (written && !options.quiet) context.err << "btgc ground: wrote " << out_dir << "/\n";
  if (!written) return static_cast<int>(ExitCode::InputErrors);
  return static_cast<int>(result.complete && result.consistent ? ExitCode::Ok
                                                               : ExitCode::GroundingIncomplete);
}

}  // namespace btgc::driver
