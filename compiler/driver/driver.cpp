// The command line. This is the only file that includes CLI11 (it costs ~11 s to compile):
// subcommands live in <name>_command.{h,cpp} and receive plain option structs filled here.
#include "compiler/driver/driver.h"

#include <functional>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "compiler/driver/check_command.h"
#include "compiler/driver/driver_context.h"
#include "compiler/driver/lint_command.h"
#include "compiler/driver/lsp_command.h"
#include "compiler/driver/export_command.h"
#include "compiler/driver/fmt_command.h"
#include "compiler/driver/ground_command.h"
#include "compiler/driver/plan_command.h"
#include "compiler/driver/run_command.h"

namespace btgc::driver {
namespace {

// Binds subcommands to their option structs and remembers which one the command line chose.
class CommandRegistry {
 public:
  explicit CommandRegistry(DriverContext& context) : context_(context) {}

  template <typename Options>
  struct Added {
    Options& options;
    CLI::App* command;
  };

  // Adds `name` to `app`; when the command line selects it, `run(options, context)` runs.
  template <typename Options>
  Added<Options> add(CLI::App& app, const std::string& name, const std::string& description,
                     const std::string& examples,
                     int (*run)(const Options&, DriverContext&)) {
    auto options = std::make_shared<Options>();
    storage_.push_back(options);
    CLI::App* command = app.add_subcommand(name, description);
    command->footer("Examples:\n" + examples);
    command->callback([this, options, run] {
      selected_ = [this, options, run] { return run(*options, context_); };
    });
    return {*options, command};
  }

  bool hasSelection() const { return static_cast<bool>(selected_); }
  int runSelected() { return selected_(); }

 private:
  DriverContext& context_;
  std::vector<std::shared_ptr<void>> storage_;  // the option structs CLI11 writes into
  std::function<int()> selected_;
};

// A flag whose value is one of a few words, stored as the matching enum value. (CLI11's own
// enum mapping shows integers in --help and in its error messages.)
template <typename Enum>
CLI::Option* addChoice(CLI::App* command, const std::string& flag, Enum& target,
                       std::vector<std::pair<std::string, Enum>> choices,
                       const std::string& help) {
  std::string names;
  for (const auto& [name, value] : choices) names += (names.empty() ? "" : "|") + name;
  CLI::Validator one_of(
      [choices, names](std::string& value) -> std::string {
        for (const auto& choice : choices)
          if (value == choice.first) return "";
        return "'" + value + "' is not one of " + names;
      },
      "");
  return command
      ->add_option_function<std::string>(
          flag,
          [&target, choices](const std::string& value) {
            for (const auto& [name, enum_value] : choices)
              if (value == name) target = enum_value;
          },
          help)
      ->check(one_of)
      ->type_name(names);
}

// The flags shared by every command that compiles .btg files (CompileOptions).
void addCompileFlags(CLI::App* command, CompileOptions& options) {
  addChoice(command, "--diagnostics-format", options.format,
            {{"text", DiagnosticFormat::Text},
             {"json", DiagnosticFormat::Json},
             {"sarif", DiagnosticFormat::Sarif}},
            "How diagnostics are written: text on stderr (the default), json or sarif on stdout");
  command->add_option("-I,--import-dir", options.import_dirs,
                      "Search DIR for imports, after the importing file's folder (repeatable)")
      ->type_name("DIR")
      ->allow_extra_args(false);
  command->add_flag("--werror", options.werror, "Treat warnings as errors (and exit 1)");
  command->add_option("--max-file-size", options.max_file_bytes,
                      "Refuse (E004) files larger than this many bytes (default 64 MiB)")
      ->type_name("BYTES")
      ->check(CLI::PositiveNumber.description(""));
  addChoice(command, "--color", options.color,
            {{"auto", ColorMode::Auto}, {"always", ColorMode::Always}, {"never", ColorMode::Never}},
            "Colour text diagnostics: auto (when stderr is a terminal), always or never");
}

// Every subcommand is registered here, in the order `btgc --help` lists them. To add one:
// write <name>_command.{h,cpp} with an options struct and `int Run<Name>(const Options&,
// DriverContext&)`, include its header above, and add one block below that declares its flags.
void registerSubcommands(CLI::App& app, CommandRegistry& registry) {
  {
    auto [options, command] = registry.add<CheckCommandOptions>(
        app, "check", "Parse, resolve and type-check .btg files and their imports",
        "  btgc check examples/blocks.btg\n"
        "  btgc check -I vendor/btg domain.btg tasks.btg\n"
        "  btgc check --dump=model examples/cover.btg\n"
        "  btgc check --diagnostics-format=sarif examples/*.btg > btgc.sarif\n",
        RunCheck);
    command->add_option("files", options.files, ".btg files to check")
        ->required()
        ->type_name("FILE");
    addChoice(command, "--dump", options.dump, {{"ast", DumpKind::Ast}, {"model", DumpKind::Model}},
              "Print the AST or the checked model of each FILE on stdout");
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<LintCommandOptions>(
        app, "lint", "Check .btg files, then lint their action models (warnings W0xx)",
        "  btgc lint examples/blocks.btg\n"
        "  btgc lint --werror examples/*.btg\n"
        "  btgc lint --allow W005 --allow unused-policy domain.btg\n"
        "  (in a file: `// btg-allow(W004)` silences W004 on its line and the next)\n",
        RunLint);
    command->add_option("files", options.files, ".btg files to lint")
        ->required()
        ->type_name("FILE");
    command->add_option("--allow", options.allow,
                        "Never report this warning (code or name; repeatable)")
        ->type_name("W0xx")
        ->allow_extra_args(false);
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<PlanCommandOptions>(
        app, "plan", "Plan a behavior tree for each task from the declared action models",
        "  btgc plan examples/blocks.btg\n"
        "  btgc plan examples/blocks.btg --task hard --format xml -o hard.xml\n"
        "  btgc plan examples/cook_meal.btg --all --search greedy --tree path\n"
        "  btgc plan domain.btg --tasks Kitchen --task breakfast --simulate --stats\n"
        "Exit 3 when a task has no tree (its planning context on stderr says why).\n",
        RunPlan);
    command->add_option("file", options.file, "The .btg file")->required()->type_name("FILE");
    command->add_option("--tasks", options.selection.task_set,
                        "Plan only this task set (needed when a task name is in several)")
        ->type_name("SET");
    command->add_option("--task", options.selection.tasks, "Plan only this task (repeatable)")
        ->type_name("T")
        ->allow_extra_args(false);
    command->add_flag("--all", options.all, "Plan every task (the default)");
    addChoice(command, "--search", options.search,
              {{"ucs", plan::SearchMode::Ucs}, {"astar", plan::SearchMode::AStar},
               {"greedy", plan::SearchMode::Greedy}, {"weighted", plan::SearchMode::Weighted}},
              "Search: ucs (optimal, OBTEA; the default), astar (optimal, h_max), greedy "
              "(h_add, fastest) or weighted (g + W*h_add)");
    command->add_option("--weight", options.weight, "W for --search weighted (default 2)")
        ->type_name("W");
    addChoice(command, "--tree", options.tree,
              {{"explored", plan::TreeScope::Explored}, {"path", plan::TreeScope::Path}},
              "explored: every expanded condition, reacts to more states (the default); "
              "path: only the solution's conditions, the smallest tree");
    addChoice(command, "--format", options.format,
              {{"text", TreeFormat::Text}, {"xml", TreeFormat::Xml}, {"dot", TreeFormat::Dot},
               {"json", TreeFormat::Json}},
              "Output: text, xml (BehaviorTree.CPP v4), dot or json; default from -o's "
              "extension, else text");
    command->add_option("-o,--output", options.output, "Write the trees to OUT (atomically)")
        ->type_name("OUT");
    command->add_option("--max-expansions", options.max_expansions,
                        "Give up a task after N expanded conditions (default: no limit)")
        ->type_name("N");
    command->add_flag("--simulate", options.simulate,
                      "Tick each tree against the symbolic model; exit 4 if one fails");
    command->add_flag("--stats", options.stats, "Print grounding and search statistics on stderr");
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<ExportCommandOptions>(
        app, "export", "Write PDDL, BehaviorTree.CPP XML, DOT or JSON files into a directory",
        "  btgc export examples/blocks.btg --pddl -o out/\n"
        "  btgc export examples/cover.btg --xml --dot -o out/\n",
        RunExport);
    command->add_option("file", options.file, "The .btg file")->required()->type_name("FILE");
    command->add_option("-o,--output", options.output_dir, "The directory to write into")
        ->required()
        ->type_name("DIR");
    command->add_flag("--pddl", options.pddl, "domain.pddl and <TaskSet>-<task>.pddl");
    command->add_flag("--xml", options.xml, "<TaskSet>.xml (BehaviorTree.CPP v4)");
    command->add_flag("--dot", options.dot, "<TaskSet>.dot (Graphviz)");
    command->add_flag("--json", options.json, "<TaskSet>.json (trees, plans, contexts)");
    command->add_option("--tasks", options.selection.task_set, "Trees of this task set only")
        ->type_name("SET");
    command->add_option("--task", options.selection.tasks, "Trees of this task only (repeatable)")
        ->type_name("T")
        ->allow_extra_args(false);
    addChoice(command, "--search", options.search,
              {{"ucs", plan::SearchMode::Ucs}, {"astar", plan::SearchMode::AStar},
               {"greedy", plan::SearchMode::Greedy}, {"weighted", plan::SearchMode::Weighted}},
              "Search for the trees (see btgc plan --help)");
    addChoice(command, "--tree", options.tree,
              {{"explored", plan::TreeScope::Explored}, {"path", plan::TreeScope::Path}},
              "Tree scope (see btgc plan --help)");
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<GroundCommandOptions>(
        app, "ground", "Ground a complete and consistent BT system (CABTO): propose, sample, refine",
        "  btgc ground examples/blocks_holes.btg\n"
        "  btgc ground examples/cover_bare.btg -o out/cover --jobs 2 --seed 3\n"
        "  btgc ground examples/blocks_defects.btg --max-trials 16 --budget 120\n"
        "  btgc ground domain.btg --proposer llm --llm-endpoint http://localhost:8080/v1 "
        "--llm-model gpt-4o\n"
        "Exit 0 when complete and consistent, 3 when not (the report says what is missing).\n",
        RunGround);
    command->add_option("file", options.file, "The .btg file")->required()->type_name("FILE");
    command->add_option("-o,--output", options.output_dir,
                        "Write the grounded system into DIR (default build/ground/<domain>/)")
        ->type_name("DIR");
    command->add_option("--seed", options.seed, "Seed of every random choice (default 1)");
    command->add_option("--jobs", options.jobs, "Trials in parallel (default: one per core)");
    command->add_option("--max-trials", options.max_trials,
                        "N_max: trials per candidate model before it is refined (default 12)");
    command->add_option("--budget", options.budget,
                        "Stop after this many seconds of wall time with a partial report")
        ->type_name("SECONDS");
    command->add_flag("--fresh", options.fresh, "Ignore the cache of verified actions in DIR");
    command->add_option("--proposer", options.proposer,
                        "Model proposer: contextual (offline, the default) or llm");
    command->add_option("--llm-endpoint", options.llm_endpoint,
                        "OpenAI-compatible API base URL for --proposer llm (key: $OPENAI_API_KEY)")
        ->type_name("URL");
    command->add_option("--llm-model", options.llm_model, "Model name for --proposer llm");
    command->add_flag("--no-planning-contexts", options.no_planning_contexts,
                      "Ablation: propose without the planner's contexts (the paper's w/o)");
    command->add_flag("--no-execution-contexts", options.no_execution_contexts,
                      "Ablation: sample hyperparameters blindly");
    addChoice(command, "--world", options.world,
              {{"sim", GroundWorld::Simulation}, {"symbolic", GroundWorld::Symbolic}},
              "Where trials run: sim (Simbody, the default) or symbolic (a tabletop without "
              "physics, for quick experiments and tests)");
    addChoice(command, "--report", options.report_format,
              {{"text", GroundReportFormat::Text}, {"json", GroundReportFormat::Json}},
              "The report on stdout: text (the default) or json");
    command->add_flag("--quiet", options.quiet, "Write the files only: no report, no progress");
    command->add_flag("--no-timings", options.no_timings,
                      "Leave wall times out of the reports (reproducible output)");
    command->add_flag("--trace", options.trace,
                      "Print every proposal, induction and verdict of the engine on stderr");
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<RunCommandOptions>(
        app, "run", "Plan a task (or load its tree) and tick it against the simulated robot",
        "  btgc run examples/blocks.btg --task easy\n"
        "  btgc run examples/cover.btg --task hard --record hard.jsonl\n"
        "  btgc run examples/blocks.btg --task easy --tree easy.xml --max-time 60\n"
        "  btgc run --system build/ground/blocks/system.json --task hard\n",
        RunRun);
    command->add_option("file", options.file, ".btg file with the domain, scene and tasks")
        ->type_name("FILE");
    command->add_option("--system", options.system,
                        "Run a grounded system (btgc ground's DIR/system.json): its .btg, its "
                        "trees and the policies and hyperparameters grounding chose")
        ->type_name("JSON");
    command->add_option("--task", options.task, "The task to run")->required()->type_name("T");
    command->add_option("--tasks", options.task_set,
                        "The task set of the task, when several have one of that name")
        ->type_name("SET");
    command->add_option("--tree", options.tree, "Run this BehaviorTree.CPP XML tree, not a plan")
        ->type_name("XML");
    command->add_option("--seed", options.seed, "Seed for setting the scene up to match init");
    command->add_option("--record", options.record, "Write a JSON-lines trace of every tick")
        ->type_name("FILE");
    command->add_option("--max-time", options.max_time, "Simulated seconds before giving up")
        ->type_name("S");
    command->add_option("--tick", options.tick_period, "Simulated seconds between ticks")
        ->type_name("S");
    addCompileFlags(command, options.compile);
  }
  {
    auto [options, command] = registry.add<FmtCommandOptions>(
        app, "fmt", "Format .btg files canonically (comments kept, meaning unchanged)",
        "  btgc fmt examples/blocks.btg            (the formatted text on stdout)\n"
        "  btgc fmt --write examples/*.btg         (rewrite the files that are not formatted)\n"
        "  btgc fmt --check examples/*.btg         (a diff and exit 1 if one is not formatted)\n",
        RunFmt);
    command->add_option("files", options.files, ".btg files to format")
        ->required()
        ->type_name("FILE");
    command->add_flag("--check", options.check,
                      "Write nothing; print a diff and exit 1 when a file is not formatted");
    command->add_flag("-w,--write", options.write, "Rewrite the files in place (atomically)");
    command->add_option("--max-width", options.max_width,
                        "Wrap literal lists before this column (default 100)")
        ->type_name("N");
    addChoice(command, "--color", options.compile.color,
              {{"auto", ColorMode::Auto}, {"always", ColorMode::Always}, {"never", ColorMode::Never}},
              "Colour the diagnostics of files with syntax errors");
  }
  {
    auto [options, command] = registry.add<LspCommandOptions>(
        app, "lsp", "Serve the Language Server Protocol on stdin/stdout (for editors)",
        "  btgc lsp                 (started by the editor; see docs/editors.md)\n"
        "  btgc lsp -I vendor/btg   (an extra import directory)\n",
        RunLsp);
    command->add_option("-I,--import-dir", options.import_dirs,
                        "Search DIR for imports, after the importing file's folder (repeatable)")
        ->type_name("DIR")
        ->allow_extra_args(false);
    command->add_option("--debounce", options.debounce_ms,
                        "Milliseconds without edits before diagnostics are published (default 30)")
        ->type_name("MS");
    command->add_flag("--stdio", options.stdio, "Use stdin/stdout (the default and only transport)");
  }
}

// The subcommand a failed command line was about, for the hint ("btgc lint --help").
std::string failedCommandName(const CLI::App& app) {
  for (const CLI::App* command : app.get_subcommands({}))
    if (command->parsed()) return command->get_name();
  return "";
}

}  // namespace

int Run(const std::vector<std::string>& args, const FileSystem& fs, std::ostream& out,
        std::ostream& err, const DriverEnvironment& environment) {
  DriverContext context{fs, out, err, environment};
  CommandRegistry registry(context);

  CLI::App app("btgc: a compiler for behavior-tree grounding (.btg files)", "btgc");
  app.set_version_flag("--version", std::string("btgc ") + Version(), "Print the version");
  app.require_subcommand(1);
  app.footer("Exit codes: 0 ok, 1 errors in the input, 2 usage, 3 grounding incomplete, "
             "4 task failed at run time, 5 internal error.\nRun 'btgc COMMAND --help' for a "
             "command's options and examples.");
  registerSubcommands(app, registry);

  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    return context.usageError(failedCommandName(app), e.what());
  }
  if (!registry.hasSelection()) return context.usageError("", "no command given");
  return registry.runSelected();
}

int Run(const std::vector<std::string>& args, const FileSystem& fs, std::ostream& out,
        std::ostream& err) {
  DriverEnvironment environment = DriverEnvironment::fromProcess(nullptr);
  environment.stderr_is_terminal = false;  // `err` is whatever stream the caller passed
  return Run(args, fs, out, err, environment);
}

}  // namespace btgc::driver
