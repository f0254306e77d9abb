// For the driver's tests: btgc run in process on the real file system with an overlay for
// in-memory inputs, the stdlib of the source tree, and stdout/stderr kept as strings.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/driver/driver.h"

namespace btgc::driver::testing {

struct DriverHarness {
  RealFileSystem real;
  OverlayFileSystem fs{&real};
  DriverEnvironment environment;
  std::string out, err;
  DriverHarness() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }
  int run(const std::vector<std::string>& args) {
    std::ostringstream o, e;
    const int code = Run(args, fs, o, e, environment);
    out = o.str();
    err = e.str();
    return code;
  }
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace btgc::driver::testing
