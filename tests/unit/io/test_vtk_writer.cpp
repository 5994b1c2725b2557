// VTU/VTP/PVD output, read back by a small parser that follows docs/results.md (no VTK needed).
// Every comparison of data is bit-exact: the writer copies doubles, it must not round them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/io/vtk_writer.hpp"

namespace {

namespace fs = std::filesystem;
using Attributes = std::map<std::string, std::string>;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Attributes parse_attributes(const std::string& text) {
  Attributes attributes;
  static const std::regex attribute(R"re((\w+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attribute); it != std::sregex_iterator(); ++it) {
    attributes[(*it)[1]] = (*it)[2];
  }
  return attributes;
}

// Attributes of the first element `<tag ...>` of the XML part.
Attributes element(const std::string& xml, const std::string& tag) {
  std::smatch match;
  if (!std::regex_search(xml, match, std::regex("<" + tag + R"re(((?:\s+\w+="[^"]*")*)\s*/?>)re"))) {
    ADD_FAILURE() << "no <" << tag << "> element";
    return {};
  }
  return parse_attributes(match[1]);
}

struct DataArray {
  std::string section;  // PointData, CellData, Points, Cells, Lines
  Attributes attributes;
  std::string bytes;    // the payload after the UInt64 byte count
};

// A VTK XML file with raw appended data, split as docs/results.md describes it.
struct VtkFile {
  std::string xml;                // up to the '_' marker
  std::vector<DataArray> arrays;  // in document order
  std::string tail;               // after the last payload

  const DataArray& array(const std::string& section, const std::string& name) const {
    for (const DataArray& array : arrays) {
      if (array.section == section && array.attributes.at("Name") == name) return array;
    }
    throw std::runtime_error("no array " + section + "/" + name);
  }
};

VtkFile parse_vtk(const fs::path& file) {
  const std::string text = read_text(file);
  VtkFile vtk;
  const std::string appended_tag = "<AppendedData encoding=\"raw\">";
  const std::size_t appended = text.find(appended_tag);
  if (appended == std::string::npos) throw std::runtime_error("no raw AppendedData");
  const std::size_t marker = text.find('_', appended + appended_tag.size());
  if (marker == std::string::npos) throw std::runtime_error("no '_' marker");
  vtk.xml = text.substr(0, marker);
  const std::size_t data_start = marker + 1;

  static const std::regex section(R"re(<(PointData|CellData|Points|Cells|Lines)>([\s\S]*?)</\1>)re");
  static const std::regex data_array(R"re(<DataArray([^>]*)/>)re");
  std::size_t expected_offset = 0;
  for (auto s = std::sregex_iterator(vtk.xml.begin(), vtk.xml.end(), section); s != std::sregex_iterator(); ++s) {
    const std::string body = (*s)[2];
    for (auto a = std::sregex_iterator(body.begin(), body.end(), data_array); a != std::sregex_iterator(); ++a) {
      DataArray array{(*s)[1], parse_attributes((*a)[1]), {}};
      const std::size_t offset = std::stoull(array.attributes.at("offset"));
      // The arrays follow each other without gaps, in document order.
      EXPECT_EQ(offset, expected_offset) << array.attributes["Name"];
      std::uint64_t size = 0;
      std::memcpy(&size, text.data() + data_start + offset, sizeof(size));
      array.bytes = text.substr(data_start + offset + sizeof(size), size);
      EXPECT_EQ(array.bytes.size(), size) << "payload of " << array.attributes["Name"] << " is truncated";
      expected_offset = offset + sizeof(size) + size;
      vtk.arrays.push_back(std::move(array));
    }
  }
  vtk.tail = text.substr(std::min(text.size(), data_start + expected_offset));
  return vtk;
}

template <class T>
std::vector<T> values_of(const DataArray& array) {
  EXPECT_EQ(array.bytes.size() % sizeof(T), 0u);
  std::vector<T> values(array.bytes.size() / sizeof(T));
  std::memcpy(values.data(), array.bytes.data(), values.size() * sizeof(T));
  return values;
}

std::vector<std::uint64_t> bits_of(const std::vector<double>& values) {
  std::vector<std::uint64_t> bits;
  for (const double value : values) bits.push_back(std::bit_cast<std::uint64_t>(value));
  return bits;
}

// Unit square split along its diagonal: 4 vertices, 2 counter-clockwise triangles.
engine::Mesh square_mesh() {
  engine::Mesh mesh;
  mesh.vertices = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.boundary_edges = {{{0, 1}, 0}, {{1, 2}, 1}, {{2, 3}, 0}, {{3, 0}, 2}};
  mesh.tag_names = {"wall", "outlet", "inlet"};
  // Coordinates that do not survive a decimal round trip at fewer than 17 digits.
  mesh.vertices[2] = {1.0 / 3.0, 0.1};
  return mesh;
}

class OutputFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("avs_vtk_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::size_t entry_count() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()));
  }
  fs::path folder_;
};

const std::string vtk_tail = "\n  </AppendedData>\n</VTKFile>\n";

// ---------------------------------------------------------------------------------------------
class VtuWriter : public OutputFolder {};

TEST_F(VtuWriter, DeclaresTheDocumentedAttributes) {
  const engine::Mesh mesh = square_mesh();
  const std::vector<double> pressure{1.0, 2.0, 3.0, 4.0};
  const fs::path file = folder_ / "fluid.vtu";
  engine::write_vtu(file, mesh, {{"pressure", 1, pressure}});
  const VtkFile vtk = parse_vtk(file);

  EXPECT_EQ(vtk.xml.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  const Attributes root = element(vtk.xml, "VTKFile");
  EXPECT_EQ(root.at("type"), "UnstructuredGrid");
  EXPECT_EQ(root.at("version"), "1.0");
  EXPECT_EQ(root.at("byte_order"), "LittleEndian");
  EXPECT_EQ(root.at("header_type"), "UInt64");
  const Attributes piece = element(vtk.xml, "Piece");
  EXPECT_EQ(piece.at("NumberOfPoints"), "4");
  EXPECT_EQ(piece.at("NumberOfCells"), "2");
  EXPECT_NE(vtk.xml.find("<UnstructuredGrid>"), std::string::npos);
  EXPECT_NE(vtk.xml.find("</UnstructuredGrid>"), std::string::npos);

  // Documented order: PointData, CellData, Points, then connectivity, offsets, types.
  ASSERT_EQ(vtk.arrays.size(), 5u);
  const std::vector<std::pair<std::string, std::string>> order{
      {"PointData", "pressure"}, {"Points", "Points"}, {"Cells", "connectivity"}, {"Cells", "offsets"},
      {"Cells", "types"}};
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(vtk.arrays[i].section, order[i].first);
    EXPECT_EQ(vtk.arrays[i].attributes.at("Name"), order[i].second);
    EXPECT_EQ(vtk.arrays[i].attributes.at("format"), "appended");
  }
  EXPECT_EQ(vtk.tail, vtk_tail);
  EXPECT_EQ(entry_count(), 1u) << "no temporary left beside the file";
}

TEST_F(VtuWriter, RoundTripsGeometryAndFieldsBitExact) {
  const engine::Mesh mesh = square_mesh();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> pressure{0.1, -0.0, 1e-300, nan};
  const std::vector<double> velocity{1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 1.0 / 3.0, -7.5};
  const std::vector<double> stress{1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0};
  const std::vector<double> area{0.5, std::numeric_limits<double>::denorm_min()};
  const std::vector<double> flux{1.5, -2.5, 3.5, -4.5};
  const fs::path file = folder_ / "fields.vtu";
  engine::write_vtu(file, mesh, {{"pressure", 1, pressure}, {"velocity", 2, velocity}, {"stress", 3, stress}},
                    {{"area", 1, area}, {"flux", 2, flux}});
  const VtkFile vtk = parse_vtk(file);
  EXPECT_EQ(vtk.tail, vtk_tail);

  const DataArray& points = vtk.array("Points", "Points");
  EXPECT_EQ(points.attributes.at("type"), "Float64");
  EXPECT_EQ(points.attributes.at("NumberOfComponents"), "3");
  std::vector<double> expected_points;
  for (const auto& vertex : mesh.vertices) expected_points.insert(expected_points.end(), {vertex.x(), vertex.y(), 0.0});
  EXPECT_EQ(bits_of(values_of<double>(points)), bits_of(expected_points));

  const DataArray& connectivity = vtk.array("Cells", "connectivity");
  EXPECT_EQ(connectivity.attributes.at("type"), "Int64");
  EXPECT_EQ(values_of<std::int64_t>(connectivity), (std::vector<std::int64_t>{0, 1, 2, 0, 2, 3}));
  const DataArray& offsets = vtk.array("Cells", "offsets");
  EXPECT_EQ(offsets.attributes.at("type"), "Int64");
  EXPECT_EQ(values_of<std::int64_t>(offsets), (std::vector<std::int64_t>{3, 6}));
  const DataArray& types = vtk.array("Cells", "types");
  EXPECT_EQ(types.attributes.at("type"), "UInt8");
  EXPECT_EQ(values_of<std::uint8_t>(types), (std::vector<std::uint8_t>{5, 5}));  // VTK_TRIANGLE

  const DataArray& pressure_array = vtk.array("PointData", "pressure");
  EXPECT_EQ(pressure_array.attributes.at("type"), "Float64");
  EXPECT_EQ(pressure_array.attributes.at("NumberOfComponents"), "1");
  EXPECT_EQ(bits_of(values_of<double>(pressure_array)), bits_of(pressure));  // NaN and -0 included

  // A 2-vector is written as a 3-vector with z = 0.
  const DataArray& velocity_array = vtk.array("PointData", "velocity");
  EXPECT_EQ(velocity_array.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(bits_of(values_of<double>(velocity_array)),
            bits_of({1.0, 2.0, 0.0, 3.0, 4.0, 0.0, 5.0, 6.0, 0.0, 1.0 / 3.0, -7.5, 0.0}));

  const DataArray& stress_array = vtk.array("PointData", "stress");
  EXPECT_EQ(stress_array.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(bits_of(values_of<double>(stress_array)), bits_of(stress));

  const DataArray& area_array = vtk.array("CellData", "area");
  EXPECT_EQ(bits_of(values_of<double>(area_array)), bits_of(area));
  const DataArray& flux_array = vtk.array("CellData", "flux");
  EXPECT_EQ(flux_array.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(bits_of(values_of<double>(flux_array)), bits_of({1.5, -2.5, 0.0, 3.5, -4.5, 0.0}));
}

TEST_F(VtuWriter, RejectsFieldsThatDoNotMatchTheMesh) {
  const engine::Mesh mesh = square_mesh();
  const std::vector<double> three{1.0, 2.0, 3.0};
  const std::vector<double> four{1.0, 2.0, 3.0, 4.0};
  const fs::path file = folder_ / "bad.vtu";
  try {
    engine::write_vtu(file, mesh, {{"pressure", 1, three}});
    FAIL() << "a point field with 3 values on 4 vertices must be rejected";
  } catch (const engine::InvalidInput& error) {
    EXPECT_EQ(error.parameter(), "field pressure");
  }
  EXPECT_THROW(engine::write_vtu(file, mesh, {}, {{"area", 1, four}}), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtu(file, mesh, {{"velocity", 2, four}}), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtu(file, mesh, {{"none", 0, {}}}), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtu(file, mesh, {{"tensor", 4, std::vector<double>(16)}}), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtu(file, mesh, {{"", 1, four}}), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtu(file, mesh, {{"p", 1, four}, {"p", 1, four}}), engine::InvalidInput);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(entry_count(), 0u);
}

TEST_F(VtuWriter, EscapesFieldNamesInXml) {
  const engine::Mesh mesh = square_mesh();
  const std::vector<double> four{1.0, 2.0, 3.0, 4.0};
  const fs::path file = folder_ / "names.vtu";
  engine::write_vtu(file, mesh, {{"a<b&\"c\"", 1, four}});
  const VtkFile vtk = parse_vtk(file);
  EXPECT_EQ(vtk.arrays.front().attributes.at("Name"), "a&lt;b&amp;&quot;c&quot;");
}

TEST_F(VtuWriter, CreatesParentFoldersAndReplacesOldSnapshot) {
  const engine::Mesh mesh = square_mesh();
  const fs::path file = folder_ / "run" / "snapshots" / "fluid.vtu";
  const std::vector<double> first{1.0, 2.0, 3.0, 4.0};
  const std::vector<double> second{5.0, 6.0, 7.0, 8.0};
  engine::write_vtu(file, mesh, {{"p", 1, first}});
  engine::write_vtu(file, mesh, {{"p", 1, second}});
  EXPECT_EQ(values_of<double>(parse_vtk(file).array("PointData", "p")), second);
}

// ---------------------------------------------------------------------------------------------
class VtpWriter : public OutputFolder {};

TEST_F(VtpWriter, OpenPolylineRoundTrips) {
  const std::vector<engine::Point> points{{0.0, 0.0}, {0.1, 0.2}, {1.0 / 3.0, -1e-300}};
  const std::vector<double> displacement{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  const std::vector<double> tension{0.5, 0.25, 0.125};
  const fs::path file = folder_ / "leaflet.vtp";
  engine::write_vtp_polyline(file, points, false, {{"displacement", 2, displacement}, {"tension", 1, tension}});
  const VtkFile vtk = parse_vtk(file);

  const Attributes root = element(vtk.xml, "VTKFile");
  EXPECT_EQ(root.at("type"), "PolyData");
  EXPECT_EQ(root.at("version"), "1.0");
  EXPECT_EQ(root.at("byte_order"), "LittleEndian");
  EXPECT_EQ(root.at("header_type"), "UInt64");
  const Attributes piece = element(vtk.xml, "Piece");
  EXPECT_EQ(piece.at("NumberOfPoints"), "3");
  EXPECT_EQ(piece.at("NumberOfLines"), "1");
  EXPECT_EQ(piece.at("NumberOfVerts"), "0");
  EXPECT_EQ(piece.at("NumberOfStrips"), "0");
  EXPECT_EQ(piece.at("NumberOfPolys"), "0");
  EXPECT_EQ(vtk.tail, vtk_tail);

  ASSERT_EQ(vtk.arrays.size(), 5u);  // PointData x2, Points, connectivity, offsets
  EXPECT_EQ(vtk.arrays[2].section, "Points");
  EXPECT_EQ(vtk.arrays[3].attributes.at("Name"), "connectivity");
  EXPECT_EQ(vtk.arrays[4].attributes.at("Name"), "offsets");

  EXPECT_EQ(bits_of(values_of<double>(vtk.array("Points", "Points"))),
            bits_of({0.0, 0.0, 0.0, 0.1, 0.2, 0.0, 1.0 / 3.0, -1e-300, 0.0}));
  EXPECT_EQ(values_of<std::int64_t>(vtk.array("Lines", "connectivity")), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(values_of<std::int64_t>(vtk.array("Lines", "offsets")), (std::vector<std::int64_t>{3}));
  const DataArray& displacement_array = vtk.array("PointData", "displacement");
  EXPECT_EQ(displacement_array.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(bits_of(values_of<double>(displacement_array)),
            bits_of({1.0, 2.0, 0.0, 3.0, 4.0, 0.0, 5.0, 6.0, 0.0}));
  EXPECT_EQ(bits_of(values_of<double>(vtk.array("PointData", "tension"))), bits_of(tension));
}

TEST_F(VtpWriter, ClosedPolygonRepeatsTheFirstPoint) {
  const std::vector<engine::Point> points{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const fs::path file = folder_ / "ring.vtp";
  engine::write_vtp_polyline(file, points, true);
  const VtkFile vtk = parse_vtk(file);
  EXPECT_EQ(values_of<std::int64_t>(vtk.array("Lines", "connectivity")),
            (std::vector<std::int64_t>{0, 1, 2, 3, 0}));
  EXPECT_EQ(values_of<std::int64_t>(vtk.array("Lines", "offsets")), (std::vector<std::int64_t>{5}));
  EXPECT_EQ(element(vtk.xml, "Piece").at("NumberOfPoints"), "4");
}

TEST_F(VtpWriter, RejectsDegeneratePolylinesAndBadFields) {
  const std::vector<engine::Point> one{{0.0, 0.0}};
  const std::vector<engine::Point> two{{0.0, 0.0}, {1.0, 0.0}};
  const std::vector<double> three{1.0, 2.0, 3.0};
  const fs::path file = folder_ / "bad.vtp";
  EXPECT_THROW(engine::write_vtp_polyline(file, one, false), engine::InvalidInput);
  EXPECT_THROW(engine::write_vtp_polyline(file, two, false, {{"tension", 1, three}}), engine::InvalidInput);
  EXPECT_FALSE(fs::exists(file));
}

// ---------------------------------------------------------------------------------------------
class PvdCollectionTest : public OutputFolder {};

std::vector<Attributes> datasets(const std::string& text) {
  std::vector<Attributes> entries;
  static const std::regex data_set(R"re(<DataSet([^>]*)/>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), data_set); it != std::sregex_iterator(); ++it) {
    entries.push_back(parse_attributes((*it)[1]));
  }
  return entries;
}

TEST_F(PvdCollectionTest, WritesTheStandardLayout) {
  const fs::path file = folder_ / "fluid.pvd";
  engine::PvdCollection collection(file);
  EXPECT_EQ(collection.file(), file);
  collection.add(0.0, "fluid_000000.vtu");
  collection.add(0.1, "leaflet_000000.vtp", 1);
  // Exact text: the layout is part of the documented contract.
  EXPECT_EQ(read_text(file),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n"
            "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"fluid_000000.vtu\"/>\n"
            "    <DataSet timestep=\"0.10000000000000001\" group=\"\" part=\"1\" file=\"leaflet_000000.vtp\"/>\n"
            "  </Collection>\n"
            "</VTKFile>\n");
  EXPECT_EQ(entry_count(), 1u) << "no temporary left beside the collection";
}

TEST_F(PvdCollectionTest, TimestepsRoundTripExactly) {
  // 17 significant digits identify every double, so strtod must give back the same bits.
  const std::vector<double> times{1.0 / 3.0, 0.1, 1e-300, 123456.789, 2.5e-3};
  const fs::path file = folder_ / "times.pvd";
  engine::PvdCollection collection(file);
  for (std::size_t i = 0; i < times.size(); ++i) collection.add(times[i], "f_" + std::to_string(i) + ".vtu");
  const std::vector<Attributes> entries = datasets(read_text(file));
  ASSERT_EQ(entries.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::strtod(entries[i].at("timestep").c_str(), nullptr)),
              std::bit_cast<std::uint64_t>(times[i]))
        << entries[i].at("timestep");
  }
}

TEST_F(PvdCollectionTest, StoresDatasetsRelativeToTheCollectionFolder) {
  const fs::path run = folder_ / "run";
  engine::PvdCollection collection(run / "fluid.pvd");
  collection.add(0.0, run / "fluid_0.vtu");                        // absolute, same folder
  collection.add(1.0, run / "snapshots" / "fluid_1.vtu");          // absolute, sub-folder
  collection.add(2.0, folder_ / "other" / "fluid_2.vtu");          // absolute, sibling folder
  collection.add(3.0, "fluid_3.vtu");                              // plain name: already relative
  collection.add(4.0, (run / "fluid_4.vtu").lexically_relative(fs::current_path()));  // relative to cwd
  collection.add(5.0, run / "." / "x" / ".." / "fluid_5.vtu");     // not normalised
  const std::vector<Attributes> entries = datasets(read_text(run / "fluid.pvd"));
  ASSERT_EQ(entries.size(), 6u);
  EXPECT_EQ(entries[0].at("file"), "fluid_0.vtu");
  EXPECT_EQ(entries[1].at("file"), "snapshots/fluid_1.vtu");
  EXPECT_EQ(entries[2].at("file"), "../other/fluid_2.vtu");
  EXPECT_EQ(entries[3].at("file"), "fluid_3.vtu");
  EXPECT_EQ(entries[4].at("file"), "fluid_4.vtu");
  EXPECT_EQ(entries[5].at("file"), "fluid_5.vtu");
}

TEST_F(PvdCollectionTest, EveryAddRewritesTheWholeFile) {
  const fs::path file = folder_ / "fluid.pvd";
  engine::PvdCollection collection(file);
  EXPECT_FALSE(fs::exists(file)) << "nothing is written before the first dataset";
  for (int step = 0; step < 4; ++step) {
    collection.add(0.5 * step, "fluid_" + std::to_string(step) + ".vtu");
    const std::string text = read_text(file);
    const std::vector<Attributes> entries = datasets(text);
    ASSERT_EQ(entries.size(), static_cast<std::size_t>(step + 1));
    EXPECT_EQ(entries.back().at("file"), "fluid_" + std::to_string(step) + ".vtu");
    // Well formed at every moment: one root, one collection, closed.
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0), 0u);
    EXPECT_TRUE(text.ends_with("  </Collection>\n</VTKFile>\n"));
  }
}

TEST_F(PvdCollectionTest, ExistingCollectionStartsEmpty) {
  const fs::path file = folder_ / "fluid.pvd";
  {
    engine::PvdCollection previous_run(file);
    previous_run.add(0.0, "old_0.vtu");
    previous_run.add(1.0, "old_1.vtu");
  }
  engine::PvdCollection resumed(file);
  resumed.add(2.0, "new_2.vtu");
  const std::vector<Attributes> entries = datasets(read_text(file));
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].at("file"), "new_2.vtu");
}

TEST_F(PvdCollectionTest, RejectsNonFiniteTimesAndNegativeParts) {
  const fs::path file = folder_ / "fluid.pvd";
  engine::PvdCollection collection(file);
  collection.add(0.0, "a.vtu");
  EXPECT_THROW(collection.add(std::numeric_limits<double>::quiet_NaN(), "b.vtu"), engine::InvalidInput);
  EXPECT_THROW(collection.add(std::numeric_limits<double>::infinity(), "b.vtu"), engine::InvalidInput);
  EXPECT_THROW(collection.add(1.0, "b.vtu", -1), engine::InvalidInput);
  EXPECT_EQ(datasets(read_text(file)).size(), 1u);
}

TEST_F(PvdCollectionTest, EscapesFileNames) {
  const fs::path file = folder_ / "fluid.pvd";
  engine::PvdCollection collection(file);
  collection.add(0.0, "a&b.vtu");
  EXPECT_EQ(datasets(read_text(file)).at(0).at("file"), "a&amp;b.vtu");
}

}  // namespace
