#include "compiler/check/load.h"

#include <filesystem>
#include <map>
#include <optional>

#include "compiler/parse/parse.h"

namespace btgc::check {

std::vector<std::string> searchPaths(const std::string& written, const std::string& from,
                                     const std::vector<std::string>& import_paths) {
  std::filesystem::path path(written);
  if (path.is_absolute()) return {written};
  std::vector<std::string> out;
  out.push_back((std::filesystem::path(from).parent_path() / path).string());
  for (const std::string& dir : import_paths)
    out.push_back((std::filesystem::path(dir) / path).string());
  return out;
}

namespace {

class Loader {
 public:
  Loader(const FileSystem& fs, SourceMap& sources, const CheckOptions& options,
         DiagnosticSink& diags)
      : fs_(fs), sources_(sources), options_(options), diags_(diags) {}

  LoadedFiles run(const std::string& root) {
    std::string path = fs_.normalize(root);
    FileSystem::Status status = FileSystem::Status::Ok;
    std::string reason;
    std::optional<std::string> text = fs_.read(path, status, reason);
    if (!text || text->size() > options_.max_file_bytes) {
      // The diagnostic needs a file to point at even though there is no text.
      FileId id = sources_.add(path, "");
      reportUnreadable(root, Span{id, 0, 0}, status, reason, text ? text->size() : 0);
      return std::move(result_);
    }
    load(path, root, std::move(*text));
    return std::move(result_);
  }

 private:
  void reportUnreadable(const std::string& shown, Span at, FileSystem::Status status,
                        const std::string& reason, std::size_t size) {
    if (status == FileSystem::Status::Ok) {  // read fine, but too large
      diags_.report(DiagnosticKind::FileTooLarge, at,
                    {shown, std::to_string(size), std::to_string(options_.max_file_bytes)});
    } else if (status == FileSystem::Status::IsDirectory) {
      diags_.report(DiagnosticKind::FileIsDirectory, at, {shown});
    } else {
      diags_.report(DiagnosticKind::FileNotFound, at, {shown, reason});
    }
  }

  // Parses a file that has been read, then loads its imports depth-first.
  void load(const std::string& path, const std::string& shown, std::string text) {
    FileId id = sources_.add(path, std::move(text));
    std::size_t index = result_.files.size();
    loaded_[path] = index;
    ParseOptions parse_options;
    parse_options.cache = options_.parse_cache;
    result_.files.push_back(Parse(sources_, id, parse_options, diags_));
    stack_.push_back({path, shown});
    // Copied: loading an import appends to result_.files, which may move this file's AST.
    std::vector<ast::ImportDecl> imports = result_.files[index].imports;
    for (const ast::ImportDecl& import : imports) loadImport(import, path);
    stack_.pop_back();
    result_.dependency_order.push_back(index);
  }

  void loadImport(const ast::ImportDecl& import, const std::string& from) {
    bool saw_directory = false;
    for (const std::string& candidate : searchPaths(import.path, from, options_.import_paths)) {
      std::string path = fs_.normalize(candidate);
      for (std::size_t i = 0; i < stack_.size(); ++i) {
        if (stack_[i].path != path) continue;
        std::string chain;
        for (std::size_t j = i; j < stack_.size(); ++j) chain += stack_[j].shown + " -> ";
        diags_.report(DiagnosticKind::ImportCycle, import.span, {chain + import.path}).hint =
            "move what both files need into a third file that both import";
        return;
      }
      if (loaded_.count(path)) return;  // a diamond: already loaded, not a cycle
      FileSystem::Status status = FileSystem::Status::Ok;
      std::string reason;
      std::optional<std::string> text = fs_.read(path, status, reason);
      if (text && text->size() <= options_.max_file_bytes) {
        load(path, import.path, std::move(*text));
        return;
      }
      if (status == FileSystem::Status::IsDirectory) {
        saw_directory = true;
        continue;
      }
      if (status != FileSystem::Status::NotFound) {
        reportUnreadable(import.path, import.span, status, reason, text ? text->size() : 0);
        return;
      }
    }
    if (saw_directory) {
      diags_.report(DiagnosticKind::FileIsDirectory, import.span, {import.path});
      return;
    }
    Diagnostic& d = diags_.report(DiagnosticKind::ImportNotFound, import.span, {import.path});
    d.hint = "searched next to the importing file";
    if (!options_.import_paths.empty()) d.hint += " and in the import paths";
  }

  struct OpenFile {
    std::string path;   // normalised
    std::string shown;  // as the user wrote it, for the cycle chain
  };

  const FileSystem& fs_;
  SourceMap& sources_;
  const CheckOptions& options_;
  DiagnosticSink& diags_;
  LoadedFiles result_;
  std::map<std::string, std::size_t> loaded_;
  std::vector<OpenFile> stack_;
};

}  // namespace

LoadedFiles loadFiles(const std::string& root, const FileSystem& fs, SourceMap& sources,
                      const CheckOptions& options, DiagnosticSink& diagnostics) {
  return Loader(fs, sources, options, diagnostics).run(root);
}

}  // namespace btgc::check
