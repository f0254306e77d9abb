// JSON-RPC 2.0 framing over a byte stream, as LSP uses it: `Content-Length: N\r\n\r\n` then N
// bytes of JSON. The JSON itself is nlohmann::json's (docs/decisions/004-json-library.md).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

namespace btgc::lsp {

// The body of the next message; nullopt at the end of the stream. Headers other than
// Content-Length are ignored; a header block without one is skipped.
std::optional<std::string> readMessage(std::istream& in);

void writeMessage(std::ostream& out, const std::string& body);

}  // namespace btgc::lsp
