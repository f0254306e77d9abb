#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "compiler/driver/driver.h"

namespace btgc::driver {

const char* Version() { return BTGC_VERSION; }

DriverEnvironment DriverEnvironment::fromProcess(const char* argv0) {
  DriverEnvironment env;
  if (const char* stdlib = std::getenv("BTGC_STDLIB")) env.stdlib_override = std::string(stdlib);

  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec && argv0) exe = std::filesystem::absolute(argv0, ec);
  if (!exe.empty()) env.executable_dir = exe.parent_path().string();

  const char* term = std::getenv("TERM");
  env.stderr_is_terminal = ::isatty(STDERR_FILENO) == 1 && !std::getenv("NO_COLOR") &&
                           !(term && std::strcmp(term, "dumb") == 0);

  std::filesystem::path cwd = std::filesystem::current_path(ec);
  if (!ec) env.current_dir = cwd.lexically_normal().string();
  return env;
}

}  // namespace btgc::driver
