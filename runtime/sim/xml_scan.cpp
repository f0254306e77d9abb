#include "runtime/sim/xml_scan.h"

#include <cctype>
#include <cstring>

namespace btgc::sim::xml {

const Attribute* Element::attribute(std::string_view attribute_name) const {
  for (const Attribute& a : attributes)
    if (a.name == attribute_name) return &a;
  return nullptr;
}

const Element* Element::child(std::string_view element_name) const {
  for (const auto& c : children)
    if (c->name == element_name) return c.get();
  return nullptr;
}

std::vector<const Element*> Element::childrenNamed(std::string_view element_name) const {
  std::vector<const Element*> out;
  for (const auto& c : children)
    if (c->name == element_name) out.push_back(c.get());
  return out;
}

namespace {

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
         c == ':' || static_cast<unsigned char>(c) >= 0x80;
}

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  ScanResult run() {
    ScanResult result;
    std::vector<Element*> open;  // the chain of elements not yet closed
    while (pos_ < text_.size() && !error_) {
      if (text_[pos_] != '<') {
        ++pos_;  // text content (or whitespace) is ignored
        continue;
      }
      if (startsWith("<!--")) {
        skipPast("-->", "unterminated comment");
      } else if (startsWith("<![CDATA[")) {
        skipPast("]]>", "unterminated CDATA section");
      } else if (startsWith("<?")) {
        skipPast("?>", "unterminated processing instruction");
      } else if (startsWith("<!")) {
        skipPast(">", "unterminated declaration");
      } else if (startsWith("</")) {
        std::uint32_t at = pos_;
        pos_ += 2;
        std::string name = readName();
        skipSpace();
        if (!consume('>')) return fail(result, pos_, "expected '>' to end </" + name);
        if (open.empty()) return fail(result, at, "unexpected end tag </" + name + ">");
        if (open.back()->name != name)
          return fail(result, at,
                      "end tag </" + name + "> does not match <" + open.back()->name + ">");
        open.pop_back();
      } else {
        auto element = std::make_unique<Element>();
        element->begin = pos_;
        ++pos_;
        element->name = readName();
        if (element->name.empty()) return fail(result, pos_, "expected an element name after '<'");
        bool self_closing = false;
        if (!readAttributes(*element, self_closing)) return fail(result, error_offset_, message_);
        element->end = pos_;
        Element* raw = element.get();
        if (open.empty()) {
          if (result.root) return fail(result, element->begin, "more than one document element");
          result.root = std::move(element);
        } else {
          open.back()->children.push_back(std::move(element));
        }
        if (!self_closing) open.push_back(raw);
      }
    }
    if (error_) return fail(result, error_offset_, message_);
    if (!open.empty())
      return fail(result, open.back()->begin, "element <" + open.back()->name + "> is never closed");
    if (!result.root) return fail(result, 0, "no document element");
    return result;
  }

 private:
  static ScanResult fail(ScanResult& result, std::uint32_t offset, std::string message) {
    ScanResult failed;
    failed.error = ScanError{offset, std::move(message)};
    result.root.reset();
    return failed;
  }

  bool startsWith(const char* s) const { return text_.substr(pos_, std::strlen(s)) == s; }

  void skipPast(const char* terminator, const char* message) {
    std::size_t found = text_.find(terminator, pos_);
    if (found == std::string_view::npos) {
      error_ = true;
      error_offset_ = pos_;
      message_ = message;
      pos_ = static_cast<std::uint32_t>(text_.size());
      return;
    }
    pos_ = static_cast<std::uint32_t>(found + std::strlen(terminator));
  }

  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  std::string readName() {
    std::uint32_t start = pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  bool readAttributes(Element& element, bool& self_closing) {
    for (;;) {
      skipSpace();
      if (pos_ >= text_.size()) return setError(element.begin, "unterminated start tag <" + element.name);
      if (consume('>')) return true;
      if (startsWith("/>")) {
        pos_ += 2;
        self_closing = true;
        return true;
      }
      Attribute attribute;
      attribute.name = readName();
      if (attribute.name.empty())
        return setError(pos_, "unexpected character '" + std::string(1, text_[pos_]) +
                                  "' in <" + element.name + ">");
      skipSpace();
      if (!consume('=')) return setError(pos_, "expected '=' after attribute " + attribute.name);
      skipSpace();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\''))
        return setError(pos_, "expected a quoted value for attribute " + attribute.name);
      char quote = text_[pos_++];
      std::size_t close = text_.find(quote, pos_);
      if (close == std::string_view::npos)
        return setError(pos_ - 1, "unterminated value of attribute " + attribute.name);
      attribute.value_begin = pos_;
      attribute.value_end = static_cast<std::uint32_t>(close);
      attribute.value = decode(text_.substr(pos_, close - pos_));
      pos_ = static_cast<std::uint32_t>(close + 1);
      element.attributes.push_back(std::move(attribute));
    }
  }

  static std::string decode(std::string_view raw) {
    static const std::pair<const char*, char> entities[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      bool replaced = false;
      if (raw[i] == '&')
        for (const auto& [name, c] : entities)
          if (raw.substr(i, std::strlen(name)) == name) {
            out += c;
            i += std::strlen(name) - 1;
            replaced = true;
            break;
          }
      if (!replaced) out += raw[i];
    }
    return out;
  }

  bool setError(std::uint32_t offset, std::string message) {
    error_ = true;
    error_offset_ = offset;
    message_ = std::move(message);
    return false;
  }

  std::string_view text_;
  std::uint32_t pos_ = 0;
  bool error_ = false;
  std::uint32_t error_offset_ = 0;
  std::string message_;
};

}  // namespace

ScanResult scan(std::string_view text) { return Scanner(text).run(); }

}  // namespace btgc::sim::xml
