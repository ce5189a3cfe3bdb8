// OFF / PLY (ascii) / OBJ writers and a reader of the same subset.

#include "polystance/geometry/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace polystance::geometry {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool Fail(std::string* error, int line, const std::string& why) {
  if (error) *error = "line " + std::to_string(line) + ": " + why;
  return false;
}

// Reads the next line that is neither empty nor a comment (# ...); counts lines.
bool NextLine(std::istream& in, std::string* line, int* number) {
  while (std::getline(in, *line)) {
    ++*number;
    auto first = line->find_first_not_of(" \t\r");
    if (first == std::string::npos || (*line)[first] == '#') continue;
    return true;
  }
  return false;
}

bool CheckFace(const std::vector<int>& face, std::size_t num_vertices, int line, std::string* error) {
  if (face.size() < 3) return Fail(error, line, "a face needs at least 3 vertices");
  for (int v : face) {
    if (v < 0 || static_cast<std::size_t>(v) >= num_vertices) {
      return Fail(error, line, "vertex index " + std::to_string(v) + " out of range");
    }
  }
  return true;
}

bool ReadOff(std::istream& in, Mesh* mesh, std::string* error) {
  std::string line;
  int number = 0;
  if (!NextLine(in, &line, &number) || line.rfind("OFF", 0) != 0) {
    return Fail(error, number, "expected the OFF header");
  }
  if (!NextLine(in, &line, &number)) return Fail(error, number, "missing counts");
  std::istringstream counts(line);
  long nv = -1, nf = -1, ne = 0;
  if (!(counts >> nv >> nf) || nv < 0 || nf < 0) return Fail(error, number, "bad counts");
  counts >> ne;
  for (long i = 0; i < nv; ++i) {
    if (!NextLine(in, &line, &number)) return Fail(error, number, "missing vertex");
    std::istringstream s(line);
    Vec3d v;
    if (!(s >> v.x >> v.y >> v.z)) return Fail(error, number, "bad vertex");
    mesh->vertices.push_back(v);
  }
  for (long i = 0; i < nf; ++i) {
    if (!NextLine(in, &line, &number)) return Fail(error, number, "missing face");
    std::istringstream s(line);
    long k = 0;
    if (!(s >> k) || k < 0) return Fail(error, number, "bad face size");
    std::vector<int> face(k);
    for (auto& v : face) {
      if (!(s >> v)) return Fail(error, number, "bad face index");
    }
    if (!CheckFace(face, mesh->vertices.size(), number, error)) return false;
    mesh->faces.push_back(std::move(face));
  }
  return true;
}

bool ReadPly(std::istream& in, Mesh* mesh, std::string* error) {
  std::string line;
  int number = 0;
  if (!NextLine(in, &line, &number) || line.rfind("ply", 0) != 0) {
    return Fail(error, number, "expected the ply header");
  }
  long nv = -1, nf = -1;
  bool ascii = false;
  while (NextLine(in, &line, &number)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") {
      std::string kind;
      s >> kind;
      ascii = kind == "ascii";
    } else if (word == "element") {
      std::string what;
      long n = -1;
      s >> what >> n;
      if (what == "vertex") nv = n;
      if (what == "face") nf = n;
    } else if (word == "end_header") {
      break;
    }
  }
  if (!ascii) return Fail(error, number, "only ascii PLY is supported");
  if (nv < 0 || nf < 0) return Fail(error, number, "missing vertex or face element");
  for (long i = 0; i < nv; ++i) {
    if (!NextLine(in, &line, &number)) return Fail(error, number, "missing vertex");
    std::istringstream s(line);
    Vec3d v;
    if (!(s >> v.x >> v.y >> v.z)) return Fail(error, number, "bad vertex");
    mesh->vertices.push_back(v);
  }
  for (long i = 0; i < nf; ++i) {
    if (!NextLine(in, &line, &number)) return Fail(error, number, "missing face");
    std::istringstream s(line);
    long k = 0;
    if (!(s >> k) || k < 0) return Fail(error, number, "bad face size");
    std::vector<int> face(k);
    for (auto& v : face) {
      if (!(s >> v)) return Fail(error, number, "bad face index");
    }
    if (!CheckFace(face, mesh->vertices.size(), number, error)) return false;
    mesh->faces.push_back(std::move(face));
  }
  return true;
}

bool ReadObj(std::istream& in, Mesh* mesh, std::string* error) {
  std::string line;
  int number = 0;
  std::vector<std::pair<std::vector<int>, int>> faces;  // 1-based, checked once all v are read
  while (NextLine(in, &line, &number)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "v") {
      Vec3d v;
      if (!(s >> v.x >> v.y >> v.z)) return Fail(error, number, "bad vertex");
      mesh->vertices.push_back(v);
    } else if (word == "f") {
      std::vector<int> face;
      std::string token;
      while (s >> token) {
        try {
          face.push_back(std::stoi(token.substr(0, token.find('/'))));
        } catch (const std::exception&) {
          return Fail(error, number, "bad face index '" + token + "'");
        }
      }
      faces.emplace_back(std::move(face), number);
    }
  }
  for (auto& [face, at] : faces) {
    for (int& v : face) v = v > 0 ? v - 1 : static_cast<int>(mesh->vertices.size()) + v;
    if (!CheckFace(face, mesh->vertices.size(), at, error)) return false;
    mesh->faces.push_back(std::move(face));
  }
  return true;
}

}  // namespace

std::optional<MeshFormat> MeshFormatFromPath(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return std::nullopt;
  const std::string ext = Lower(path.substr(dot + 1));
  if (ext == "off") return MeshFormat::kOff;
  if (ext == "ply") return MeshFormat::kPly;
  if (ext == "obj") return MeshFormat::kObj;
  return std::nullopt;
}

void WriteMesh(std::ostream& out, const Polytope3d& p, MeshFormat format) {
  const auto old_precision = out.precision(std::numeric_limits<double>::max_digits10);
  switch (format) {
    case MeshFormat::kOff:
      out << "OFF\n" << p.vertices.size() << ' ' << p.faces.size() << " 0\n";
      for (const auto& v : p.vertices) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
      for (const auto& f : p.faces) {
        out << f.size();
        for (int v : f) out << ' ' << v;
        out << '\n';
      }
      break;
    case MeshFormat::kPly:
      out << "ply\nformat ascii 1.0\ncomment polystance polytope\n"
          << "element vertex " << p.vertices.size() << "\n"
          << "property double x\nproperty double y\nproperty double z\n"
          << "element face " << p.faces.size() << "\n"
          << "property list uchar int vertex_indices\nend_header\n";
      for (const auto& v : p.vertices) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
      for (const auto& f : p.faces) {
        out << f.size();
        for (int v : f) out << ' ' << v;
        out << '\n';
      }
      break;
    case MeshFormat::kObj:
      out << "# polystance polytope\n";
      for (const auto& v : p.vertices) out << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
      for (const auto& f : p.faces) {
        out << 'f';
        for (int v : f) out << ' ' << v + 1;
        out << '\n';
      }
      break;
  }
  out.precision(old_precision);
}

bool WriteMeshFile(const std::string& path, const Polytope3d& polytope, std::string* error) {
  const auto format = MeshFormatFromPath(path);
  if (!format) throw std::invalid_argument("path: unknown mesh extension (use .off, .ply or .obj)");
  std::ofstream out(path);
  if (!out) {
    if (error) *error = "cannot open " + path + " for writing";
    return false;
  }
  WriteMesh(out, polytope, *format);
  out.close();
  if (!out) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool ReadMesh(std::istream& in, MeshFormat format, Mesh* mesh, std::string* error) {
  *mesh = Mesh();
  switch (format) {
    case MeshFormat::kOff: return ReadOff(in, mesh, error);
    case MeshFormat::kPly: return ReadPly(in, mesh, error);
    case MeshFormat::kObj: return ReadObj(in, mesh, error);
  }
  return false;
}

bool ReadMeshFile(const std::string& path, Mesh* mesh, std::string* error) {
  const auto format = MeshFormatFromPath(path);
  if (!format) throw std::invalid_argument("path: unknown mesh extension (use .off, .ply or .obj)");
  std::ifstream in(path);
  if (!in) {
    if (error) *error = "cannot open " + path;
    return false;
  }
  return ReadMesh(in, *format, mesh, error);
}

}  // namespace polystance::geometry
