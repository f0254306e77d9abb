#include "compiler/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace btgc {

bool writeFileAtomically(const std::string& path, std::string_view content, std::string& error) {
  // The temporary file must live in the target's directory: rename() does not cross devices.
  std::vector<char> temp(path.begin(), path.end());
  const char suffix[] = ".tmp.XXXXXX";
  temp.insert(temp.end(), suffix, suffix + sizeof suffix);  // includes the terminating NUL
  int fd = mkstemp(temp.data());
  if (fd < 0) {
    error = "cannot create a file next to '" + path + "': " + std::strerror(errno);
    return false;
  }
  auto fail = [&](const std::string& what) {
    error = what + " '" + path + "': " + std::strerror(errno);
    close(fd);
    unlink(temp.data());
    return false;
  };
  for (std::size_t written = 0; written < content.size();) {
    ssize_t n = write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("cannot write");
    }
    written += static_cast<std::size_t>(n);
  }
  // mkstemp creates the file 0600; outputs are ordinary files (0644, less the umask).
  mode_t mask = umask(0);
  umask(mask);
  if (fchmod(fd, 0666 & ~mask) != 0) return fail("cannot set the mode of");
  if (fsync(fd) != 0) return fail("cannot flush");
  if (close(fd) != 0) {
    error = "cannot close '" + path + "': " + std::strerror(errno);
    unlink(temp.data());
    return false;
  }
  if (std::rename(temp.data(), path.c_str()) != 0) {
    error = "cannot replace '" + path + "': " + std::strerror(errno);
    unlink(temp.data());
    return false;
  }
  return true;
}

bool createDirectories(const std::string& path, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (std::filesystem::is_directory(path)) return true;
  error = "cannot create the directory '" + path + "'" + (ec ? ": " + ec.message() : "");
  return false;
}

}  // namespace btgc
