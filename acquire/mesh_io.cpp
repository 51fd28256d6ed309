#include "acquire/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace btfx::acquire {
namespace {

// OpenMesh 9.0's PLY reader (Debian's libopenmesh) never returns on some headers it cannot finish (one
// without end_header, or with a NUL in a line, loops in _PLYReader_::can_u_read), so a .ply file's header
// is checked here before OpenMesh sees it: "ply", then only printable format (version 1.0), comment,
// obj_info, element and property lines of their exact form, then end_header; no element count larger than the bytes after the header (each element takes one
// byte at least), so that no count makes OpenMesh loop or allocate beyond the file. Empty if it passes.
std::string plyHeaderProblem(const std::filesystem::path& path) {
  constexpr size_t kMaxHeaderLines = 4096; // far above any header a tool writes
  static const std::vector<std::string> types = {"char",  "uchar",  "short", "ushort", "int",   "uint",
                                                 "float", "double", "int8",  "uint8",  "int16", "uint16",
                                                 "int32", "uint32", "float32", "float64"};
  auto isType = [&](const std::string& t) { return std::find(types.begin(), types.end(), t) != types.end(); };
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (!in || ec) return "cannot read the file";
  std::string line;
  bool format = false, element = false;
  std::vector<uint64_t> counts;
  for (size_t n = 0; n < kMaxHeaderLines && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // OpenMesh reads the header word by word: a NUL or other control byte inside it also makes it loop.
    if (!std::all_of(line.begin(), line.end(), [](unsigned char c) { return c == '\t' || (c >= 0x20 && c < 0x7f); }))
      return "header line with bytes that are not printable ASCII";
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (n == 0) {
      if (line != "ply") return "not a PLY header (first line not \"ply\")";
      continue;
    }
    if (w.empty()) return "empty header line";
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (w.size() != 1 || !format || counts.empty()) return "header ends before its format or elements";
      const std::streamoff at = in.tellg();
      for (uint64_t c : counts)
        if (at < 0 || c > fileSize - std::min(fileSize, uint64_t(at))) return "element count larger than the file";
      return {};
    }
    if (w[0] == "format") {
      if (format || w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return "bad format line";
      format = true;
    } else if (w[0] == "element") {
      const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
      if (!format || w.size() != 3 || w[2].size() > 10 || !std::all_of(w[2].begin(), w[2].end(), digit))
        return "bad element line";
      counts.push_back(std::stoull(w[2]));
      element = true;
    } else if (w[0] == "property") {
      const bool list = w.size() == 5 && w[1] == "list" && isType(w[2]) && isType(w[3]);
      if (!element || !(list || (w.size() == 3 && isType(w[1])))) return "bad property line";
    } else {
      return "unknown header line \"" + w[0] + "\"";
    }
  }
  return "no end_header";
}

// OpenMesh 9.0's OBJ reader asserts (aborts) on a face whose vertex index is beyond the vertices read so
// far, so an .obj file's face lines are checked here first: every vertex reference (the part before a
// '/') is an integer, 1..V or -V..-1 for the V vertices ("v" lines) above it. Empty if it passes.
std::string objFaceProblem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read the file";
  std::string line;
  long long vertices = 0;
  for (size_t n = 1; std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string kind;
    if (!(words >> kind)) continue;
    if (kind == "v") ++vertices;
    if (kind != "f") continue;
    for (std::string ref; words >> ref;) {
      const std::string index = ref.substr(0, ref.find('/'));
      const bool negative = !index.empty() && index[0] == '-';
      const std::string digits = negative ? index.substr(1) : index;
      if (digits.empty() || digits.size() > 10 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
        return "line " + std::to_string(n) + ": face vertex \"" + ref + "\" is not an index";
      const long long i = std::stoll(digits);
      if (i == 0 || i > vertices)
        return "line " + std::to_string(n) + ": face vertex " + index + " out of range (" + std::to_string(vertices) +
               " vertices above it)";
    }
  }
  return {};
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

} // namespace

Result<capture::Mesh> readMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return inputError(name, "", "no such mesh file");

  const std::string extension = lowerExtension(path);
  if (extension == ".ply")
    if (const std::string problem = plyHeaderProblem(path); !problem.empty()) return inputError(name, "PLY header", problem);
  if (extension == ".obj")
    if (const std::string problem = objFaceProblem(path); !problem.empty()) return inputError(name, "OBJ face", problem);

  using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
  OMesh om;
  OpenMesh::IO::Options options; // positions and faces only
  if (!OpenMesh::IO::read_mesh(om, name, options))
    return inputError(name, "", "not a mesh OpenMesh can read (PLY, OBJ, OFF, STL), or truncated");
  if (om.n_faces() == 0) return inputError(name, "face", "the mesh has no faces");

  capture::Mesh mesh;
  mesh.positions.reserve(om.n_vertices());
  for (const auto& v : om.vertices()) {
    const OMesh::Point& p = om.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return inputError(name, "vertex " + std::to_string(v.idx()), "not finite");
    mesh.positions.push_back({p[0], p[1], p[2]});
  }
  mesh.triangles.reserve(om.n_faces());
  for (const auto& f : om.faces()) {
    std::array<uint32_t, 3> t{};
    size_t i = 0;
    for (const auto& v : om.fv_range(f)) {
      if (i == 3) return inputError(name, "face " + std::to_string(f.idx()), "not a triangle");
      t[i++] = uint32_t(v.idx());
    }
    if (i != 3) return inputError(name, "face " + std::to_string(f.idx()), "not a triangle");
    mesh.triangles.push_back(t);
  }
  return mesh;
}

} // namespace btfx::acquire
