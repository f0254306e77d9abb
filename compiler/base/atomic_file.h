// Writing output files so that nobody ever sees half of one: the text goes to a temporary file
// in the same directory, which is flushed and then renamed over the target (rename is atomic
// within a file system). A reader sees the old file or the new one; a crash leaves the old one.
#pragma once

#include <string>
#include <string_view>

namespace btgc {

// Returns false and says why in `error` (the temporary file is removed) on failure.
bool writeFileAtomically(const std::string& path, std::string_view content, std::string& error);

// mkdir -p: creates `path` and its missing parents. True when the directory exists afterwards.
bool createDirectories(const std::string& path, std::string& error);

}  // namespace btgc
