#include "runtime/sim/robot_model.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "runtime/sim/xml_scan.h"

namespace btgc::sim {
namespace {

Span spanOf(FileId file, std::uint32_t begin, std::uint32_t end) { return Span{file, begin, end}; }
Span spanOf(FileId file, const xml::Element& e) { return spanOf(file, e.begin, e.end); }
Span spanOf(FileId file, const xml::Attribute& a) { return spanOf(file, a.value_begin, a.value_end); }

// urdfdom reports through console_bridge (stderr by default). While it parses, its messages are
// collected here instead so that they can become a diagnostic.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parseQuietly(const std::string& text, std::string& error) {
  static std::mutex mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(mutex);
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  error = log.first_error.empty() ? "no reason given" : log.first_error;
  return model;
}

bool parseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

// The checks urdfdom either does not make or reports without a location. Returns false when the
// file must not be handed to urdfdom.
bool checkStructure(const xml::Element& robot, FileId file, DiagnosticSink& diags) {
  std::size_t errors_before = diags.errorCount();
  std::map<std::string, const xml::Element*> links;
  for (const xml::Element* link : robot.childrenNamed("link")) {
    const xml::Attribute* name = link->attribute("name");
    if (!name) continue;  // urdfdom reports a nameless link
    if (!links.emplace(name->value, link).second) {
      diags.report(DiagnosticKind::UrdfDuplicateName, spanOf(file, *name), {"link", name->value});
      continue;
    }
    const xml::Element* inertial = link->child("inertial");
    const xml::Element* mass = inertial ? inertial->child("mass") : nullptr;
    const xml::Attribute* mass_value = mass ? mass->attribute("value") : nullptr;
    double m = 0;
    if (inertial && (!mass_value || !parseNumber(mass_value->value, m) || !(m > 0))) {
      Span at = mass_value ? spanOf(file, *mass_value) : spanOf(file, mass ? *mass : *inertial);
      diags.report(DiagnosticKind::UrdfBadMass, at,
                   {name->value, mass_value ? mass_value->value : std::string("missing")})
          .hint = "give the link a positive <mass value=...>, or remove <inertial> from a "
                  "massless frame link";
    }
  }

  std::set<std::string> joint_names;
  std::vector<const xml::Element*> planar;
  bool incomplete = false;  // a joint without parent or child: urdfdom explains that one
  std::map<std::string, std::pair<std::string, const xml::Element*>> parent_of;  // child link
  for (const xml::Element* joint : robot.childrenNamed("joint")) {
    const xml::Attribute* name = joint->attribute("name");
    const xml::Attribute* type = joint->attribute("type");
    if (!name || !type) continue;  // urdfdom reports these
    if (!joint_names.insert(name->value).second) {
      diags.report(DiagnosticKind::UrdfDuplicateName, spanOf(file, *name), {"joint", name->value});
      continue;
    }
    const std::string& t = type->value;
    if (t == "planar") {
      planar.push_back(joint);  // allowed as a mobile base only: checked once the root is known
    } else if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed") {
      diags.report(DiagnosticKind::UrdfUnsupportedJoint, spanOf(file, *type), {name->value, t});
    }
    if (t == "revolute" || t == "prismatic") {
      const xml::Element* limit = joint->child("limit");
      bool complete = limit && limit->attribute("lower") && limit->attribute("upper") &&
                      limit->attribute("effort") && limit->attribute("velocity");
      if (!complete)
        diags.report(DiagnosticKind::UrdfMissingLimit, spanOf(file, limit ? *limit : *joint),
                     {t, name->value})
            .hint = "add <limit lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>";
    }
    std::string parent_link, child_link;
    for (const char* role : {"parent", "child"}) {
      const xml::Element* e = joint->child(role);
      const xml::Attribute* link = e ? e->attribute("link") : nullptr;
      if (!link) {
        incomplete = true;
        continue;
      }
      if (!links.count(link->value)) {
        diags.report(DiagnosticKind::UrdfUnknownLink, spanOf(file, *link),
                     {name->value, role, link->value});
        continue;
      }
      (std::string(role) == "parent" ? parent_link : child_link) = link->value;
    }
    if (parent_link.empty() || child_link.empty()) continue;
    auto [it, inserted] = parent_of.emplace(child_link, std::make_pair(parent_link, joint));
    if (!inserted)
      diags.report(DiagnosticKind::UrdfCycle, spanOf(file, *joint),
                   {"link '" + child_link + "' is the child of both joint '" +
                    it->second.second->attribute("name")->value + "' and joint '" + name->value +
                    "'"});
  }
  if (diags.errorCount() > errors_before) return false;
  if (incomplete) return true;

  // Follow parents from every link: a walk that comes back is a cycle.
  for (const auto& [link, entry] : parent_of) {
    std::vector<std::string> path{link};
    std::string at = link;
    for (;;) {
      auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second.first;
      auto seen = std::find(path.begin(), path.end(), at);
      if (seen != path.end()) {
        if (seen != path.begin()) break;  // reported from the link that starts the cycle
        // `path` runs from child to parent; print it from parent to child.
        std::string chain = "'" + at + "'";
        for (auto i = path.rbegin(); i != path.rend(); ++i) chain += " -> '" + *i + "'";
        diags.report(DiagnosticKind::UrdfCycle, spanOf(file, *entry.second),
                     {"the joints form a cycle " + chain});
        return false;
      }
      path.push_back(at);
    }
  }
  std::vector<std::string> roots;
  for (const auto& [name, element] : links)
    if (!parent_of.count(name)) roots.push_back(name);
  if (roots.size() > 1) {
    diags.report(DiagnosticKind::UrdfCycle, spanOf(file, *links.at(roots[1])),
                 {"links '" + roots[0] + "' and '" + roots[1] +
                  "' both have no parent joint; a robot needs exactly one root link"});
    return false;
  }
  // A planar joint is a mobile base (docs/decisions/012-mobile-base.md): the one joint out of a
  // massless root frame, moving in the floor plane (axis z).
  for (const xml::Element* joint : planar) {
    const xml::Element* parent = joint->child("parent");
    const xml::Element* axis = joint->child("axis");
    const xml::Attribute* xyz = axis ? axis->attribute("xyz") : nullptr;
    const std::string& parent_link = parent->attribute("link")->value;
    std::size_t joints_out_of_parent = 0;
    for (const auto& [child, entry] : parent_of) joints_out_of_parent += entry.first == parent_link;
    bool from_root = roots.size() == 1 && parent_link == roots[0] && joints_out_of_parent == 1 &&
                     !links.at(parent_link)->child("inertial");
    double x = 1, y = 1, z = 0;
    bool vertical = xyz && std::sscanf(xyz->value.c_str(), "%lf %lf %lf", &x, &y, &z) == 3 &&
                    x == 0 && y == 0 && z > 0;
    if (!from_root || !vertical)
      diags.report(DiagnosticKind::UrdfUnsupportedJoint, spanOf(file, *joint->attribute("type")),
                   {joint->attribute("name")->value, "planar"})
          .hint = "a planar joint is supported as a mobile base only: the single joint out of a "
                  "massless root link, with <axis xyz=\"0 0 1\"/>";
  }
  return diags.errorCount() == errors_before;
}

bool isMoving(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

std::string findTcp(const urdf::ModelInterface& model) {
  std::string suffix_match;
  for (const auto& [name, link] : model.links_) {
    if (name == "tcp") return name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "_tcp") == 0 && suffix_match.empty())
      suffix_match = name;
  }
  return suffix_match;
}

}  // namespace

std::shared_ptr<const RobotModel> parseRobotModel(FileId file, const SourceMap& sources,
                                                  DiagnosticSink& diags) {
  const SourceFile& source = sources.file(file);
  xml::ScanResult scanned = xml::scan(source.text());
  if (scanned.error) {
    diags.report(DiagnosticKind::UrdfMalformedXml,
                 spanOf(file, scanned.error->offset, scanned.error->offset + 1),
                 {source.path(), scanned.error->message});
    return nullptr;
  }
  if (scanned.root->name != "robot") {
    diags.report(DiagnosticKind::UrdfMalformedXml, spanOf(file, *scanned.root),
                 {source.path(), "the document element is <" + scanned.root->name +
                                     ">, a URDF needs <robot>"});
    return nullptr;
  }
  if (!checkStructure(*scanned.root, file, diags)) return nullptr;

  std::string reason;
  urdf::ModelInterfaceSharedPtr parsed = parseQuietly(source.text(), reason);
  if (!parsed) {
    diags.report(DiagnosticKind::UrdfRejected, spanOf(file, *scanned.root), {source.path(), reason});
    return nullptr;
  }

  auto robot = std::make_shared<RobotModel>();
  robot->path = source.path();
  robot->file = file;
  robot->root_link = parsed->getRoot()->name;
  for (const urdf::JointSharedPtr& joint : parsed->getRoot()->child_joints)
    if (joint->type == urdf::Joint::PLANAR) {
      // A mobile base: the robot's own frame is the base link the planar joint moves.
      robot->base_joint = joint->name;
      robot->root_link = joint->child_link_name;
    }
  robot->tcp_link = findTcp(*parsed);
  std::set<std::string> on_chain;
  if (!robot->tcp_link.empty()) {
    for (urdf::LinkConstSharedPtr link = parsed->getLink(robot->tcp_link); link->parent_joint;
         link = parsed->getLink(link->parent_joint->parent_link_name)) {
      on_chain.insert(link->parent_joint->name);
      if (isMoving(*link->parent_joint)) robot->arm_joints.push_back(link->parent_joint->name);
    }
    std::reverse(robot->arm_joints.begin(), robot->arm_joints.end());
  }
  // Fingers: prismatic joints off the TCP chain, in file order.
  for (const xml::Element* joint : scanned.root->childrenNamed("joint")) {
    const std::string& name = joint->attribute("name")->value;
    urdf::JointConstSharedPtr j = parsed->getJoint(name);
    if (j && j->type == urdf::Joint::PRISMATIC && !on_chain.count(name))
      robot->gripper_joints.push_back(name);
  }
  robot->urdf = parsed;
  return robot;
}

std::shared_ptr<const RobotModel> loadRobotModel(const std::string& path, const FileSystem& fs,
                                                 SourceMap& sources, DiagnosticSink& diags,
                                                 Span requested_at) {
  std::string key = fs.normalize(path);
  FileId file = sources.find(key);
  if (file == kNoFile) {
    FileSystem::Status status;
    std::string reason;
    std::optional<std::string> text = fs.read(path, status, reason);
    if (!text) {
      diags.report(DiagnosticKind::FileNotFound, requested_at, {path, reason});
      return nullptr;
    }
    file = sources.add(key, std::move(*text));
  }
  return parseRobotModel(file, sources, diags);
}

RobotModels loadSceneRobots(const model::Scene& scene, const FileSystem& fs, SourceMap& sources,
                            DiagnosticSink& diags) {
  RobotModels models;
  std::set<std::string> failed;
  for (const model::SceneBody& body : scene.bodies) {
    if (body.shape.kind != model::Shape::Kind::Urdf) continue;
    const std::string& path = body.shape.urdf_path;
    if (models.count(path) || failed.count(path)) continue;
    if (auto robot = loadRobotModel(path, fs, sources, diags, body.span))
      models.emplace(path, std::move(robot));
    else
      failed.insert(path);
  }
  return models;
}

}  // namespace btgc::sim
