// Gmsh MSH 4.0/4.1 ASCII reader: the shipped unit square, an inline 4.0 file, and malformed
// files whose errors must name the file and the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/mesh/gmsh_reader.hpp"

namespace engine {
namespace {

const std::string unit_square_file = std::string(AVS_TEST_DATA_DIR) + "/unit_square_4_1.msh";

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto position = text.find(from);
  EXPECT_NE(position, std::string::npos) << from;
  return position == std::string::npos ? text : text.replace(position, from.size(), to);
}

// 1-based line of the first occurrence of `fragment` in `text`.
int line_of(const std::string& text, const std::string& fragment) {
  const auto position = text.find(fragment);
  EXPECT_NE(position, std::string::npos) << fragment;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + position, '\n'));
}

Mesh read_text(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_gmsh(in, name);
}

// Expects reading `text` to throw MeshError with "name:line:" and `fragment` in the message.
void expect_mesh_error(const std::string& text, const std::string& name, int line,
                       const std::string& fragment) {
  try {
    read_text(text, name);
    ADD_FAILURE() << name << " was read without error";
  } catch (const MeshError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(name + ":" + std::to_string(line) + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

double total_area(const Mesh& mesh) {
  double area = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) area += mesh.area(t);
  return area;
}

double boundary_length(const Mesh& mesh, const std::string& name) {
  double length = 0.0;
  for (const auto& edge : mesh.boundary_edges) {
    if (edge.tag == mesh.tag(name))
      length += (mesh.vertices[edge.v[1]] - mesh.vertices[edge.v[0]]).norm();
  }
  return length;
}

TEST(GmshReader, ShippedUnitSquareLoads) {
  const Mesh mesh = read_gmsh(unit_square_file);
  EXPECT_EQ(mesh.num_vertices(), 5);
  EXPECT_EQ(mesh.num_triangles(), 4);
  EXPECT_EQ(mesh.boundary_edges.size(), 4u);
  // Sorted by physical tag (inlet 1 ... axis 4); the surface group "fluid" is not a boundary tag.
  EXPECT_EQ(mesh.tag_names, (std::vector<std::string>{"inlet", "outlet", "wall", "axis"}));
  // Coordinates 0, 0.5 and 1 are exact in binary: area and lengths exact up to rounding.
  EXPECT_NEAR(total_area(mesh), 1.0, 1e-15);
  for (int t = 0; t < mesh.num_triangles(); ++t) EXPECT_NEAR(mesh.area(t), 0.25, 1e-15);
  for (const char* name : {"inlet", "outlet", "wall", "axis"})
    EXPECT_NEAR(boundary_length(mesh, name), 1.0, 1e-15);
  for (int v : mesh.boundary_vertices(mesh.tag("inlet"))) EXPECT_EQ(mesh.vertices[v].x(), 0.0);
  for (int v : mesh.boundary_vertices(mesh.tag("wall"))) EXPECT_EQ(mesh.vertices[v].y(), 1.0);
  EXPECT_NO_THROW(validate(mesh));
}

TEST(GmshReader, NodeNumberingIsCompactInFileOrder) {
  const Mesh mesh = read_gmsh(unit_square_file);
  // Node tags 1, 2, 3, 4, 10 become vertices 0..4; the centre (tag 10) is the last one.
  EXPECT_EQ(mesh.vertices[4], Point(0.5, 0.5));
  EXPECT_EQ(mesh.vertices[2], Point(1.0, 1.0));
}

// A 2 x 1 rectangle in MSH 4.0, with non-contiguous node tags, a parametric node on the axis
// curve, one clockwise triangle and one reversed line.
const std::string rectangle_4_0 = R"($MeshFormat
4 0 8
$EndMeshFormat
$PhysicalNames
4
1 11 "inlet"
1 12 "outlet"
1 13 "wall"
1 14 "axis"
$EndPhysicalNames
$Entities
4 4 1 0
1 0 0 0 0 0 0 0
2 2 0 0 2 0 0 0
3 2 1 0 2 1 0 0
4 0 1 0 0 1 0 0
1 0 0 0 2 0 0 1 14 2 1 -2
2 2 0 0 2 1 0 1 12 2 2 -3
3 0 1 0 2 1 0 1 13 2 3 -4
4 0 0 0 0 1 0 1 11 2 4 -1
1 0 0 0 2 1 0 0 4 1 2 3 4
$EndEntities
$Nodes
5 5
1 0 0 1
100 0 0 0
2 0 0 1
200 2 0 0
3 0 0 1
300 2 1 0
4 0 0 1
400 0 1 0
1 1 1 1
500 1 0 0 0.5
$EndNodes
$Elements
5 8
1 1 1 2
1 100 500
2 500 200
2 1 1 1
3 200 300
3 1 1 1
4 300 400
4 1 1 1
5 100 400
1 2 2 3
6 100 500 400
7 500 400 300
8 500 200 300
$EndElements
)";

TEST(GmshReader, ReadsVersion40) {
  const Mesh mesh = read_text(rectangle_4_0, "rectangle_4_0.msh");
  EXPECT_EQ(mesh.num_vertices(), 5);
  EXPECT_EQ(mesh.num_triangles(), 3);
  EXPECT_EQ(mesh.boundary_edges.size(), 5u);
  EXPECT_EQ(mesh.tag_names, (std::vector<std::string>{"inlet", "outlet", "wall", "axis"}));
  // Integer coordinates: exact up to rounding.
  EXPECT_NEAR(total_area(mesh), 2.0, 1e-15);
  EXPECT_NEAR(boundary_length(mesh, "axis"), 2.0, 1e-15);
  EXPECT_NEAR(boundary_length(mesh, "wall"), 2.0, 1e-15);
  EXPECT_NEAR(boundary_length(mesh, "inlet"), 1.0, 1e-15);
  EXPECT_EQ(mesh.boundary_vertices(mesh.tag("axis")).size(), 3u);
  for (int t = 0; t < mesh.num_triangles(); ++t) EXPECT_GT(mesh.area(t), 0.0);
  EXPECT_NO_THROW(validate(mesh));
}

TEST(GmshReader, SkipsUnknownSections) {
  const std::string text =
      replaced(file_text(unit_square_file), "$EndMeshFormat\n",
               "$EndMeshFormat\n$Comments\nmade by hand $Nodes 7\n$EndComments\n");
  EXPECT_EQ(read_text(text, "commented.msh").num_triangles(), 4);
}

TEST(GmshReader, TruncatedFileNamesTheLastLine) {
  const std::string full = file_text(unit_square_file);
  const std::string text = full.substr(0, full.find("0 3 0 1"));
  const int last_line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  expect_mesh_error(text, "truncated.msh", last_line, "unexpected end of file");
}

TEST(GmshReader, RejectsBinaryFiles) {
  const std::string text = replaced(file_text(unit_square_file), "4.1 0 8", "4.1 1 8");
  expect_mesh_error(text, "binary.msh", 2, "binary");
}

TEST(GmshReader, RejectsOldVersions) {
  const std::string text = replaced(file_text(unit_square_file), "4.1 0 8", "2.2 0 8");
  expect_mesh_error(text, "old.msh", 2, "version 2.2");
}

TEST(GmshReader, RejectsUnknownNodeTag) {
  const std::string text = replaced(file_text(unit_square_file), "5 1 10 2", "5 1 99 2");
  expect_mesh_error(text, "bad_node.msh", line_of(text, "5 1 99 2"), "unknown node tag 99");
}

TEST(GmshReader, RejectsMissingNodes) {
  const std::string full = file_text(unit_square_file);
  const auto begin = full.find("$Nodes"), end = full.find("$Elements");
  const std::string text = full.substr(0, begin) + full.substr(end);
  const int last_line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  expect_mesh_error(text, "no_nodes.msh", last_line, "missing section $Nodes");
}

TEST(GmshReader, RejectsWrongCounts) {
  const std::string text = replaced(file_text(unit_square_file), "5 8 1 8", "5 9 1 8");
  expect_mesh_error(text, "counts.msh", line_of(text, "5 9 1 8"), "announces 9 elements");
}

TEST(GmshReader, RejectsNonNumericTokens) {
  const std::string text = replaced(file_text(unit_square_file), "0.5 0.5 0", "0.5 half 0");
  expect_mesh_error(text, "words.msh", line_of(text, "0.5 half 0"), "found 'half'");
}

TEST(GmshReader, RejectsUntaggedBoundaryEdges) {
  // Curve 4 (the inlet x = 0) loses its physical group.
  const std::string text =
      replaced(file_text(unit_square_file), "4 0 0 0 0 1 0 1 1 2 4 -1", "4 0 0 0 0 1 0 0 2 4 -1");
  expect_mesh_error(text, "untagged.msh", line_of(text, "8 4 1 10"),
                    "untagged boundary edge between (0, 1) and (0, 0)");
}

TEST(GmshReader, RejectsLinesThatAreNotTriangleSides) {
  const std::string text = replaced(file_text(unit_square_file), "2 2 3\n", "2 2 4\n");
  expect_mesh_error(text, "diagonal.msh", line_of(text, "2 2 4\n"), "not a side of any triangle");
}

TEST(GmshReader, MissingFileIsNamed) {
  try {
    read_gmsh(std::filesystem::path("/nonexistent/valve.msh"));
    ADD_FAILURE() << "no error for a missing file";
  } catch (const MeshError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/valve.msh"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace engine
