// The file system the compiler reads through. The CLI uses the real one; golden tests and the
// language server use an in-memory overlay, so all of them share one in-process entry point.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace btgc {

class FileSystem {
 public:
  virtual ~FileSystem() = default;
  enum class Status { Ok, NotFound, IsDirectory, Unreadable };
  // Reads a whole file. On failure returns nullopt and sets `status` (and `reason` for humans).
  virtual std::optional<std::string> read(const std::string& path, Status& status,
                                          std::string& reason) const = 0;
  // Lexically normalised absolute form of `path` (no symlink resolution), used as a file's key.
  virtual std::string normalize(const std::string& path) const;
};

class RealFileSystem : public FileSystem {
 public:
  std::optional<std::string> read(const std::string& path, Status& status,
                                  std::string& reason) const override;
};

// Files in memory shadow the underlying file system (unsaved editor buffers, test inputs).
class OverlayFileSystem : public FileSystem {
 public:
  explicit OverlayFileSystem(const FileSystem* base = nullptr) : base_(base) {}
  void set(const std::string& path, std::string text) { files_[normalize(path)] = std::move(text); }
  void erase(const std::string& path) { files_.erase(normalize(path)); }
  std::optional<std::string> read(const std::string& path, Status& status,
                                  std::string& reason) const override;

 private:
  const FileSystem* base_;
  std::map<std::string, std::string> files_;
};

}  // namespace btgc
