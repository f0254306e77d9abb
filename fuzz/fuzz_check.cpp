// libFuzzer target: any bytes as a .btg file through `btgc check` and `btgc lint`, in process.
// Beyond what the sanitizers catch (crashes, leaks, UB), it asserts the invariants of
// tests/runner/diagnostic_invariants.h: exit code 0 or 1, every diagnostic inside its file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "compiler/driver/driver.h"
#include "tests/runner/diagnostic_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btgc;
  static const RealFileSystem real;  // the stdlib, for `import "std/..."`
  static const driver::DriverEnvironment environment = [] {
    driver::DriverEnvironment env;
    env.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib";
    return env;
  }();
  OverlayFileSystem files(&real);
  const std::string path = "/fuzz/input.btg";
  files.set(path, std::string(reinterpret_cast<const char*>(data), size));
  auto read = [&files](const std::string& file) -> std::optional<std::string> {
    FileSystem::Status status;
    std::string reason;
    return files.read(file, status, reason);
  };

  for (const char* command : {"check", "lint"}) {
    std::ostringstream out, err;
    int code = driver::Run({command, "--diagnostics-format=json", path}, files, out, err,
                           environment);
    auto violations = testing::diagnosticInvariantViolations(code, out.str(), read);
    if (!violations.empty()) {
      std::fprintf(stderr, "btgc %s broke an invariant:\n", command);
      for (const auto& v : violations) std::fprintf(stderr, "  %s\n", v.c_str());
      std::abort();
    }
  }
  return 0;
}
