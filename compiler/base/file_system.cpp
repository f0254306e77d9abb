#include "compiler/base/file_system.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace btgc {

std::string FileSystem::normalize(const std::string& path) const {
  std::filesystem::path p(path);
  std::error_code ec;
  if (p.is_relative()) p = std::filesystem::current_path(ec) / p;
  return p.lexically_normal().string();
}

std::optional<std::string> RealFileSystem::read(const std::string& path, Status& status,
                                                std::string& reason) const {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    status = Status::IsDirectory;
    reason = "is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    status = std::filesystem::exists(path, ec) ? Status::Unreadable : Status::NotFound;
    reason = std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  status = Status::Ok;
  return std::move(ss).str();
}

std::optional<std::string> OverlayFileSystem::read(const std::string& path, Status& status,
                                                   std::string& reason) const {
  auto it = files_.find(normalize(path));
  if (it != files_.end()) {
    status = Status::Ok;
    return it->second;
  }
  if (base_) return base_->read(path, status, reason);
  status = Status::NotFound;
  reason = "No such file or directory";
  return std::nullopt;
}

}  // namespace btgc
