#include "engine/mesh/gmsh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

constexpr std::string_view whitespace = " \t\r\n\v\f";

MeshError error_at(const std::string& source, int line, const std::string& what) {
  return MeshError(source + ":" + std::to_string(line) + ": " + what);
}

// The whitespace-separated tokens of a stream, with the line each one is on.
class Tokenizer {
 public:
  Tokenizer(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  int line() const { return line_number_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw error_at(source_, line_number_, what);
  }

  // The next token (valid until the next call), or nullopt at the end of the stream.
  std::optional<std::string_view> next() {
    if (!skip_whitespace()) return std::nullopt;
    const std::size_t end = std::min(line_.find_first_of(whitespace, position_), line_.size());
    const std::string_view token = std::string_view(line_).substr(position_, end - position_);
    position_ = end;
    return token;
  }

  std::string_view token(const std::string& what) {
    const auto token = next();
    if (!token) fail("unexpected end of file while reading " + what);
    return *token;
  }

  long long integer(const std::string& what) {
    const std::string_view text = token(what);
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
      fail("expected an integer " + what + ", found '" + std::string(text) + "'");
    }
    return value;
  }

  int count(const std::string& what) {
    const long long value = integer(what);
    if (value < 0 || value > std::numeric_limits<int>::max()) {
      fail("invalid " + what + " " + std::to_string(value));
    }
    return static_cast<int>(value);
  }

  double real(const std::string& what) {
    const std::string_view text = token(what);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      fail("expected a number " + what + ", found '" + std::string(text) + "'");
    }
    return value;
  }

  // A double-quoted string on one line (physical names may contain spaces).
  std::string quoted(const std::string& what) {
    if (!skip_whitespace()) fail("unexpected end of file while reading " + what);
    const std::size_t close = line_.find('"', position_ + 1);
    if (line_[position_] != '"' || close == std::string::npos) {
      fail("expected a double-quoted " + what + ", found '" + line_.substr(position_) + "'");
    }
    std::string text = line_.substr(position_ + 1, close - position_ - 1);
    position_ = close + 1;
    return text;
  }

  void expect(std::string_view keyword, const std::string& hint) {
    const std::string_view text = token(std::string(keyword));
    if (text != keyword) {
      fail("expected " + std::string(keyword) + ", found '" + std::string(text) + "'" + hint);
    }
  }

 private:
  // Moves to the next token, reading lines as needed; false at the end of the stream.
  bool skip_whitespace() {
    while (true) {
      position_ = line_.find_first_not_of(whitespace, position_);
      if (position_ != std::string::npos) return true;
      if (!std::getline(in_, line_)) {
        line_.clear();
        position_ = 0;
        return false;
      }
      ++line_number_;
      position_ = 0;
    }
  }

  std::istream& in_;
  std::string source_;
  std::string line_;
  std::size_t position_ = 0;
  int line_number_ = 0;
};

struct RawNode {
  long long tag;
  Point position;
  int line;
};

struct RawElement {
  long long tag;
  std::array<long long, 3> nodes;  // node tags; lines use the first two
  int entity;
  int line;
};

// What the reader keeps of a file, before it is turned into a Mesh.
struct GmshContent {
  std::map<int, std::string> curve_group_names;  // physical tag of dimension 1 -> name
  std::map<int, std::vector<int>> curve_groups;  // curve entity tag -> its physical tags
  std::vector<RawNode> nodes;
  std::vector<RawElement> triangles;
  std::vector<RawElement> lines;
};

// Reads the sections of an MSH 4.0/4.1 ASCII file.
class GmshParser {
 public:
  GmshParser(std::istream& in, const std::string& source) : tokens_(in, source) {}

  GmshContent parse() {
    read_format();
    bool has_entities = false, has_nodes = false, has_elements = false;
    while (const auto section = tokens_.next()) {
      if (*section == "$PhysicalNames") {
        read_physical_names();
      } else if (*section == "$Entities") {
        read_entities();
        has_entities = true;
      } else if (*section == "$Nodes") {
        read_nodes();
        has_nodes = true;
      } else if (*section == "$Elements") {
        read_elements();
        has_elements = true;
      } else if (section->starts_with('$') && !section->starts_with("$End")) {
        skip_section(std::string(section->substr(1)));
      } else {
        tokens_.fail("expected a section header such as $Nodes, found '" + std::string(*section) +
                     "'");
      }
    }
    if (!has_entities) tokens_.fail("missing section $Entities (it holds the physical groups)");
    if (!has_nodes) tokens_.fail("missing section $Nodes");
    if (!has_elements) tokens_.fail("missing section $Elements");
    return std::move(content_);
  }

 private:
  void read_format() {
    const auto first = tokens_.next();
    if (first != "$MeshFormat") {
      tokens_.fail("not a Gmsh MSH file: expected $MeshFormat, found " +
                   (first ? "'" + std::string(*first) + "'" : std::string("the end of the file")));
    }
    const std::string version(tokens_.token("the format version"));
    if (version == "4" || version == "4.0") {
      layout_41_ = false;
    } else if (version != "4.1") {
      tokens_.fail("unsupported MSH format version " + version +
                   ": only 4.0 and 4.1 are read (export with Mesh.MshFileVersion = 4.1)");
    }
    if (tokens_.integer("file type") != 0) {
      tokens_.fail("binary MSH files are not supported: save the mesh as ASCII (Mesh.Binary = 0)");
    }
    tokens_.integer("data size");
    tokens_.expect("$EndMeshFormat", "");
  }

  void read_physical_names() {
    const int count = tokens_.count("number of physical names");
    for (int k = 0; k < count; ++k) {
      const long long dimension = tokens_.integer("physical group dimension");
      const int tag = tokens_.count("physical tag");
      std::string name = tokens_.quoted("physical name");
      if (dimension == 1) content_.curve_group_names[tag] = std::move(name);
    }
    expect_end("PhysicalNames");
  }

  void read_entities() {
    std::array<int, 4> counts{};
    for (int& count : counts) count = tokens_.count("number of entities");
    for (int dimension = 0; dimension < 4; ++dimension) {
      for (int k = 0; k < counts[dimension]; ++k) read_entity(dimension);
    }
    expect_end("Entities");
  }

  // MSH 4.1 points have a position (3 numbers) where everything else has a bounding box (6);
  // only entities of dimension >= 1 list their bounding entities.
  void read_entity(int dimension) {
    const int tag = tokens_.count("entity tag");
    const int num_position_values = (dimension == 0 && layout_41_) ? 3 : 6;
    for (int k = 0; k < num_position_values; ++k) tokens_.real("entity bounding box");
    std::vector<int> physical_tags(tokens_.count("number of physical tags"));
    for (int& physical : physical_tags) {
      physical = static_cast<int>(tokens_.integer("physical tag"));
    }
    if (dimension > 0) {
      const int num_bounding = tokens_.count("number of bounding entities");
      for (int k = 0; k < num_bounding; ++k) tokens_.integer("bounding entity tag");
    }
    if (dimension == 1) content_.curve_groups[tag] = std::move(physical_tags);
  }

  void read_nodes() {
    const int num_blocks = tokens_.count("number of node blocks");
    const int header_line = tokens_.line();
    const int num_nodes = tokens_.count("number of nodes");
    if (layout_41_) {
      tokens_.integer("minimum node tag");
      tokens_.integer("maximum node tag");
    }
    const std::size_t first = content_.nodes.size();
    for (int b = 0; b < num_blocks; ++b) read_node_block();
    const auto read = content_.nodes.size() - first;
    if (read != static_cast<std::size_t>(num_nodes)) {
      throw error_at(tokens_.source(), header_line,
                     "$Nodes announces " + std::to_string(num_nodes) +
                         " nodes but its blocks hold " + std::to_string(read));
    }
    expect_end("Nodes");
  }

  // 4.1: the node tags of the block, then their coordinates; 4.0: one "tag x y z" per node.
  void read_node_block() {
    const BlockHeader header = block_header("node", "parametric flag");
    if (header.flag_or_type != 0 && header.flag_or_type != 1) {
      tokens_.fail("invalid parametric flag " + std::to_string(header.flag_or_type) + " (0 or 1)");
    }
    const bool parametric = header.flag_or_type == 1;
    const std::size_t first = content_.nodes.size();
    for (int k = 0; k < header.count; ++k) {
      const long long tag = tokens_.integer("node tag");
      const int line = tokens_.line();
      const Point position =
          layout_41_ ? Point::Zero() : read_coordinates(header.dimension, parametric);
      content_.nodes.push_back({tag, position, line});
    }
    if (!layout_41_) return;
    for (int k = 0; k < header.count; ++k) {
      content_.nodes[first + k].position = read_coordinates(header.dimension, parametric);
    }
  }

  // x y z, then `dimension` parametric coordinates if the block is parametric; the mesh must
  // lie in the plane z = 0.
  Point read_coordinates(int dimension, bool parametric) {
    const double x = tokens_.real("node x coordinate");
    const double y = tokens_.real("node y coordinate");
    const double z = tokens_.real("node z coordinate");
    if (std::abs(z) > 1e-10 * std::max({1.0, std::abs(x), std::abs(y)})) {
      tokens_.fail("node at z = " + to_text(z) + ": the mesh must lie in the plane z = 0");
    }
    for (int k = 0; parametric && k < dimension; ++k) tokens_.real("parametric node coordinate");
    return {x, y};
  }

  struct BlockHeader {
    int dimension;
    int entity;
    long long flag_or_type;  // the parametric flag of a node block, the type of an element block
    int count;
  };

  // 4.1 blocks start "dimension entity flag_or_type count", 4.0 blocks "entity dimension ...".
  BlockHeader block_header(const std::string& block, const std::string& third) {
    const std::string of = " of a " + block + " block";
    BlockHeader header{};
    if (layout_41_) {
      header.dimension = tokens_.count("entity dimension" + of);
      header.entity = tokens_.count("entity tag" + of);
    } else {
      header.entity = tokens_.count("entity tag" + of);
      header.dimension = tokens_.count("entity dimension" + of);
    }
    if (header.dimension > 3) {
      tokens_.fail("invalid entity dimension " + std::to_string(header.dimension));
    }
    header.flag_or_type = tokens_.integer(third + of);
    header.count = tokens_.count("number of " + block + "s" + of);
    return header;
  }

  void read_elements() {
    const int num_blocks = tokens_.count("number of element blocks");
    const int header_line = tokens_.line();
    const int num_elements = tokens_.count("number of elements");
    if (layout_41_) {
      tokens_.integer("minimum element tag");
      tokens_.integer("maximum element tag");
    }
    long long read = 0;
    for (int b = 0; b < num_blocks; ++b) read += read_element_block();
    if (read != num_elements) {
      throw error_at(tokens_.source(), header_line,
                     "$Elements announces " + std::to_string(num_elements) +
                         " elements but its blocks hold " + std::to_string(read));
    }
    expect_end("Elements");
  }

  // Element types: 1 = 2-node line, 2 = 3-node triangle, 15 = 1-node point (ignored).
  int read_element_block() {
    const BlockHeader header = block_header("element", "element type");
    const long long type = header.flag_or_type;
    if (type != 1 && type != 2 && type != 15) {
      tokens_.fail("unsupported element type " + std::to_string(type) +
                   ": only 3-node triangles (2), 2-node lines (1) and points (15) are read");
    }
    const int num_nodes = type == 15 ? 1 : static_cast<int>(type) + 1;
    for (int k = 0; k < header.count; ++k) {
      RawElement element{tokens_.integer("element tag"), {}, header.entity, tokens_.line()};
      for (int n = 0; n < num_nodes; ++n) element.nodes[n] = tokens_.integer("element node tag");
      if (type == 2) content_.triangles.push_back(element);
      if (type == 1 && header.dimension == 1) content_.lines.push_back(element);
    }
    return header.count;
  }

  void skip_section(const std::string& name) {
    const std::string end = "$End" + name;
    while (true) {
      const auto token = tokens_.next();
      if (!token) tokens_.fail("unexpected end of file in section $" + name + " (no " + end + ")");
      if (*token == end) return;
    }
  }

  void expect_end(const std::string& section) {
    tokens_.expect("$End" + section,
                   " (the counts in the $" + section + " header do not match its content)");
  }

  Tokenizer tokens_;
  GmshContent content_;
  bool layout_41_ = true;  // false for MSH 4.0
};

// Turns the raw file content into a Mesh: compact vertex numbering (the nodes of triangles, in
// file order), counter-clockwise triangles, boundary edges with the domain on their left.
class MeshAssembler {
 public:
  MeshAssembler(GmshContent content, std::string source)
      : content_(std::move(content)), source_(std::move(source)) {}

  Mesh assemble() {
    index_nodes();
    add_vertices_and_triangles();
    assign_tag_names();
    index_sides();
    add_boundary_edges();
    check_hull_tagged();
    validate(mesh_);
    return std::move(mesh_);
  }

 private:
  // A side of a triangle, `from -> to` in its counter-clockwise order.
  struct Side {
    int from, to;
    int count = 0;      // number of triangles sharing it
    int tagged_by = 0;  // line of the line element that tags it, 0 if none
  };

  static std::uint64_t side_key(int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  }

  void index_nodes() {
    for (std::size_t k = 0; k < content_.nodes.size(); ++k) {
      const RawNode& node = content_.nodes[k];
      const auto [found, inserted] = node_index_.emplace(node.tag, static_cast<int>(k));
      if (!inserted) {
        throw error_at(source_, node.line,
                       "node tag " + std::to_string(node.tag) + " defined twice (first on line " +
                           std::to_string(content_.nodes[found->second].line) + ")");
      }
    }
  }

  int raw_node(long long tag, const RawElement& element) const {
    const auto found = node_index_.find(tag);
    if (found == node_index_.end()) {
      throw error_at(source_, element.line,
                     "element " + std::to_string(element.tag) + " refers to unknown node tag " +
                         std::to_string(tag));
    }
    return found->second;
  }

  void add_vertices_and_triangles() {
    if (content_.triangles.empty()) {
      throw MeshError(source_ + ": no 3-node triangles (element type 2) in the file");
    }
    std::vector<std::array<int, 3>> raw_triangles;
    compact_.assign(content_.nodes.size(), -1);
    for (const RawElement& element : content_.triangles) {
      std::array<int, 3> raw{};
      for (int k = 0; k < 3; ++k) {
        raw[k] = raw_node(element.nodes[k], element);
        compact_[raw[k]] = 0;  // used; numbered below in file order
      }
      raw_triangles.push_back(raw);
    }
    for (std::size_t k = 0; k < content_.nodes.size(); ++k) {
      if (compact_[k] < 0) continue;
      compact_[k] = mesh_.num_vertices();
      mesh_.vertices.push_back(content_.nodes[k].position);
    }
    for (std::size_t t = 0; t < raw_triangles.size(); ++t) {
      std::array<int, 3> triangle{};
      for (int k = 0; k < 3; ++k) triangle[k] = compact_[raw_triangles[t][k]];
      mesh_.triangles.push_back(triangle);
      const double area = mesh_.area(static_cast<int>(t));
      if (area < 0.0) std::swap(mesh_.triangles.back()[1], mesh_.triangles.back()[2]);
      if (area == 0.0) {
        throw error_at(
            source_, content_.triangles[t].line,
            "triangle element " + std::to_string(content_.triangles[t].tag) + " has zero area");
      }
    }
  }

  // tag_names are the physical curves sorted by physical tag; groups with the same name share
  // one tag, and a group without a $PhysicalNames entry is named by its number.
  void assign_tag_names() {
    std::map<int, std::string> names = content_.curve_group_names;
    for (const auto& [curve, physical_tags] : content_.curve_groups) {
      for (int physical : physical_tags) names.try_emplace(physical, std::to_string(physical));
    }
    for (const auto& [physical, name] : names) {
      const auto found = std::find(mesh_.tag_names.begin(), mesh_.tag_names.end(), name);
      tag_of_group_[physical] = static_cast<int>(found - mesh_.tag_names.begin());
      if (found == mesh_.tag_names.end()) mesh_.tag_names.push_back(name);
    }
  }

  void index_sides() {
    for (int t = 0; t < mesh_.num_triangles(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const int from = mesh_.triangles[t][k], to = mesh_.triangles[t][(k + 1) % 3];
        Side& side = sides_.try_emplace(side_key(from, to), Side{from, to}).first->second;
        ++side.count;
      }
    }
  }

  // The tag of a line element, or nullopt when its curve is in no physical group.
  std::optional<int> line_tag(const RawElement& line) const {
    const auto curve = content_.curve_groups.find(line.entity);
    if (curve == content_.curve_groups.end() || curve->second.empty()) return std::nullopt;
    std::vector<int> tags;
    for (int physical : curve->second) tags.push_back(tag_of_group_.at(physical));
    std::sort(tags.begin(), tags.end());
    tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
    if (tags.size() > 1) {
      throw error_at(source_, line.line,
                     "line element " + std::to_string(line.tag) + " is on curve " +
                         std::to_string(line.entity) + " which is in several physical groups ('" +
                         mesh_.tag_names[tags[0]] + "', '" + mesh_.tag_names[tags[1]] +
                         "'): a boundary edge needs exactly one tag");
    }
    return tags.front();
  }

  void add_boundary_edges() {
    for (const RawElement& line : content_.lines) {
      const std::optional<int> tag = line_tag(line);
      if (!tag) continue;
      const int a = compact_[raw_node(line.nodes[0], line)],
                b = compact_[raw_node(line.nodes[1], line)];
      const std::string name = "line element " + std::to_string(line.tag) + " (nodes " +
                               std::to_string(line.nodes[0]) + ", " +
                               std::to_string(line.nodes[1]) + ")";
      const auto found = (a < 0 || b < 0) ? sides_.end() : sides_.find(side_key(a, b));
      if (found == sides_.end()) {
        throw error_at(source_, line.line, name + " is not a side of any triangle");
      }
      Side& side = found->second;
      if (side.count > 1) {
        throw error_at(
            source_, line.line,
            name +
                " is inside the domain (a side of two triangles): only boundary curves may be "
                "in a physical group");
      }
      if (side.tagged_by != 0) {
        throw error_at(source_, line.line,
                       name + " repeats the edge of the line element on line " +
                           std::to_string(side.tagged_by));
      }
      side.tagged_by = line.line;
      mesh_.boundary_edges.push_back({{side.from, side.to}, *tag});
    }
  }

  std::string describe_point(int v) const {
    return "(" + to_text(mesh_.vertices[v].x()) + ", " + to_text(mesh_.vertices[v].y()) + ")";
  }

  // In triangle order, so that the first untagged edge of the file is reported.
  void check_hull_tagged() const {
    for (int t = 0; t < mesh_.num_triangles(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const Side& side =
            sides_.at(side_key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3]));
        if (side.count == 1 && side.tagged_by == 0) {
          throw error_at(source_, content_.triangles[t].line,
                         "untagged boundary edge between " + describe_point(side.from) + " and " +
                             describe_point(side.to) + " (side of triangle element " +
                             std::to_string(content_.triangles[t].tag) +
                             "): put every boundary curve in a named physical group");
        }
      }
    }
  }

  GmshContent content_;
  std::string source_;
  Mesh mesh_;
  std::unordered_map<long long, int> node_index_;  // node tag -> index in content_.nodes
  std::vector<int> compact_;         // index in content_.nodes -> vertex, -1 if unused
  std::map<int, int> tag_of_group_;  // physical tag -> tag id
  std::unordered_map<std::uint64_t, Side> sides_;
};

}  // namespace

Mesh read_gmsh(std::istream& in, const std::string& source_name) {
  GmshContent content = GmshParser(in, source_name).parse();
  return MeshAssembler(std::move(content), source_name).assemble();
}

Mesh read_gmsh(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw MeshError("cannot open mesh file '" + file.string() + "'");
  return read_gmsh(in, file.string());
}

}  // namespace engine
