#pragma once
/// \file Polygon-mesh files for polytopes (spec GEO-017): OFF, PLY (ascii) and OBJ, written with
/// 17 significant digits (doubles round-trip), faces counter-clockwise from outside; and a reader
/// of the same subset, used to check files and to load meshes back.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "polystance/geometry/polytope_3.h"

namespace polystance::geometry {

enum class MeshFormat { kOff, kPly, kObj };

/// From the file extension (.off, .ply, .obj; case-insensitive), or nullopt.
std::optional<MeshFormat> MeshFormatFromPath(const std::string& path);

void WriteMesh(std::ostream& out, const Polytope3d& polytope, MeshFormat format);

/// Writes by extension. Throws std::invalid_argument naming `path` for an unknown extension;
/// returns false with *error set when the file cannot be written.
bool WriteMeshFile(const std::string& path, const Polytope3d& polytope, std::string* error);

struct Mesh {
  std::vector<Vec3d> vertices;
  std::vector<std::vector<int>> faces;  ///< 0-based
};

/// Parses the subset written above (OFF without colours; PLY ascii with vertex x y z and a face
/// list; OBJ v/f lines, `f i/j/k` tolerated). False with *error (line and reason) on bad input,
/// including out-of-range indices.
bool ReadMesh(std::istream& in, MeshFormat format, Mesh* mesh, std::string* error);
bool ReadMeshFile(const std::string& path, Mesh* mesh, std::string* error);

}  // namespace polystance::geometry
