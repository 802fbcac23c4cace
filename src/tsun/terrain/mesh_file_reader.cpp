// Meshes through OpenMesh: OBJ, PLY, OFF, STL (ASCII and binary). OpenMesh drops faces with bad
// indices but does not look at coordinates, so non-finite positions and zero-area faces are
// checked here.
#include <fmt/format.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "tsun/core/path.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

namespace tsun {
namespace {

using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// OBJ is text, so a bad coordinate can be pointed at: find the first vertex line with a
// non-finite number.
void check_obj_coordinates(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  // A face's corners: v, v/vt, v//vn or v/vt/vn, each a whole number (negative: from the end).
  // OpenMesh 9 asserts (aborts) on a corner without its vertex, such as "f /12 3" (fuzzing).
  static const std::regex kCorner(R"(-?[0-9]+(/-?[0-9]*(/-?[0-9]*)?)?)");
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    // Lines as OpenMesh reads them: trimmed of " \t\r\n" at both ends, skipped when they
    // then start with '#' or other white space, the keyword the first word (any white space
    // ends it: " \r f /1" and "f\v/1" are faces too, fuzzing).
    const size_t lead = line.find_first_not_of(" \t\r\n");
    if (lead == std::string::npos || line[lead] == '#' || std::isspace((unsigned char)line[lead]))
      continue;
    const size_t last = line.find_last_not_of(" \t\r\n");
    size_t key_end = lead;
    while (key_end <= last && !std::isspace((unsigned char)line[key_end])) ++key_end;
    const std::string keyword = line.substr(lead, key_end - lead);
    if (keyword == "f") {
      // OpenMesh reads every word of a face line as a corner, a comment's words too: a word
      // without '/' that is not a number is skipped, but one with '/' ("# f /1", fuzzing)
      // reaches the same assertion. Words after '#' are held only to that.
      std::istringstream corners(line.substr(key_end, last + 1 - key_end));
      bool in_comment = false;
      size_t from = key_end;
      for (std::string c; corners >> c;) {
        const size_t column = line.find(c, from);
        from = column + c.size();
        in_comment = in_comment || c[0] == '#';
        if (std::regex_match(c, kCorner) || (in_comment && c.find('/') == std::string::npos))
          continue;
        throw InputError({path, line_no, int(column) + 1},
                         in_comment ? fmt::format("'{}' in the face line's comment would be read "
                                                  "as a face corner without a vertex number",
                                                  c)
                                    : fmt::format("face corner '{}' has no vertex number", c));
      }
      continue;
    }
    if (keyword != "v") continue;
    const char* p = line.c_str() + key_end;
    for (int k = 0; k < 3; ++k) {
      while (*p == ' ' || *p == '\t') ++p;
      const char* start = p;
      char* end = nullptr;
      double v = std::strtod(p, &end);
      if (end == p) break;
      if (!std::isfinite(v))
        throw InputError({path, line_no, int(start - line.c_str()) + 1},
                         fmt::format("vertex coordinate '{}' is not a finite number",
                                     std::string(start, static_cast<const char*>(end))));
      p = end;
    }
  }
}

bool whole_number(const std::string& s) {
  return !s.empty() && s.size() <= 18 && s.find_first_not_of("0123456789") == std::string::npos;
}

// Each face of a text OFF file starts with its number of corners, which OpenMesh 9 reads into an
// unsigned int and then reads that many indices: one too large for it ("044444444444", fuzzing)
// fails the stream and is taken as four billion, and the failed reads grew a list of corners
// to 17 GB. So each face's count must be a whole number no larger than the vertex count. The
// file is walked as OpenMesh 9's read_ascii reads it: the counts, then per vertex its
// coordinates, its normal (NOFF) and the rest of that line, then per face its count and its
// indices, and the rest of that line only where faces have colours (COFF).
void check_off_face_sizes(const std::string& path, const std::string& magic, double vertices,
                          double faces) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);  // the OFF line
  int line_no = 1;
  std::istringstream words;
  size_t column = 0;
  // The next word, across lines as operator>> reads them; "" at the file's end.
  auto next = [&]() -> std::string {
    std::string w;
    while (!(words >> w)) {
      if (!std::getline(in, line)) return "";
      ++line_no;
      words = std::istringstream(line);
    }
    column =
        size_t(words.tellg() == -1 ? std::streamoff(line.size()) : std::streamoff(words.tellg())) -
        w.size();
    return w;
  };
  auto rest_of_line = [&] { words = std::istringstream(); };
  for (int i = 0; i < 3; ++i) next();  // the vertex, face and edge counts
  const int per_vertex = 3 + (magic.find('N') != std::string::npos ? 3 : 0);
  const bool face_colours = magic.find('C') != std::string::npos;
  for (double i = 0; i < vertices; ++i) {
    for (int k = 0; k < per_vertex; ++k) next();
    rest_of_line();
  }
  for (double i = 0; i < faces; ++i) {
    const std::string count = next();
    if (count.empty()) return;  // the word count above has said what is missing
    if (!whole_number(count) || std::stod(count) > vertices)
      throw InputError({path, line_no, int(column) + 1},
                       fmt::format("face {:.0f} has '{}' corners; a face lists at most the "
                                   "file's {:.0f} vertices",
                                   i + 1, count, vertices));
    for (double k = 0, n = std::stod(count); k < n; ++k) next();
    if (face_colours) rest_of_line();
  }
}

// OpenMesh sizes its arrays from the counts a PLY, OFF or binary STL header declares, so a
// 40-byte file promising four billion vertices ends in std::bad_alloc. Each element takes at
// least a few bytes of the file: a count the file is too small to hold is refused first.
void check_declared_counts(const std::string& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return;
  std::ifstream in(path, std::ios::binary);
  std::string head(size_t(std::min<uintmax_t>(size, 64 * 1024)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  const std::string ext = lower_extension(path);
  auto refuse = [&](const std::string& what, double count, double min_bytes) {
    if (count * min_bytes > double(size))
      throw InputError({path, 0, 0},
                       fmt::format("the header declares {:.0f} {}, more than the file's {} bytes "
                                   "can hold",
                                   count, what, size));
  };
  if (ext == ".ply") {
    std::istringstream h(head);
    std::string line, element;
    bool binary = false;
    double count = 0, bytes = 0;  // of the element being declared
    auto close_element = [&] {
      if (!element.empty()) refuse(element + " elements", count, binary ? std::max(bytes, 1.0) : 2);
    };
    // OpenMesh 9 trusts the header's grammar too (a property before any element crashed its
    // can_u_read, found by fuzzing): every line must be one PLY knows, in its place.
    int line_no = 0;
    auto bad_line = [&](const std::string& why) {
      return InputError({path, line_no, 1}, fmt::format("bad PLY header: {}", why));
    };
    while (std::getline(h, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream w(line);
      std::string word;
      w >> word;
      if (line_no == 1) {
        if (word != "ply") throw bad_line("the first line must be 'ply'");
        continue;
      }
      for (unsigned char ch : line)
        if (ch < 32 && ch != '\t') throw bad_line("a control character in the header");
      if (line_no == 2 && word != "format") throw bad_line("the second line must be 'format ...'");
      if (word == "property" && element.empty()) throw bad_line("a property before any element");
      if (word != "format" && word != "element" && word != "property" && word != "comment" &&
          word != "obj_info" && word != "end_header")
        throw bad_line(fmt::format("unknown header keyword '{}'", word));
      if (word == "format") {
        std::string f;
        w >> f;
        if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
          throw bad_line(fmt::format("unknown format '{}'", f));
        // OpenMesh 9 reads any other version for ever, printing "Unsupported keyword"
        // (tsun_fuzz_mesh: "format ascii &.0").
        std::string version, more;
        if (!(w >> version) || version != "1.0" || (w >> more))
          throw bad_line("the format line must be 'format <ascii|binary_...> 1.0'");
        binary = f != "ascii";
      } else if (word == "element") {
        close_element();
        std::string n;
        w >> element >> n;
        // OpenMesh reads counts as unsigned: "-1" would become four billion.
        if (!w || !whole_number(n)) throw bad_line(fmt::format("bad element line '{}'", line));
        count = std::stod(n);
        bytes = 0;
      } else if (word == "property") {
        // Only PLY's own types, and a name: OpenMesh 9 reads any other type for ever (fuzzing).
        static const std::set<std::string> kTypes = {
            "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
            "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
        std::string type, count_type, name, more;
        w >> type;
        if (type == "list") w >> count_type >> type;
        if (!(w >> name) || (w >> more) || !kTypes.count(type) ||
            (!count_type.empty() && !kTypes.count(count_type)))
          throw bad_line(
              fmt::format("bad property line '{}': 'property TYPE NAME' or "
                          "'property list TYPE TYPE NAME', TYPE one of PLY's",
                          line));
        const std::string t = type;
        bytes += t.find("char") != std::string::npos || t.find("int8") != std::string::npos   ? 1
                 : t.find("short") != std::string::npos || t.find("16") != std::string::npos  ? 2
                 : t.find("double") != std::string::npos || t.find("64") != std::string::npos ? 8
                                                                                              : 4;
      } else if (word == "end_header") {
        break;
      }
    }
    close_element();
    // OpenMesh 9 reads a header without end_header for ever (seen here).
    if (head.find("end_header") == std::string::npos)
      throw InputError({path, 0, 0}, "the PLY header has no end_header (in its first 64 KB)");
  } else if (ext == ".off") {
    // "[ST][C][N][4]OFF [BINARY]" alone on the first line. OpenMesh 9 skips the rest of that line
    // and reads the vertex, face and edge counts from what follows it, with no comments.
    const size_t first_end = std::min(head.find('\n'), head.size());
    std::istringstream first(head.substr(0, first_end));
    std::string magic, word;
    first >> magic;
    // [ST][C][N][4]OFF and nothing else: OpenMesh takes the counts from after the first few
    // bytes, so "OFF\x14" + "4000000000" read as one word hid four billion vertices (fuzzing).
    static const std::regex kMagic("(ST)?C?N?4?OFF");
    // ...followed by a space or a line's end: after "OFF\v" OpenMesh reads other counts than
    // these (fuzzing: it reserved for billions of vertices).
    const size_t after = head.find(magic) + magic.size();
    const bool separated =
        after < head.size() && (head[after] == ' ' || head[after] == '\n' || head[after] == '\r');
    if (!std::regex_match(magic, kMagic) || !separated)
      throw InputError({path, 1, 1},
                       "bad OFF header: the file must start with OFF (or STOFF, COFF, NOFF, "
                       "4OFF, ...) and a space");
    const bool binary = bool(first >> word) && word == "BINARY";
    if (!word.empty() && (!binary || (first >> word)))
      throw InputError({path, 1, int(head.find(word, after)) + 1},
                       "bad OFF header: OpenMesh reads the vertex, face and edge counts from the "
                       "line after OFF, not from its first line: move them there");
    double vertices = 0, faces = 0;
    std::string v, f;
    if (binary) {
      uint32_t counts[3] = {};
      if (head.size() < first_end + 1 + sizeof counts)
        throw InputError({path, 0, 0}, "the binary OFF file ends before its counts");
      std::memcpy(counts, head.data() + first_end + 1, sizeof counts);
      vertices = counts[0], faces = counts[1];
      v = std::to_string(counts[0]), f = std::to_string(counts[1]);
    } else {
      // Whole numbers only: OpenMesh reads "3-1" as 3 and then -1 as four billion faces, and a
      // word that is no number (a comment) leaves its counts unset. All three counts: without
      // the edge count OpenMesh 9 reserves for garbage ("OFF 0 0", fuzzing: 37 GB).
      std::istringstream w(head.substr(std::min(first_end + 1, head.size())));
      std::string e;
      if (!(w >> v >> f >> e) || !whole_number(v) || !whole_number(f) || !whole_number(e))
        throw InputError({path, 2, 1},
                         "bad OFF header: the line after OFF must hold the vertex, face and edge "
                         "counts, whole numbers");
      vertices = std::stod(v), faces = std::stod(f);
    }
    // A mesh with no vertices or no faces is no terrain, and OpenMesh 9 reserves for garbage on
    // some such headers ("OFF 0 0 00 0", fuzzing); one reading faces on fewer than three
    // vertices sizes them from past the end.
    if (faces == 0 || vertices < 3)
      throw InputError({path, 0, 0}, fmt::format("bad OFF header: {} faces on {} vertices", f, v));
    refuse("vertices", vertices, binary ? 12 : 6);
    refuse("faces", faces, binary ? 16 : 8);
    // OpenMesh 9 waits for ever at the end of a text file that stops before its vertices and
    // faces (fuzzing), and a word that is no number (a comment) stops its reading there and
    // leaves the faces' corners unset: the numbers must be there, x y z a vertex and at least
    // "3 a b c" a face, after the first line.
    if (!binary) {
      const double need = 3 + 3 * vertices + 4 * faces;
      std::ifstream in(path, std::ios::binary);
      std::string line;
      std::getline(in, line);
      double words = 0;
      for (int line_no = 2; words < need && std::getline(in, line); ++line_no) {
        std::istringstream ws(line);
        for (std::string word; words < need && ws >> word; ++words) {
          char* end = nullptr;
          std::strtod(word.c_str(), &end);
          if (*end != '\0')
            throw InputError({path, line_no, int(line.find(word)) + 1},
                             fmt::format("'{}' is not a number (OpenMesh reads no comments or "
                                         "words in an OFF file's vertices and faces)",
                                         word));
        }
      }
      if (words < need)
        throw InputError({path, 0, 0}, fmt::format("the OFF file ends before its {} vertices and "
                                                   "{} faces (truncated?)",
                                                   v, f));
      check_off_face_sizes(path, magic, vertices, faces);
    }
  } else if (ext == ".stl" && head.rfind("solid", 0) != 0 && size >= 84) {
    uint32_t triangles = 0;
    std::memcpy(&triangles, head.data() + 80, 4);
    refuse("triangles", triangles, 50);
  }
}

}  // namespace

TerrainData read_mesh_file(const TerrainSettings& t, const Log& /*log*/) {
  const SourceLocation file{t.source, 0, 0};
  if (!std::filesystem::is_regular_file(t.source)) throw InputError(file, "no such file");
  if (lower_extension(t.source) == ".obj") check_obj_coordinates(t.source);
  OMesh om;
  OpenMesh::IO::Options options;
  check_declared_counts(t.source);
  bool read = false;
  try {
    read = OpenMesh::IO::read_mesh(om, t.source, options);
  } catch (const std::bad_alloc&) {
    throw InputError(file, "the mesh declares more than memory holds (corrupt header?)");
  } catch (const std::length_error&) {
    throw InputError(file, "the mesh declares more than memory holds (corrupt header?)");
  }
  if (!read)
    throw InputError(file, "OpenMesh cannot read this mesh (corrupt, truncated or unsupported)");
  om.garbage_collection();

  TerrainData d;
  d.format = fmt::format("mesh ({})", lower_extension(t.source).substr(1));
  PolygonMesh& m = d.mesh;
  m.positions.reserve(om.n_vertices());
  for (auto vh : om.vertices()) {
    auto p = om.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(file, fmt::format("vertex {} has a non-finite coordinate", vh.idx()));
    if (t.up == UpAxis::Z)
      m.positions.emplace_back(p[0], p[2], -p[1]);
    else
      m.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto fh : om.faces()) {
    std::vector<int> face;
    for (auto vh : om.fv_range(fh)) face.push_back(vh.idx());
    // Newell's normal: zero for a polygon with no area.
    V3d n(0);
    for (size_t i = 0; i < face.size(); ++i) {
      V3d a = to_d(m.positions[face[i]]), b = to_d(m.positions[face[(i + 1) % face.size()]]);
      n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    if (face.size() < 3 || !(n.length2() > 0)) {
      ++d.degenerate_faces_removed;
      continue;
    }
    m.face_sizes.push_back(int(face.size()));
    m.face_indices.insert(m.face_indices.end(), face.begin(), face.end());
  }
  if (m.face_sizes.empty())
    throw InputError(file, d.degenerate_faces_removed
                               ? "every face of the mesh has zero area"
                               : "the mesh has no faces (a point cloud cannot be painted)");
  return d;
}

}  // namespace tsun
