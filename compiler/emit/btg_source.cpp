#include "compiler/emit/btg_source.h"

#include <algorithm>
#include <sstream>

namespace btgc::emit {

namespace {

std::string clause(const model::Domain& d, const model::ActionSchema& a, const char* name,
                   const model::LiteralSet& set) {
  std::string out = std::string("  ") + name + ":";
  if (set.hole) return out + " ?;\n";
  if (set.literals.empty()) return out + " ;\n";
  for (std::size_t i = 0; i < set.literals.size(); ++i)
    out += (i ? ", " : " ") + d.toString(set.literals[i], a);
  return out + ";\n";
}

}  // namespace

std::string ActionSource(const model::Domain& d, const model::ActionSchema& a,
                         const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "// " << line << "\n";
  out << "action " << d.nameOf(a.name) << "(";
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    const model::Parameter& p = a.params[i];
    out << (i ? ", " : "") << d.nameOf(p.name) << ": "
        << (p.type.is_object ? d.nameOf(d.types.at(p.type.object_type).name)
                             : model::valueKindName(p.type.value));
  }
  out << ") {\n";
  out << clause(d, a, "pre", a.pre) << clause(d, a, "add", a.add) << clause(d, a, "del", a.del);
  if (!a.policies.empty()) {
    out << "  policy: ";
    for (std::size_t i = 0; i < a.policies.size(); ++i)
      out << (i ? " | " : "") << d.nameOf(d.policies.at(a.policies[i]).name);
    out << ";\n";
  }
  if (a.cost != 1.0) out << "  cost: " << model::formatQuantity(a.cost, model::ValueKind::Scalar) << ";\n";
  out << "}\n";
  return out.str();
}

std::string EditSource(const std::string& text, std::vector<SourceEdit> edits) {
  std::string appended;
  std::vector<SourceEdit> in_place;
  for (SourceEdit& e : edits) {
    if (e.span.valid() && e.span.begin <= e.span.end && e.span.end <= text.size())
      in_place.push_back(std::move(e));
    else
      appended += "\n" + e.text;
  }
  std::sort(in_place.begin(), in_place.end(),
            [](const SourceEdit& a, const SourceEdit& b) { return a.span.begin > b.span.begin; });
  std::string out = text;
  for (const SourceEdit& e : in_place) out.replace(e.span.begin, e.span.end - e.span.begin, e.text);
  if (!appended.empty()) {
    if (!out.empty() && out.back() != '\n') out += "\n";
    out += appended;
  }
  return out;
}

}  // namespace btgc::emit
