#include "acquire/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <cstring>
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
struct PlyProperty {
  bool list = false;
  std::string countType, type, name;
};
struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};
struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  uint64_t bodyStart = 0;
};

std::string plyHeaderProblem(const std::filesystem::path& path, PlyHeader& header) {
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
      header.bodyStart = uint64_t(at);
      return {};
    }
    if (w[0] == "format") {
      if (format || w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return "bad format line";
      format = true;
      header.format = w[1];
    } else if (w[0] == "element") {
      const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
      if (!format || w.size() != 3 || w[2].size() > 10 || !std::all_of(w[2].begin(), w[2].end(), digit))
        return "bad element line";
      counts.push_back(std::stoull(w[2]));
      header.elements.push_back({w[1], counts.back(), {}});
      element = true;
    } else if (w[0] == "property") {
      const bool list = w.size() == 5 && w[1] == "list" && isType(w[2]) && isType(w[3]);
      if (!element || !(list || (w.size() == 3 && isType(w[1])))) return "bad property line";
      header.elements.back().properties.push_back(list ? PlyProperty{true, w[2], w[3], w[4]} : PlyProperty{false, "", w[1], w[2]});
    } else {
      return "unknown header line \"" + w[0] + "\"";
    }
  }
  return "no end_header";
}

// OpenMesh 9.0's PLY readers loop without end on a list whose count is negative (ASCII "-3 0 2 1"), so
// the body is walked here too, element by element as the header declares them: ASCII, one element per
// line, each scalar one number and each list a count in 0..(numbers left on the line) followed by that
// many numbers, nothing more; binary, every list count in 0..(bytes left) and the body no shorter than
// the elements. Face lists (element "face") index only the vertices declared. Empty if it passes.
std::string plyBodyProblem(const std::filesystem::path& path, const PlyHeader& header) {
  const auto size = [](const std::string& t) -> size_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "double" || t == "float64") return 8;
    return 4;
  };
  uint64_t vertices = 0;
  for (const PlyElement& e : header.elements)
    if (e.name == "vertex") vertices = e.count;
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read the file";
  in.seekg(std::streamoff(header.bodyStart));
  const auto isIndex = [&](double v) { return v >= 0 && v < double(vertices) && v == std::floor(v); };
  if (header.format == "ascii") {
    std::string line;
    for (const PlyElement& e : header.elements)
      for (uint64_t i = 0; i < e.count; ++i) {
        const std::string at = e.name + " " + std::to_string(i) + ": ";
        do {
          if (!std::getline(in, line)) return at + "the file ends before the elements its header declares";
        } while (line.find_first_not_of(" \t\r") == std::string::npos);
        std::istringstream words(line);
        std::vector<double> v;
        for (std::string word; words >> word;) {
          char* end = nullptr;
          const double x = std::strtod(word.c_str(), &end);
          if (end != word.c_str() + word.size()) return at + "\"" + word + "\" is not a number";
          v.push_back(x);
        }
        size_t k = 0;
        for (const PlyProperty& p : e.properties) {
          if (k >= v.size()) return at + "fewer numbers than its properties";
          if (!p.list) { ++k; continue; }
          const double count = v[k++];
          if (!(count >= 0 && count == std::floor(count) && count <= double(v.size() - k)))
            return at + "list count out of range (0.." + std::to_string(v.size() - k) + ", the numbers after it)";
          if (e.name == "face")
            for (size_t j = k; j < k + size_t(count); ++j)
              if (!isIndex(v[j])) return at + "vertex index out of range (" + std::to_string(vertices) + " vertices)";
          k += size_t(count);
        }
        if (k != v.size()) return at + "more numbers than its properties";
      }
    return {};
  }
  const bool little = header.format == "binary_little_endian";
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  // The value of type t at `at` as a double (endianness of the file), or NaN past the end.
  const auto value = [&](const std::string& t) -> double {
    const size_t n = size(t);
    if (at + n > body.size()) return std::nan("");
    unsigned char b[8];
    for (size_t i = 0; i < n; ++i) b[i] = uint8_t(body[at + (little ? i : n - 1 - i)]);
    at += n;
    uint64_t u = 0;
    for (size_t i = 0; i < n; ++i) u |= uint64_t(b[i]) << (8 * i);
    const bool isSigned = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
    if (t == "float" || t == "float32") { float f; const uint32_t u32 = uint32_t(u); std::memcpy(&f, &u32, 4); return f; }
    if (t == "double" || t == "float64") { double d; std::memcpy(&d, &u, 8); return d; }
    if (isSigned) return double(int64_t(u << (64 - 8 * n)) >> (64 - 8 * n));
    return double(u);
  };
  for (const PlyElement& e : header.elements)
    for (uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) {
        const std::string where = e.name + " " + std::to_string(i) + ": ";
        if (!p.list) {
          if (at + size(p.type) > body.size()) return where + "the file ends before the elements its header declares";
          at += size(p.type);
          continue;
        }
        const double count = value(p.countType);
        if (std::isnan(count)) return where + "the file ends before the elements its header declares";
        if (count < 0 || count * double(size(p.type)) > double(body.size() - at))
          return where + "list count out of range (0.." + std::to_string((body.size() - at) / size(p.type)) + ", the bytes left)";
        for (size_t j = 0; j < size_t(count); ++j) {
          const double x = value(p.type);
          if (e.name == "face" && !isIndex(x)) return where + "vertex index out of range (" + std::to_string(vertices) + " vertices)";
        }
      }
  return {};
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

// OpenMesh 9.0's OFF reader grows a vertex-handle vector toward a face line's vertex count, however
// large, and never returns on a huge one; so an .off file is checked here first against a strict form of
// the ASCII format: a line "OFF" (the counts may follow on it), the counts "V F E" (V and F no larger than
// the file's bytes), V vertex lines of exactly three numbers, then F face lines "n i1 .. in" with
// 3 <= n <= V and every index in 0..V-1 (numbers after the indices, a colour, are allowed). Blank lines
// are skipped; comments are refused (OpenMesh reads them as numbers). Binary OFF and the COFF/NOFF/4OFF variants are refused. Empty if it passes.
std::string offProblem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (!in || ec) return "cannot read the file";
  const auto isNumber = [](const std::string& w) {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    return !w.empty() && end == w.c_str() + w.size() && std::isfinite(v);
  };
  const auto isCount = [](const std::string& w) {
    return !w.empty() && w.size() <= 10 && std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  enum class Part { header, counts, vertices, faces, done } part = Part::header;
  uint64_t vertices = 0, faces = 0, seen = 0;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    const std::string at = "line " + std::to_string(n) + ": ";
    if (line.find('#') != std::string::npos) return at + "a comment ('#'), which OpenMesh's OFF reader does not skip";
    if (!std::all_of(line.begin(), line.end(), [](unsigned char c) { return c == '\t' || c == '\r' || (c >= 0x20 && c < 0x7f); }))
      return at + "bytes that are not printable ASCII (only ASCII OFF is read)";
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    size_t first = 0;
    if (part == Part::header) {
      if (w[0] != "OFF") return at + "not an OFF header (the first line must be \"OFF\"; binary and COFF/NOFF variants are not read)";
      part = Part::counts;
      if (w.size() == 1) continue;
      first = 1;
    }
    if (part == Part::counts) {
      if (w.size() - first != 3 || !isCount(w[first]) || !isCount(w[first + 1]) || !isCount(w[first + 2]))
        return at + "the counts line must be three integers \"vertices faces edges\"";
      vertices = std::stoull(w[first]);
      faces = std::stoull(w[first + 1]);
      if (vertices > fileSize || faces > fileSize) return at + "a count larger than the file";
      part = vertices > 0 ? Part::vertices : (faces > 0 ? Part::faces : Part::done);
      continue;
    }
    if (part == Part::vertices) {
      if (w.size() != 3 || !isNumber(w[0]) || !isNumber(w[1]) || !isNumber(w[2]))
        return at + "a vertex line must be three finite numbers";
      if (++seen == vertices) { seen = 0; part = faces > 0 ? Part::faces : Part::done; }
      continue;
    }
    if (part == Part::faces) {
      if (!isCount(w[0])) return at + "a face line must start with its vertex count";
      const uint64_t count = std::stoull(w[0]);
      if (count < 3 || count > vertices || count >= w.size())
        return at + "face vertex count " + w[0] + " out of range (3.." + std::to_string(vertices) + ", and the indices on the line)";
      for (size_t i = 1; i <= count; ++i)
        if (!isCount(w[i]) || std::stoull(w[i]) >= vertices)
          return at + "face vertex \"" + w[i] + "\" is not an index in 0.." + std::to_string(vertices - 1);
      for (size_t i = count + 1; i < w.size(); ++i)
        if (!isNumber(w[i])) return at + "\"" + w[i] + "\" after the face's indices is not a number";
      if (++seen == faces) part = Part::done;
      continue;
    }
    return at + "more lines than the counts announce";
  }
  if (part != Part::done) return "the file ends before the vertices and faces its counts announce";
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
  if (extension == ".ply") {
    PlyHeader header;
    if (const std::string problem = plyHeaderProblem(path, header); !problem.empty()) return inputError(name, "PLY header", problem);
    if (const std::string problem = plyBodyProblem(path, header); !problem.empty()) return inputError(name, "PLY", problem);
  }
  if (extension == ".obj")
    if (const std::string problem = objFaceProblem(path); !problem.empty()) return inputError(name, "OBJ face", problem);
  if (extension == ".off")
    if (const std::string problem = offProblem(path); !problem.empty()) return inputError(name, "OFF", problem);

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
