// Pass 4: scenes. Each item becomes a model::SceneBody: type, shape (sizes in metres, or a URDF
// file that must exist), pose, mass and the properties of scene_properties.h.
#include <algorithm>
#include <iterator>

#include "compiler/check/load.h"
#include "compiler/check/quantity.h"
#include "compiler/check/scene_properties.h"

namespace btgc::check {

using model::Shape;
using model::ValueKind;

namespace {

const char* roleName(ast::SceneItemKind kind) {
  switch (kind) {
    case ast::SceneItemKind::Robot: return "robot";
    case ast::SceneItemKind::Fixture: return "fixture";
    case ast::SceneItemKind::Object: return "object";
  }
  return "?";
}

model::BodyRole roleOf(ast::SceneItemKind kind) {
  switch (kind) {
    case ast::SceneItemKind::Robot: return model::BodyRole::Robot;
    case ast::SceneItemKind::Fixture: return model::BodyRole::Fixture;
    case ast::SceneItemKind::Object: return model::BodyRole::Object;
  }
  return model::BodyRole::Object;
}

struct ShapeRule {
  const char* name;
  Shape::Kind kind;
  std::size_t arity;
  const char* signature;  // for the hint of an unknown shape
};
constexpr ShapeRule kShapes[] = {
    {"box", Shape::Kind::Box, 3, "box(x, y, z)"},
    {"cylinder", Shape::Kind::Cylinder, 2, "cylinder(radius, height)"},
    {"sphere", Shape::Kind::Sphere, 1, "sphere(radius)"},
    {"region", Shape::Kind::Region, 2, "region(x, y)"},
    {"urdf", Shape::Kind::Urdf, 1, "urdf(\"path\")"},
    // An open-top bin: a box's outline with a floor and four walls of the fourth size.
    {"bin", Shape::Kind::Box, 4, "bin(x, y, z, wall)"},
};

// A bin's wall must leave an interior: thinner than half its narrower side and than its height.
bool checkBinWall(CheckContext& ctx, const ast::Expr& wall_arg, const Shape& shape) {
  const double limit = std::min({shape.size[0] / 2, shape.size[1] / 2, shape.size[2]});
  if (shape.wall < limit) return true;
  ctx.diags.report(DiagnosticKind::UnitMismatch, wall_arg.span(),
                   {"a wall thinner than " + model::formatQuantity(limit, ValueKind::Length) +
                        " (half the bin's narrower side, and less than its height)",
                    ctx.text(wall_arg.span())})
      .hint = "a bin(x, y, z, wall) is an open box: a floor and four walls `wall` thick inside "
              "its x by y by z outline";
  return false;
}

// A URDF path, resolved like an import: next to the file, then the import paths.
std::optional<std::string> resolveUrdf(CheckContext& ctx, const ast::StringExpr& path) {
  const std::string& from = ctx.sources.file(path.span.file).path();
  bool saw_directory = false;
  for (const std::string& candidate : searchPaths(path.value, from, ctx.options.import_paths)) {
    FileSystem::Status status = FileSystem::Status::Ok;
    std::string reason;
    if (ctx.fs.read(candidate, status, reason)) return ctx.fs.normalize(candidate);
    if (status == FileSystem::Status::IsDirectory) saw_directory = true;
    if (status == FileSystem::Status::Unreadable) {
      ctx.diags.report(DiagnosticKind::FileNotFound, path.span, {path.value, reason});
      return std::nullopt;
    }
  }
  if (saw_directory) {
    ctx.diags.report(DiagnosticKind::FileIsDirectory, path.span, {path.value});
  } else {
    ctx.diags.report(DiagnosticKind::FileNotFound, path.span,
                     {path.value, "not found next to this file or in the import paths"})
        .hint = "robot descriptions live in stdlib/robots, e.g. urdf(\"robots/panda.urdf\")";
  }
  return std::nullopt;
}

// False if the shape did not check.
bool checkShape(CheckContext& ctx, const ast::CallExpr& call, Shape& shape) {
  const ShapeRule* rule = nullptr;
  std::vector<std::string> names;
  std::string signatures;
  for (const ShapeRule& r : kShapes) {
    if (call.callee.text == r.name) rule = &r;
    names.push_back(r.name);
    signatures += std::string(signatures.empty() ? "" : &r == std::end(kShapes) - 1 ? " and " : ", ") +
                  r.signature;
  }
  if (!rule) {
    UnknownNames unknown(ctx.diags);
    unknown.add(DiagnosticKind::UnknownShape, call.callee, names, {}, "shapes are " + signatures);
    return false;
  }
  shape.kind = rule->kind;
  if (call.args.size() != rule->arity) {
    ctx.diags.report(DiagnosticKind::ArityMismatch, call.span,
                     {"shape", rule->name, std::to_string(rule->arity),
                      std::to_string(call.args.size())});
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (!call.args[i]) return false;
    const ast::Expr& arg = *call.args[i];
    if (rule->kind == Shape::Kind::Urdf) {
      const auto* path = std::get_if<ast::StringExpr>(&arg.node);
      if (!path) {
        ctx.diags.report(DiagnosticKind::UnitMismatch, arg.span(),
                         {"a path string", describeExpr(arg)});
        return false;
      }
      shape.urdf_as_written = path->value;
      auto resolved = resolveUrdf(ctx, *path);
      if (!resolved) return false;
      shape.urdf_path = *resolved;
      continue;
    }
    auto size = constantQuantity(ctx, arg, ValueKind::Length, BareNumbers::Warn);
    if (size && *size <= 0) {
      ctx.diags.report(DiagnosticKind::UnitMismatch, arg.span(),
                       {"a positive length", model::formatQuantity(*size, ValueKind::Length)});
      size.reset();
    }
    if (!size) ok = false;
    else if (i < 3) shape.size[i] = *size;
    else shape.wall = *size;  // bin(x, y, z, wall)
  }
  if (ok && shape.wall > 0) ok = checkBinWall(ctx, *call.args[3], shape);
  return ok;
}

void checkItem(CheckContext& ctx, const ast::SceneItem& item, model::SceneBody& body,
               UnknownNames& unknown) {
  body.name = ctx.intern(item.name.text);
  body.span = item.name.span;
  body.role = roleOf(item.kind);
  body.type = ctx.resolveObjectType(item.type, unknown);
  bool shape_ok = checkShape(ctx, item.shape, body.shape);
  if (item.position)
    if (auto p = constantPoint(ctx, *item.position, "a position")) body.pose.position = *p;
  std::optional<Span> mass = applySceneProperties(ctx, item.properties, body);

  if (item.kind == ast::SceneItemKind::Robot && shape_ok &&
      body.shape.kind != Shape::Kind::Urdf) {
    ctx.diags.report(DiagnosticKind::SceneItemIncomplete, item.shape.span,
                     {"robot", item.name.text, "a urdf(\"...\") shape"})
        .hint = "e.g. robot " + item.name.text + ": " + item.type.text +
                " = urdf(\"robots/panda.urdf\")";
  }
  if (item.kind == ast::SceneItemKind::Object) {
    if (!mass) {
      ctx.diags.report(DiagnosticKind::SceneItemIncomplete, item.name.span,
                       {"object", item.name.text, "a mass"})
          .hint = "objects are free bodies; add e.g. `mass 0.1kg` (or make it a fixture)";
    } else if (mass->valid() && body.mass <= 0) {
      ctx.diags.report(DiagnosticKind::SceneItemIncomplete, *mass,
                       {"object", item.name.text, "a positive mass"})
          .hint = "e.g. mass 0.1kg";
    }
  }
}

}  // namespace

void checkScenes(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.scenes) {
    UnknownNames unknown(ctx.diags);
    model::Scene& scene = ctx.domain.scenes[index];
    for (std::size_t i = 0; i < decl->items.size(); ++i) {
      const ast::SceneItem& item = decl->items[i];
      for (std::size_t j = 0; j < i; ++j)
        if (decl->items[j].name.text == item.name.text) {
          ctx.reportDuplicate(roleName(item.kind), item.name, decl->items[j].name.span);
          break;
        }
      model::SceneBody body;
      checkItem(ctx, item, body, unknown);
      ctx.constants.emplace(item.name.text, body.type);
      scene.bodies.push_back(std::move(body));
    }
  }
}

}  // namespace btgc::check
