#include "compiler/driver/check_command.h"

#include <ostream>

#include "compiler/check/check.h"
#include "runtime/sim/robot_model.h"
#include "runtime/sim/world.h"

namespace btgc::driver {
namespace {

// A checked scene must also load into the simulator that `btgc run` and `btgc ground` use: every
// robot's URDF parses into a kinematic tree (E060-E067) and every body can be simulated (E068).
// Building a world takes a few milliseconds, so `check` catches these before a long run does.
void checkScenesSimulate(const model::Domain& domain, const FileSystem& fs, SourceMap& sources,
                         DiagnosticSink& diagnostics) {
  for (const model::Scene& scene : domain.scenes) {
    const std::size_t errors_before = diagnostics.errorCount();
    sim::RobotModels robots = sim::loadSceneRobots(scene, fs, sources, diagnostics);
    if (diagnostics.errorCount() == errors_before)
      sim::World::build(domain, scene, robots, diagnostics);
  }
}

}  // namespace

int RunCheck(const CheckCommandOptions& options, DriverContext& context) {
  if (options.dump != DumpKind::None && options.compile.format != DiagnosticFormat::Text)
    return context.usageError("check",
                              "--dump writes text to stdout; it cannot be combined with "
                              "--diagnostics-format=json or sarif, which write there too");

  const CheckOptions check_options = context.checkOptions(options.compile);
  DiagnosticReporter reporter(context, options.compile);
  for (const std::string& file : options.files) {
    SourceMap sources;
    DiagnosticSink diagnostics;
    CheckResult result = Check(file, context.fs, sources, check_options, diagnostics);
    if (result.domain) checkScenesSimulate(*result.domain, context.fs, sources, diagnostics);
    // Dumps show what the checker understood even when it reported errors, which is what a
    // test of error recovery wants to see; the model exists only for error-free input.
    if (options.dump == DumpKind::Ast && !result.files.empty())
      context.out << ast::dump(result.files.front(), sources);
    if (options.dump == DumpKind::Model && result.domain)
      context.out << model::dump(*result.domain);
    reporter.add(sources, diagnostics, file);
  }
  reporter.finish();
  return static_cast<int>(reporter.exitCode());
}

}  // namespace btgc::driver
