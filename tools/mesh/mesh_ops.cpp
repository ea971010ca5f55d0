// The mesh work: half-edge checks, cleanup, decimation, normals and file I/O. What needs OpenMesh is
// in the OpenMesh module (openmesh_module.h), opened on first use.
#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string_view>

#include <stdexcept>

#include <glm/geometric.hpp>

#include "openmesh_module.h"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/on_demand.hpp"
#include "ringside/mesh/mesh.hpp"
#include "ringside/infra/format.hpp"

namespace ringside::pipeline {

namespace {

struct OpenMeshModule {
  RsOpenMeshCheck check = nullptr;
  RsOpenMeshDecimate decimate = nullptr;
  RsOpenMeshNormals normals = nullptr;
  RsOpenMeshRead read = nullptr;
  std::string error;
};

// Beside the executable, where the build puts it; opened once per process.
const OpenMeshModule& openmesh() {
  static const OpenMeshModule module = [] {
    OpenMeshModule m;
    OnDemandLibrary lib = open_on_demand(beside_executable("libringside_openmesh.so"),
                                         "which does the mesh work with OpenMesh (build target ringside_openmesh)");
    RsOpenMeshAbi abi = nullptr;
    lib.resolve("ringside_openmesh_abi", abi);
    lib.resolve("ringside_openmesh_check", m.check);
    lib.resolve("ringside_openmesh_decimate", m.decimate);
    lib.resolve("ringside_openmesh_normals", m.normals);
    lib.resolve("ringside_openmesh_read", m.read);
    m.error = lib.error;
    if (m.error.empty() && abi() != RINGSIDE_OPENMESH_ABI) m.error = "libringside_openmesh.so is of another build";
    return m;
  }();
  return module;
}

// The module, or an exception: a missing module is a broken installation, not bad input.
const OpenMeshModule& openmesh_or_throw() {
  const OpenMeshModule& m = openmesh();
  if (!m.error.empty()) throw std::runtime_error(m.error);
  return m;
}

RsMeshIn view(const TriangleMesh& m, bool with_labels) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double) && sizeof(m.triangles[0]) == 3 * sizeof(std::uint32_t));
  return RsMeshIn{reinterpret_cast<const double*>(m.vertices.data()), m.vertices.size(),
                  reinterpret_cast<const std::uint32_t*>(m.triangles.data()), m.triangles.size(),
                  with_labels ? m.face_labels.data() : nullptr};
}

// Collects a mesh the module hands over.
struct MeshBuilder {
  TriangleMesh mesh;
  bool labelled = false;
  RsMeshOut out() {
    return RsMeshOut{this,
                     [](void* c, double x, double y, double z) { static_cast<MeshBuilder*>(c)->mesh.vertices.emplace_back(x, y, z); },
                     [](void* c, std::uint32_t a, std::uint32_t b, std::uint32_t d, int label) {
                       auto* self = static_cast<MeshBuilder*>(c);
                       self->mesh.triangles.push_back({a, b, d});
                       if (self->labelled) self->mesh.face_labels.push_back(label);
                     }};
  }
};

[[noreturn]] void module_failed(const char* what, const char* error) {
  throw std::runtime_error(std::string(what) + ": " + error);
}

bool degenerate(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const glm::dvec3 n = glm::cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
  return 0.5 * glm::length(n) < 1e-12;
}

// Face labels of connected pieces (through shared vertices), numbered in face order.
std::vector<int> face_components(const TriangleMesh& m, size_t* count) {
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : m.triangles) {
    int a = find(t[0]);
    for (int k = 1; k < 3; ++k) {
      int b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b), a = std::min(a, b);
    }
  }
  std::map<int, int> label;
  std::vector<int> out(m.triangles.size());
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    const int r = find(m.triangles[i][0]);
    auto it = label.try_emplace(r, static_cast<int>(label.size())).first;
    out[i] = it->second;
  }
  if (count) *count = label.size();
  return out;
}

}  // namespace

MeshCheck check_mesh(const TriangleMesh& m) {
  MeshCheck c;
  c.vertices = m.vertices.size();
  c.faces = m.triangles.size();
  for (const auto& t : m.triangles)
    if (t[0] >= m.vertices.size() || t[1] >= m.vertices.size() || t[2] >= m.vertices.size() || degenerate(m, t))
      ++c.degenerate_faces;
  RsMeshCounts counts{};
  char error[256] = "";
  const RsMeshIn in = view(m, false);
  if (openmesh_or_throw().check(&in, &counts, error, sizeof error)) module_failed("check_mesh", error);
  c.rejected_faces = counts.rejected_faces;
  c.boundary_edges = counts.boundary_edges;
  c.unreferenced_vertices = counts.unreferenced_vertices;
  c.nonmanifold_vertices = counts.nonmanifold_vertices;
  bool indices_ok = true;
  for (const auto& t : m.triangles) indices_ok = indices_ok && t[0] < m.vertices.size() && t[1] < m.vertices.size() && t[2] < m.vertices.size();
  if (indices_ok) face_components(m, &c.components);
  return c;
}

TriangleMesh weld_vertices(const TriangleMesh& m, double tol) {
  // Quantize to a grid of cell `tol` and merge vertices that land in the same or a touching cell.
  std::map<std::array<long long, 3>, std::uint32_t> cells;
  std::vector<std::uint32_t> remap(m.vertices.size());
  TriangleMesh out;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& p = m.vertices[i];
    const std::array<long long, 3> key{std::llround(p.x / tol), std::llround(p.y / tol), std::llround(p.z / tol)};
    std::uint32_t found = UINT32_MAX;
    for (int dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
      for (int dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
        for (int dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
          auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it != cells.end() && glm::distance(out.vertices[it->second], p) <= tol) found = it->second;
        }
    if (found == UINT32_MAX) {
      found = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back(p);
      cells.emplace(key, found);
    }
    remap[i] = found;
  }
  for (const auto& t : m.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  out.face_labels = m.face_labels;
  return out;
}

TriangleMesh remove_small_components(const TriangleMesh& m, size_t min_faces) {
  size_t n = 0;
  const auto label = face_components(m, &n);
  std::vector<size_t> size(n, 0);
  for (int l : label) ++size[l];
  TriangleMesh out;
  std::vector<std::uint32_t> remap(m.vertices.size(), UINT32_MAX);
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    if (size[label[i]] < min_faces) continue;
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      auto& r = remap[m.triangles[i][k]];
      if (r == UINT32_MAX) {
        r = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(m.vertices[m.triangles[i][k]]);
      }
      t[k] = r;
    }
    out.triangles.push_back(t);
    if (m.face_labels.size() == m.triangles.size()) out.face_labels.push_back(m.face_labels[i]);
  }
  return out;
}

TriangleMesh decimate(const TriangleMesh& input, size_t target_faces) {
  if (input.triangles.size() <= target_faces) return input;
  const bool labelled = input.face_labels.size() == input.triangles.size();
  MeshBuilder built;
  built.labelled = labelled;
  const RsMeshOut out = built.out();
  const RsMeshIn in = view(input, labelled);
  char error[256] = "";
  if (openmesh_or_throw().decimate(&in, target_faces, &out, error, sizeof error)) module_failed("decimate", error);
  return std::move(built.mesh);
}

std::vector<glm::dvec3> vertex_normals(const TriangleMesh& m) {
  std::vector<glm::dvec3> n(m.vertices.size(), glm::dvec3(0, 1, 0));
  const RsMeshIn in = view(m, false);
  char error[256] = "";
  if (openmesh_or_throw().normals(&in, reinterpret_cast<double*>(n.data()), error, sizeof error))
    module_failed("vertex_normals", error);
  return n;
}

namespace {

// OpenMesh sizes its arrays from a PLY or OFF header's counts before reading a vertex, so a 100-byte
// file declaring 2*10^9 vertices asks for tens of gigabytes. The counts are checked against the
// bytes that are there first: every vertex or face takes at least 2 bytes of text or 4 of binary.
// Lines of a text file from a byte offset, with their 1-based numbers; blank lines and '#' comments
// are skipped.
struct LineCursor {
  std::string_view text;
  size_t at = 0;
  int line = 0;
  bool next(std::string_view& out) {
    while (at < text.size()) {
      const size_t nl = std::min(text.find('\n', at), text.size());
      std::string_view l = text.substr(at, nl - at);
      at = nl + 1;
      ++line;
      while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
      if (l.empty() || l.front() == '#' || l == "\r") continue;
      out = l;
      return true;
    }
    return false;
  }
};

// OpenMesh's ASCII OFF and PLY readers take a face line's first number as its vertex count and
// loop or allocate on it unchecked (a count of -9344273 hangs them). Every face line is checked
// first: a count from 3 to 255, and that many indices on the line, each a whole number below the
// vertex count (a negative or garbled index sends them past their arrays).
// OpenMesh reads these files as a stream of numbers, not lines, so a line with one number too many
// or too few shifts every number after it (a vertex coordinate read as a face's vertex count): each
// skipped line must hold exactly `tokens_per_line` numbers (0: not checked).
Status check_ascii_faces(LineCursor& c, double skip, double faces, double vertices, const std::string& path,
                         int tokens_per_line = 0) {
  std::string_view l;
  for (double i = 0; i < skip; ++i) {
    if (!c.next(l)) return Error::input(path, c.line, 0, "the file ends before its last vertex: truncated?");
    if (tokens_per_line > 0) {
      std::istringstream w{std::string(l)};
      int n = 0;
      for (std::string t; w >> t; ++n) {
        char* end = nullptr;
        (void)std::strtod(t.c_str(), &end);
        if (*end != '\0') return Error::input(path, c.line, 0, "'" + printable(t.substr(0, 20)) + "' is not a number");
      }
      if (n != tokens_per_line)
        return Error::input(path, c.line, 0, "expected " + std::to_string(tokens_per_line) + " numbers on the line, found " + std::to_string(n));
    }
  }
  for (double f = 0; f < faces; ++f) {
    if (!c.next(l)) return Error::input(path, c.line, 0, "the file ends before its last face: truncated?");
    std::istringstream w{std::string(l)};
    long k = 0;
    if (!(w >> k) || k < 3 || k > 255)
      return Error::input(path, c.line, 0, "a face's vertex count must be from 3 to 255, found '" + printable(std::string(l.substr(0, 20))) + "'");
    for (long v = 0; v < k; ++v) {
      std::string token;
      if (!(w >> token)) return Error::input(path, c.line, 0, "the face lists fewer than its " + std::to_string(k) + " vertices");
      char* end = nullptr;
      const double index = std::strtod(token.c_str(), &end);
      if (*end != '\0' || token.find_first_not_of("0123456789") != std::string::npos || !(index < vertices))
        return Error::input(path, c.line, 0, "vertex index '" + printable(token.substr(0, 20)) + "' is not a whole number below the " +
                                                 format_number(vertices, "%.0f") + " vertices");
    }
    int extra = 0;  // an optional colour (3 or 4 numbers)
    for (std::string t; w >> t; ++extra) {
      char* end = nullptr;
      (void)std::strtod(t.c_str(), &end);
      if (*end != '\0') return Error::input(path, c.line, 0, "'" + printable(t.substr(0, 20)) + "' after the face's vertices is not a number");
    }
    if (extra != 0 && extra != 3 && extra != 4)
      return Error::input(path, c.line, 0, "a face line holds its vertices and at most a colour (3 or 4 numbers), found " +
                                               std::to_string(extra) + " more numbers");
  }
  return {};
}

// A count the header declares that the file's size cannot hold (each item takes 2 bytes at least).
Status too_many(std::string_view bytes, const std::string& path, double count, const char* what, int line) {
  if (count <= static_cast<double>(bytes.size()) / 2) return {};
  return Error::input(path, line, 0, "the header declares " + format_number(count, "%.0f") + " " + what + ", but the file is " +
                                         std::to_string(bytes.size()) + " bytes: truncated or not a mesh?");
}

// A PLY header's element: its count, and whether its first (or any) property is a list.
struct PlyElement {
  std::string name;
  double count;
  bool list_first = false, has_list = false;
  int properties = 0;
};

// The body of an ASCII PLY after its header (`header_lines` long): the face and plain elements'
// lines checked as OpenMesh will read them.
Status check_ply_ascii_body(std::string_view bytes, const std::string& path, int header_lines, const std::vector<PlyElement>& elements) {
  const size_t body = bytes.find("end_header");
  LineCursor c{bytes, bytes.find('\n', body) + 1, header_lines};
  double vertices = 0;
  for (const auto& e : elements)
    if (e.name == "vertex") vertices = e.count;
  for (const auto& e : elements) {
    if (e.name == "face" && e.list_first && e.properties == 1) {
      if (auto st = check_ascii_faces(c, 0, e.count, vertices, path); !st) return st;
    } else if (!e.has_list) {  // one number per property on every line
      if (auto st = check_ascii_faces(c, e.count, 0, vertices, path, e.properties); !st) return st;
    } else {
      break;  // an element with lists other than a face's: OpenMesh's own reading from here
    }
  }
  return {};
}

Status check_ply_header(std::string_view bytes, const std::string& path) {
  std::istringstream in{std::string(bytes.substr(0, std::min<size_t>(bytes.size(), 1 << 16)))};
  std::string line;
  int n = 0;
  // OpenMesh's PLY header reader loops forever when the file ends inside the header, so the
  // header is read here first: known keywords only, a known format, closed by end_header.
  // (It also crashes on a property before any element, and on malformed lines: all refused here.)
  static const std::set<std::string> types = {"char",  "uchar", "short", "ushort",  "int",     "uint",
                                              "float", "double", "int8", "uint8",   "int16",   "uint16",
                                              "int32", "uint32", "float32", "float64"};
  bool closed = false, in_element = false, ascii = false;
  std::vector<PlyElement> elements;
  while (std::getline(in, line) && ++n < 1000) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream w(line);
    std::vector<std::string> tok;
    for (std::string t; w >> t;) tok.push_back(t);
    const std::string kw = tok.empty() ? std::string() : tok[0];
    auto bad_line = [&](const std::string& why) {
      return Error::input(path, n, 0, "PLY header line '" + printable(line.substr(0, 60)) + "': " + why);
    };
    for (char ch : line)
      if (static_cast<unsigned char>(ch) >= 0x7f || (static_cast<unsigned char>(ch) < 0x20 && ch != '\t'))
        return bad_line("a PLY header is ASCII text");
    if (kw == "end_header" && tok.size() == 1) {
      closed = true;
      break;
    }
    if (n == 1) {
      if (kw != "ply" || tok.size() != 1) return bad_line("a PLY file starts with the line 'ply'");
      continue;
    }
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      if (tok.size() != 3 || tok[2] != "1.0" ||
          (tok[1] != "ascii" && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian"))
        return bad_line("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      ascii = tok[1] == "ascii";
      continue;
    }
    if (kw == "element") {
      char* end = nullptr;
      const double count = tok.size() == 3 ? std::strtod(tok[2].c_str(), &end) : -1;
      if (tok.size() != 3 || *end != '\0' || tok[2].find_first_not_of("0123456789") != std::string::npos ||
          !(count >= 0))
        return bad_line("expected 'element NAME COUNT' (a whole number)");
      if (auto st = too_many(bytes, path, count, (tok[1] + " elements").c_str(), n); !st) return st;
      in_element = true;
      elements.push_back({tok[1], count});
      continue;
    }
    if (kw == "property") {
      if (!in_element) return bad_line("a property before any element");
      const bool list = tok.size() == 5 && tok[1] == "list" && types.count(tok[2]) && types.count(tok[3]);
      if (!list && !(tok.size() == 3 && types.count(tok[1])))
        return bad_line("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      if (elements.back().properties++ == 0) elements.back().list_first = list;
      elements.back().has_list |= list;
      continue;
    }
    return bad_line("not one of ply, format, comment, element, property, end_header");
  }
  if (!closed) return Error::input(path, n, 0, "the PLY header is not closed by end_header (truncated file?)");
  if (ascii) return check_ply_ascii_body(bytes, path, n, elements);
  return {};
}

Status check_obj_faces(std::string_view bytes, const std::string& path) {
  // OpenMesh's OBJ reader asserts (aborts) on a face none of whose vertices exist: every face's
  // references are checked against the vertices listed before it (OBJ indices are 1-based, negative
  // ones count back from the last vertex). OpenMesh takes the keyword with `>>`, so any white space
  // ends it ("f\f a" is a face: found by libFuzzer) and leads it: a line is a face when its first
  // word is "f", however it is indented. Vertices are counted only where OpenMesh surely adds one
  // (unindented "v" and three numbers as `>>` reads them), so the count is never too high.
  LineCursor c{bytes};
  std::string_view l;
  long vertices = 0;
  while (c.next(l)) {
    std::istringstream w{std::string(l)};
    std::string keyword;
    if (!(w >> keyword)) continue;
    if (keyword == "v") {
      float x, y, z;
      if (l[0] == 'v' && (w >> x >> y >> z)) ++vertices;
      continue;
    }
    if (keyword != "f") continue;
    int refs = 0;
    for (std::string token; w >> token; ++refs) {
      const std::string head = token.substr(0, token.find('/'));
      char* end = nullptr;
      const long i = std::strtol(head.c_str(), &end, 10);
      if (head.empty() || *end != '\0' || i == 0 || i > vertices || i < -vertices)
        return Error::input(path, c.line, 0, "face vertex '" + printable(token.substr(0, 20)) + "' does not name one of the " +
                                                 std::to_string(vertices) + " vertices listed before it");
    }
    if (refs < 3) return Error::input(path, c.line, 0, "a face needs at least 3 vertices");
  }
  return {};
}

Status check_off(std::string_view bytes, const std::string& path) {
  // OpenMesh's ASCII OFF reader does not skip '#' comments (indented or not) and reads raw bytes
  // as numbers: after its first line an OFF file must be plain numbers and white space (found by
  // libFuzzer: an indented comment, or a letter in a number, sized arrays from garbage).
  {
    int line = 1;
    const size_t first_nl = std::min(bytes.find('\n'), bytes.size());
    for (size_t i = 0; i < bytes.size(); ++i) {
      const char ch = bytes[i];
      if (ch == '\n') {
        ++line;
        continue;
      }
      if (i < first_nl) continue;  // the 'OFF' line, checked below
      if (ch == '#') return Error::input(path, line, 0, "comment lines are not read by the OFF importer; remove them");
      if (!std::isdigit(static_cast<unsigned char>(ch)) && std::string_view("+-.eE \t\r").find(ch) == std::string_view::npos)
        return Error::input(path, line, 0, "an OFF file holds only numbers after its first line (OpenMesh reads no comments or names)");
    }
  }
  LineCursor c{bytes};
  std::string_view l;
  if (!c.next(l) || l.substr(0, 3) != "OFF" || l.find_first_not_of(" \t\r", 3) != std::string_view::npos)
    return Error::input(path, c.line, 0, "an OFF file starts with the line 'OFF'");
  if (!c.next(l)) return Error::input(path, c.line, 0, "the OFF file ends before its counts");
  std::istringstream w{std::string(l)};
  double v = -1, f = -1, e = -1;
  std::string more;
  // Exactly three counts: OpenMesh reads three, and a fourth would become a vertex coordinate.
  if (!(w >> v >> f >> e) || (w >> more) || !(v >= 0) || !(f >= 0) || v != std::floor(v) || f != std::floor(f))
    return Error::input(path, c.line, 0, "expected the counts 'VERTICES FACES EDGES'");
  if (auto st = too_many(bytes, path, v, "vertices", c.line); !st) return st;
  if (auto st = too_many(bytes, path, f, "faces", c.line); !st) return st;
  if (auto st = check_ascii_faces(c, v, f, v, path, 3); !st) return st;
  return {};
}

Status check_mesh_header(std::string_view bytes, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  // OpenMesh picks the reader by extension: a .ply is checked as PLY whatever it holds.
  if (ext == ".ply" && bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n")
    return Error::input(path, 1, 0, "a PLY file starts with the line 'ply'");
  if (bytes.substr(0, 3) == "ply") return check_ply_header(bytes, path);
  if (ext == ".obj") return check_obj_faces(bytes, path);
  if (ext == ".off" || bytes.find("OFF") < 8) return check_off(bytes, path);
  return {};
}

}  // namespace

Result<TriangleMesh> read_mesh_file(const std::string& path) {
  auto bytes = read_file(path);  // a clear error for a missing file or a device
  if (!bytes) return bytes.error();
  if (auto st = check_mesh_header(bytes.value(), path); !st) return st.error();
  const OpenMeshModule& module = openmesh();
  if (!module.error.empty()) return Error::io(path, module.error);
  MeshBuilder built;
  const RsMeshOut out = built.out();
  char error[256] = "";
  if (module.read(path.c_str(), &out, error, sizeof error)) return Error::input(path, 0, 0, error);
  if (built.mesh.triangles.empty()) return Error::input(path, 0, 0, "the mesh has no faces");
  return std::move(built.mesh);
}

Status write_mesh_obj(const TriangleMesh& m, const std::string& path) {
  std::string s;
  s.reserve(m.vertices.size() * 40 + m.triangles.size() * 24);
  char line[128];
  for (const auto& v : m.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x, v.y, v.z);
    s += line;
  }
  for (const auto& t : m.triangles) {
    std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    s += line;
  }
  return write_file_atomic(path, s);
}

}  // namespace ringside::pipeline
