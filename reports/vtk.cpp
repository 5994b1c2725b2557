#include "reports/vtk.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <regex>

#include "reports/error.hpp"
#include "contract/atomic_file.hpp"

namespace reports {

namespace {

std::string xml_unescape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '&') {
      static const std::pair<const char*, char> entities[] = {
          {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool done = false;
      for (const auto& [name, ch] : entities) {
        const std::size_t n = std::strlen(name);
        if (s.compare(i, n, name) == 0) {
          out += ch;
          i += n - 1;
          done = true;
          break;
        }
      }
      if (!done) out += s[i];
    } else {
      out += s[i];
    }
  }
  return out;
}

struct ArrayDecl {
  std::string section;  // PointData, CellData, Points, Cells, Lines
  std::string type;
  std::string name;
  int components = 1;
  std::uint64_t offset = 0;
};

struct Parsed {
  std::string header;  // the XML text before the binary block
  std::string text;    // the whole file
  std::size_t binary_begin = 0;
  std::vector<ArrayDecl> arrays;
  std::map<std::string, std::string> piece;  // Piece attributes
};

std::map<std::string, std::string> attributes(const std::string& tag) {
  static const std::regex attr(R"re(([A-Za-z_]+)="([^"]*)")re");
  std::map<std::string, std::string> out;
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attr); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = xml_unescape((*it)[2].str());
  return out;
}

Parsed parse(const std::filesystem::path& file, const std::string& type) {
  Parsed p;
  p.text = contract::read_file(file);
  auto fail = [&](const std::string& why) { throw ReportError(file.string() + ": " + why); };
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t app = p.text.find(marker);
  if (app == std::string::npos) fail("no <AppendedData encoding=\"raw\"> block");
  const std::size_t underscore = p.text.find('_', app + marker.size());
  if (underscore == std::string::npos) fail("no '_' opening the binary block");
  p.header = p.text.substr(0, app);
  p.binary_begin = underscore + 1;
  if (p.header.find("<VTKFile type=\"" + type + "\"") == std::string::npos)
    fail("not a VTK " + type + " file");
  if (p.header.find("byte_order=\"LittleEndian\"") == std::string::npos ||
      p.header.find("header_type=\"UInt64\"") == std::string::npos)
    fail("expected byte_order=\"LittleEndian\" header_type=\"UInt64\"");
  std::string section;
  std::size_t pos = 0;
  while (true) {
    const std::size_t lt = p.header.find('<', pos);
    if (lt == std::string::npos) break;
    const std::size_t gt = p.header.find('>', lt);
    if (gt == std::string::npos) fail("unterminated tag in the XML header");
    const std::string tag = p.header.substr(lt, gt - lt + 1);
    pos = gt + 1;
    auto starts = [&](const char* s) { return tag.rfind(s, 0) == 0; };
    if (starts("<Piece ")) {
      p.piece = attributes(tag);
    } else if (starts("<PointData") || starts("<CellData") || starts("<Points") || starts("<Cells") ||
               starts("<Lines")) {
      section = tag.substr(1, tag.find_first_of(" >/", 1) - 1);
      if (tag.size() >= 2 && tag[tag.size() - 2] == '/') section.clear();
    } else if (starts("</")) {
      section.clear();
    } else if (starts("<DataArray")) {
      auto a = attributes(tag);
      ArrayDecl d;
      d.section = section;
      d.type = a["type"];
      d.name = a["Name"];
      if (a["format"] != "appended") fail("DataArray '" + d.name + "' is not format=\"appended\"");
      d.components = std::atoi(a["NumberOfComponents"].c_str());
      if (d.components < 1) fail("DataArray '" + d.name + "' has no valid NumberOfComponents");
      d.offset = std::strtoull(a["offset"].c_str(), nullptr, 10);
      if (section.empty()) fail("DataArray '" + d.name + "' outside a data section");
      p.arrays.push_back(d);
    }
  }
  return p;
}

std::size_t type_size(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "UInt8") return 1;
  return 0;
}

// Reads the block of `decl` as doubles (Float64) or integers (Int64, UInt8), checking that it
// holds exactly `count` values.
template <class T>
std::vector<T> block(const std::filesystem::path& file, const Parsed& p, const ArrayDecl& d, std::size_t count) {
  auto fail = [&](const std::string& why) {
    throw ReportError(file.string() + ": DataArray '" + d.name + "': " + why);
  };
  const std::size_t size = type_size(d.type);
  if (size == 0) fail("unsupported type " + d.type);
  const std::size_t begin = p.binary_begin + d.offset;
  if (begin + 8 > p.text.size()) fail("offset beyond the end of the file");
  std::uint64_t n = 0;
  std::memcpy(&n, p.text.data() + begin, 8);
  if (n != count * size)
    fail("holds " + std::to_string(n) + " bytes, expected " + std::to_string(count * size));
  if (begin + 8 + n > p.text.size()) fail("payload runs past the end of the file");
  const char* data = p.text.data() + begin + 8;
  std::vector<T> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (d.type == "Float64") {
      double v;
      std::memcpy(&v, data + 8 * i, 8);
      out[i] = static_cast<T>(v);
    } else if (d.type == "Int64") {
      std::int64_t v;
      std::memcpy(&v, data + 8 * i, 8);
      out[i] = static_cast<T>(v);
    } else if (d.type == "UInt64") {
      std::uint64_t v;
      std::memcpy(&v, data + 8 * i, 8);
      out[i] = static_cast<T>(v);
    } else {
      out[i] = static_cast<T>(static_cast<unsigned char>(data[i]));
    }
  }
  return out;
}

const ArrayDecl& find(const std::filesystem::path& file, const Parsed& p, const std::string& section,
                      const std::string& name) {
  for (const auto& a : p.arrays)
    if (a.section == section && a.name == name) return a;
  throw ReportError(file.string() + ": no DataArray '" + name + "' in <" + section + ">");
}

long piece_count(const std::filesystem::path& file, const Parsed& p, const std::string& key) {
  auto it = p.piece.find(key);
  if (it == p.piece.end()) throw ReportError(file.string() + ": <Piece> has no " + key);
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || v < 0) throw ReportError(file.string() + ": bad " + key);
  return v;
}

std::map<std::string, Field> fields(const std::filesystem::path& file, const Parsed& p, const std::string& section,
                                    std::size_t entities) {
  std::map<std::string, Field> out;
  for (const auto& a : p.arrays) {
    if (a.section != section) continue;
    if (a.type != "Float64") throw ReportError(file.string() + ": field '" + a.name + "' is not Float64");
    Field f;
    f.components = a.components;
    f.values = block<double>(file, p, a, entities * static_cast<std::size_t>(a.components));
    out[a.name] = std::move(f);
  }
  return out;
}

void points(const std::filesystem::path& file, const Parsed& p, std::size_t n, std::vector<double>& x,
            std::vector<double>& y) {
  const auto& d = find(file, p, "Points", "Points");
  if (d.components != 3) throw ReportError(file.string() + ": Points must have 3 components");
  const auto xyz = block<double>(file, p, d, 3 * n);
  x.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = xyz[3 * i];
    y[i] = xyz[3 * i + 1];
  }
}

}  // namespace

const Field& TriMesh::point_field(const std::string& name, const std::filesystem::path& file) const {
  auto it = point_fields.find(name);
  if (it == point_fields.end()) throw ReportError(file.string() + ": no point field '" + name + "'");
  return it->second;
}

TriMesh read_vtu(const std::filesystem::path& file) {
  const Parsed p = parse(file, "UnstructuredGrid");
  const std::size_t n = static_cast<std::size_t>(piece_count(file, p, "NumberOfPoints"));
  const std::size_t m = static_cast<std::size_t>(piece_count(file, p, "NumberOfCells"));
  TriMesh mesh;
  points(file, p, n, mesh.x, mesh.y);
  const auto conn = block<long long>(file, p, find(file, p, "Cells", "connectivity"), 3 * m);
  const auto offs = block<long long>(file, p, find(file, p, "Cells", "offsets"), m);
  const auto types = block<int>(file, p, find(file, p, "Cells", "types"), m);
  mesh.triangles.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (types[k] != 5 || offs[k] != static_cast<long long>(3 * (k + 1)))
      throw ReportError(file.string() + ": cell " + std::to_string(k) + " is not a triangle");
    for (int j = 0; j < 3; ++j) {
      const long long v = conn[3 * k + j];
      if (v < 0 || v >= static_cast<long long>(n))
        throw ReportError(file.string() + ": cell " + std::to_string(k) + " has a vertex out of range");
      mesh.triangles[k][j] = static_cast<int>(v);
    }
  }
  mesh.point_fields = fields(file, p, "PointData", n);
  mesh.cell_fields = fields(file, p, "CellData", m);
  return mesh;
}

Polyline read_vtp(const std::filesystem::path& file) {
  const Parsed p = parse(file, "PolyData");
  const std::size_t n = static_cast<std::size_t>(piece_count(file, p, "NumberOfPoints"));
  if (n < 2) throw ReportError(file.string() + ": a polyline needs at least 2 points");
  std::vector<double> x, y;
  points(file, p, n, x, y);
  const auto& cd = find(file, p, "Lines", "connectivity");
  // The connectivity holds N (open) or N+1 (closed) values: read its byte count first.
  std::uint64_t bytes = 0;
  if (p.binary_begin + cd.offset + 8 > p.text.size()) throw ReportError(file.string() + ": truncated");
  std::memcpy(&bytes, p.text.data() + p.binary_begin + cd.offset, 8);
  const std::size_t count = bytes / 8;
  if (count != n && count != n + 1) throw ReportError(file.string() + ": connectivity is not one polyline");
  const auto conn = block<long long>(file, p, cd, count);
  Polyline line;
  for (long long v : conn) {
    if (v < 0 || v >= static_cast<long long>(n)) throw ReportError(file.string() + ": vertex out of range");
    line.x.push_back(x[static_cast<std::size_t>(v)]);
    line.y.push_back(y[static_cast<std::size_t>(v)]);
  }
  line.point_fields = fields(file, p, "PointData", n);
  return line;
}

std::vector<PvdEntry> read_pvd(const std::filesystem::path& file) {
  const std::string text = contract::read_file(file);
  if (text.find("<VTKFile type=\"Collection\"") == std::string::npos)
    throw ReportError(file.string() + ": not a VTK Collection (.pvd) file");
  static const std::regex dataset(R"re(<DataSet [^>]*/>)re");
  std::vector<PvdEntry> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    auto a = attributes(it->str());
    PvdEntry e;
    char* end = nullptr;
    e.time = std::strtod(a["timestep"].c_str(), &end);
    if (a["timestep"].empty() || *end != '\0') throw ReportError(file.string() + ": bad timestep in " + it->str());
    e.part = std::atoi(a["part"].c_str());
    if (a["file"].empty()) throw ReportError(file.string() + ": DataSet without file");
    e.file = file.parent_path() / a["file"];
    out.push_back(e);
  }
  return out;
}

}  // namespace reports
