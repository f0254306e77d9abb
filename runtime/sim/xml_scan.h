// A small XML scanner for URDF checking: elements, attributes and the byte offset of each, so
// that diagnostics can point at the line urdfdom only complains about. It understands what URDF
// files use (prolog, comments, elements, attributes, text, CDATA) and stops at the first
// malformation with its offset. Not a validating or namespace-aware parser.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btgc::sim::xml {

struct Attribute {
  std::string name;
  std::string value;            // entities &lt; &gt; &amp; &quot; &apos; decoded
  std::uint32_t value_begin = 0, value_end = 0;  // byte range of the value, quotes excluded
};

struct Element {
  std::string name;
  std::uint32_t begin = 0, end = 0;  // byte range of the start tag, '<' to '>' inclusive
  std::vector<Attribute> attributes;
  std::vector<std::unique_ptr<Element>> children;

  const Attribute* attribute(std::string_view attribute_name) const;
  const Element* child(std::string_view element_name) const;  // the first one
  std::vector<const Element*> childrenNamed(std::string_view element_name) const;
};

struct ScanError {
  std::uint32_t offset = 0;
  std::string message;
};

// The document element, or the first error.
struct ScanResult {
  std::unique_ptr<Element> root;
  std::optional<ScanError> error;
};
ScanResult scan(std::string_view text);

}  // namespace btgc::sim::xml
