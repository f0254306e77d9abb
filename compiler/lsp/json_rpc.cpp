#include "compiler/lsp/json_rpc.h"

#include <cctype>
#include <istream>
#include <ostream>

namespace btgc::lsp {

std::optional<std::string> readMessage(std::istream& in) {
  while (true) {
    std::size_t length = 0;
    bool has_length = false;
    std::string line;
    bool any_header = false;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) {
        if (any_header) break;
        continue;  // stray blank lines between messages
      }
      any_header = true;
      const std::string key = "content-length:";
      std::string lower;
      for (char c : line.substr(0, key.size())) lower += static_cast<char>(std::tolower(c));
      if (lower == key) {
        try {
          length = std::stoul(line.substr(key.size()));
          has_length = true;
        } catch (const std::exception&) {
          has_length = false;
        }
      }
    }
    if (!in) return std::nullopt;
    if (!has_length) continue;
    std::string body(length, '\0');
    in.read(body.data(), static_cast<std::streamsize>(length));
    if (static_cast<std::size_t>(in.gcount()) != length) return std::nullopt;
    return body;
  }
}

void writeMessage(std::ostream& out, const std::string& body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace btgc::lsp
