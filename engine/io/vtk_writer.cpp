#include "engine/io/vtk_writer.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <set>
#include <string_view>

#include "engine/common/errors.hpp"
#include "contract/atomic_file.hpp"
#include "contract/escape.hpp"

namespace engine {
namespace {

// The files declare byte_order="LittleEndian" and the arrays are copied from memory as they are.
static_assert(std::endian::native == std::endian::little, "the VTK writer assumes a little-endian host");

constexpr std::uint8_t vtk_triangle = 5;

// One DataArray of the appended block: its XML attributes (without format/offset) and its bytes.
struct AppendedArray {
  std::string attributes;
  std::string bytes;
};

// A <PointData>, <CellData>, <Points>, <Cells> or <Lines> element of the piece.
struct Section {
  std::string name;
  std::vector<AppendedArray> arrays;
};

template <class T>
void append_raw(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string array_attributes(std::string_view type, std::string_view name, int components) {
  return "type=\"" + std::string(type) + "\" Name=\"" + contract::xml_escape(name) + "\" NumberOfComponents=\"" +
         std::to_string(components) + "\"";
}

AppendedArray points_array(std::span<const Point> points) {
  AppendedArray array{array_attributes("Float64", "Points", 3), {}};
  array.bytes.reserve(points.size() * 3 * sizeof(double));
  for (const Point& point : points) {
    append_raw(array.bytes, point.x());
    append_raw(array.bytes, point.y());
    append_raw(array.bytes, 0.0);
  }
  return array;
}

AppendedArray int64_array(std::string_view name, const std::vector<std::int64_t>& values) {
  AppendedArray array{array_attributes("Int64", name, 1), {}};
  array.bytes.reserve(values.size() * sizeof(std::int64_t));
  for (const std::int64_t value : values) append_raw(array.bytes, value);
  return array;
}

// Validates the field against the number of entities it lives on and converts it to Float64 with
// 1 or 3 components (a 2-vector gets z = 0).
AppendedArray field_array(const FieldView& field, int entities, std::string_view entity_name) {
  const std::string parameter = "field " + field.name;
  if (field.name.empty()) throw InvalidInput("field name", "\"\"", "a field needs a name");
  if (field.components < 1 || field.components > 3) {
    throw InvalidInput(parameter + " components", std::to_string(field.components), "expected 1, 2 or 3");
  }
  const std::size_t expected = static_cast<std::size_t>(field.components) * static_cast<std::size_t>(entities);
  if (field.values.size() != expected) {
    throw InvalidInput(parameter, std::to_string(field.values.size()) + " values",
                       "expected " + std::to_string(expected) + " (" + std::to_string(field.components) +
                           " per " + std::string(entity_name) + ", " + std::to_string(entities) + " " +
                           std::string(entity_name) + "s)");
  }

  const int written_components = field.components == 2 ? 3 : field.components;
  AppendedArray array{array_attributes("Float64", field.name, written_components), {}};
  array.bytes.reserve(static_cast<std::size_t>(entities) * written_components * sizeof(double));
  for (std::size_t entity = 0; entity < static_cast<std::size_t>(entities); ++entity) {
    for (int component = 0; component < field.components; ++component) {
      append_raw(array.bytes, field.values[entity * field.components + component]);
    }
    if (field.components == 2) append_raw(array.bytes, 0.0);
  }
  return array;
}

Section field_section(std::string name, const std::vector<FieldView>& fields, int entities,
                      std::string_view entity_name) {
  Section section{std::move(name), {}};
  std::set<std::string_view> names;
  for (const FieldView& field : fields) {
    section.arrays.push_back(field_array(field, entities, entity_name));
    // A reader looks arrays up by name, so a name must be unambiguous within its section.
    if (!names.insert(field.name).second) throw InvalidInput(section.name + " field name", field.name, "appears twice");
  }
  return section;
}

// Writes the XML description, then the appended block: per array a UInt64 byte count followed by
// the bytes, in the order the DataArray elements appear.
void write_vtk_xml(const std::filesystem::path& file, std::string_view type, const std::string& piece_attributes,
                   const std::vector<Section>& sections) {
  std::string header = "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + std::string(type) +
                       "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" +
                       std::string(type) + ">\n    <Piece " + piece_attributes + ">\n";
  std::uint64_t offset = 0;
  for (const Section& section : sections) {
    header += "      <" + section.name + ">\n";
    for (const AppendedArray& array : section.arrays) {
      header += "        <DataArray " + array.attributes + " format=\"appended\" offset=\"" +
                std::to_string(offset) + "\"/>\n";
      offset += sizeof(std::uint64_t) + array.bytes.size();
    }
    header += "      </" + section.name + ">\n";
  }
  header += "    </Piece>\n  </" + std::string(type) + ">\n  <AppendedData encoding=\"raw\">\n   _";

  contract::write_file_atomically(
      file,
      [&](std::ostream& out) {
        out << header;
        for (const Section& section : sections) {
          for (const AppendedArray& array : section.arrays) {
            std::string size;
            append_raw(size, static_cast<std::uint64_t>(array.bytes.size()));
            out << size << array.bytes;
          }
        }
        out << "\n  </AppendedData>\n</VTKFile>\n";
      },
      /*binary=*/true);
}

// The collection lives in its own folder; datasets are listed relative to it so that the whole
// result folder can be moved.
std::string relative_to_collection(const std::filesystem::path& collection, const std::filesystem::path& dataset) {
  if (dataset.is_relative() && !dataset.has_parent_path()) return dataset.generic_string();
  const std::filesystem::path folder = std::filesystem::absolute(collection).lexically_normal().parent_path();
  const std::filesystem::path target = std::filesystem::absolute(dataset).lexically_normal();
  const std::filesystem::path relative = target.lexically_relative(folder);
  return (relative.empty() ? target : relative).generic_string();
}

std::string seventeen_digits(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value, std::chars_format::general, 17);
  return std::string(text, result.ptr);
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const Mesh& mesh, const std::vector<FieldView>& point_data,
               const std::vector<FieldView>& cell_data) {
  std::vector<Section> sections;
  sections.push_back(field_section("PointData", point_data, mesh.num_vertices(), "vertex"));
  sections.push_back(field_section("CellData", cell_data, mesh.num_triangles(), "triangle"));
  sections.push_back({"Points", {points_array(mesh.vertices)}});

  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  connectivity.reserve(mesh.triangles.size() * 3);
  offsets.reserve(mesh.triangles.size());
  for (const auto& triangle : mesh.triangles) {
    connectivity.insert(connectivity.end(), triangle.begin(), triangle.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  AppendedArray types{array_attributes("UInt8", "types", 1),
                      std::string(mesh.triangles.size(), static_cast<char>(vtk_triangle))};
  sections.push_back({"Cells", {int64_array("connectivity", connectivity), int64_array("offsets", offsets),
                                std::move(types)}});

  write_vtk_xml(file, "UnstructuredGrid",
                "NumberOfPoints=\"" + std::to_string(mesh.num_vertices()) + "\" NumberOfCells=\"" +
                    std::to_string(mesh.num_triangles()) + "\"",
                sections);
}

void write_vtp_polyline(const std::filesystem::path& file, std::span<const Point> points, bool closed,
                        const std::vector<FieldView>& point_data) {
  if (points.size() < 2) {
    throw InvalidInput("polyline points", std::to_string(points.size()), "a polyline needs at least 2 points");
  }
  const int num_points = static_cast<int>(points.size());
  std::vector<Section> sections;
  sections.push_back(field_section("PointData", point_data, num_points, "point"));
  sections.push_back({"Points", {points_array(points)}});

  std::vector<std::int64_t> connectivity;
  connectivity.reserve(points.size() + 1);
  for (int point = 0; point < num_points; ++point) connectivity.push_back(point);
  if (closed) connectivity.push_back(0);
  const std::vector<std::int64_t> offsets{static_cast<std::int64_t>(connectivity.size())};
  sections.push_back({"Lines", {int64_array("connectivity", connectivity), int64_array("offsets", offsets)}});

  write_vtk_xml(file, "PolyData",
                "NumberOfPoints=\"" + std::to_string(num_points) +
                    "\" NumberOfVerts=\"0\" NumberOfLines=\"1\" NumberOfStrips=\"0\" NumberOfPolys=\"0\"",
                sections);
}

PvdCollection::PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}

void PvdCollection::add(double time, const std::filesystem::path& dataset, int part) {
  require(std::isfinite(time), "pvd time", time, "must be finite");
  require(part >= 0, "pvd part", part, "must be >= 0");
  entries_.push_back({time, part, relative_to_collection(file_, dataset)});
  try {
    write();
  } catch (...) {
    // Keeps the collection in memory equal to the file on disk.
    entries_.pop_back();
    throw;
  }
}

void PvdCollection::write() const {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Entry& entry : entries_) {
    text += "    <DataSet timestep=\"" + seventeen_digits(entry.time) + "\" group=\"\" part=\"" +
            std::to_string(entry.part) + "\" file=\"" + contract::xml_escape(entry.dataset) + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  contract::write_file_atomically(file_, [&text](std::ostream& out) { out << text; });
}

}  // namespace engine
