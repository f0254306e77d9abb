// libFuzzer target for Parse() (configure with clang and -DBTGC_FUZZ=ON):
//   build/compiler/parse/btgc_parse_fuzz -max_len=4096 corpus/ ../stdlib/std ../examples
// Any input must end in located diagnostics: a crash, a sanitizer report, a hang or a diagnostic
// without a valid span is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compiler/parse/parse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btgc;
  SourceMap sources;
  const FileId id = sources.add("fuzz.btg", std::string(reinterpret_cast<const char*>(data), size));
  DiagnosticSink diagnostics;
  ast::File file = Parse(sources, id, ParseOptions{}, diagnostics);
  (void)ast::dump(file, sources);
  const std::string& text = sources.file(id).text();
  for (const Diagnostic& d : diagnostics.diagnostics()) {
    const Span s = d.span;
    const bool located = s.file == id && (text.empty() ? s.begin == 0 && s.end == 0
                                                       : s.begin < s.end && s.end <= text.size() &&
                                                             text[s.begin] != '\n');
    if (!located || d.message.empty()) __builtin_trap();
  }
  return 0;
}
