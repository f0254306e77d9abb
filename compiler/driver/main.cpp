// The `btgc` executable: the real file system and the process streams around driver::Run().
#include <exception>
#include <iostream>

#include "compiler/base/file_system.h"
#include "compiler/driver/driver.h"

int main(int argc, char** argv) {
  using btgc::driver::ExitCode;
  try {
    btgc::RealFileSystem fs;
    std::vector<std::string> args(argv + 1, argv + argc);
    int code = btgc::driver::Run(args, fs, std::cout, std::cerr,
                                 btgc::driver::DriverEnvironment::fromProcess(argv[0]));
    std::cout.flush();
    return code;
  } catch (const std::exception& e) {
    std::cerr << "btgc: internal error: " << e.what()
              << "\nThis is a bug in btgc; please report it with the input that caused it.\n";
  } catch (...) {
    std::cerr << "btgc: internal error: unknown exception"
              << "\nThis is a bug in btgc; please report it with the input that caused it.\n";
  }
  return static_cast<int>(ExitCode::InternalError);
}
