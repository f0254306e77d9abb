// .btg source text from the model: action declarations as the grounding engine writes them into
// the grounded file, and edits of a source file by span (so that everything the user wrote —
// comments, layout, the other declarations — stays as it was).
#pragma once

#include <string>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/model/domain.h"

namespace btgc::emit {

// One action declaration, with `comment` (one or more lines, without //) above it:
//   action Stack(r: arm, x: block, s: block) {
//     pre: Holding(r, x), Clear(s);
//     add: On(x, s), HandEmpty(r);
//     del: Holding(r, x), Clear(s);
//     policy: place_on;
//   }
// A hole prints as `?`, an empty clause as `pre: ;`; `cost:` appears only when it is not 1.
std::string ActionSource(const model::Domain& domain, const model::ActionSchema& action,
                         const std::string& comment = "");

// Replace the bytes [span.begin, span.end) of the text with `text`; an edit whose span is not
// valid appends its text at the end (after a blank line).
struct SourceEdit {
  Span span;
  std::string text;
};

// The text with the edits applied. Edits must not overlap; their order does not matter.
std::string EditSource(const std::string& text, std::vector<SourceEdit> edits);

}  // namespace btgc::emit
