// What comments mean beyond being kept: `// btg-allow(W001, W005)` suppressions, and the doc
// comment of a top-level declaration (the comment block right above it, no blank line between).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"

namespace btgc::parse {

// The suppression a comment carries, if any: `btg-allow(` codes separated by commas `)`.
std::optional<ast::Suppression> suppressionIn(const ast::Comment& comment);

// The comment text without its markers: `// a` -> "a"; `/* a\n * b */` -> "a\nb".
std::string commentBody(const std::string& comment);

// Attaches doc comments to file.decls. `comments` must be in source order.
void attachDocComments(const std::string& text, const std::vector<ast::Comment>& comments,
                       std::vector<ast::TopLevel>& decls);

}  // namespace btgc::parse
