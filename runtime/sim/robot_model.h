// Robot models read from URDF files, checked before the simulation sees them.
//
// loadRobotModel reads a URDF through the compiler's FileSystem, registers its text in the
// SourceMap (so diagnostics point at `file.urdf:LINE:COL`), checks what urdfdom does not explain
// well (missing <limit>, unknown links, cycles, non-positive mass, unsupported joint types) and
// then builds the urdfdom model. Errors are E06x diagnostics; the result is then null.
//
// A RobotModel is immutable and shared: load each file once and build as many worlds from it as
// trials need.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"

namespace urdf {
class ModelInterface;
}

namespace btgc::sim {

struct RobotModel {
  std::string path;   // as given to the loader
  FileId file = kNoFile;
  std::shared_ptr<const urdf::ModelInterface> urdf;
  std::string root_link;  // the robot's base: the URDF root, or the link a planar joint moves
  // The planar joint (x, y, yaw) from a massless root frame to the base link of a mobile robot;
  // empty for a robot whose root is welded to the world (docs/decisions/012-mobile-base.md).
  std::string base_joint;
  std::string tcp_link;                     // "tcp" or "*_tcp"; empty for a robot without one
  std::vector<std::string> arm_joints;      // moving joints from the root to the TCP, in order
  std::vector<std::string> gripper_joints;  // prismatic joints off that chain (the fingers)
};

// Reads, checks and parses a URDF file. Returns null after reporting at least one error; a file
// that cannot be read is reported at `requested_at` (the scene body that names it).
std::shared_ptr<const RobotModel> loadRobotModel(const std::string& path, const FileSystem& fs,
                                                 SourceMap& sources, DiagnosticSink& diags,
                                                 Span requested_at = {});
// The same for a file whose text is already in `sources`.
std::shared_ptr<const RobotModel> parseRobotModel(FileId file, const SourceMap& sources,
                                                  DiagnosticSink& diags);

// The robot models of a scene, keyed by Shape::urdf_path.
using RobotModels = std::map<std::string, std::shared_ptr<const RobotModel>>;

// Loads every URDF a scene names (each file once). A body whose file fails to load is missing
// from the result; the reasons are in `diags`.
RobotModels loadSceneRobots(const model::Scene& scene, const FileSystem& fs, SourceMap& sources,
                            DiagnosticSink& diags);

}  // namespace btgc::sim
