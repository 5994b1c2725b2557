#pragma once
// Reader of the project's own VTK XML files (docs/results.md "VTU", "VTP", "PVD"): raw appended
// binary, UInt64 headers, Float64 data, Int64 connectivity. Not a general VTK reader: it accepts
// exactly the layout the engine writes and throws ReportError naming the file otherwise.
#include <filesystem>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace reports {

struct Field {
  int components = 1;
  std::vector<double> values;  // entity-major: component c of entity i at i*components + c
};

// A triangulated fluid snapshot (VTU).
struct TriMesh {
  std::vector<double> x, y;                // vertex coordinates
  std::vector<std::array<int, 3>> triangles;
  std::map<std::string, Field> point_fields;
  std::map<std::string, Field> cell_fields;
  // The named point field; throws ReportError naming `file` when absent.
  const Field& point_field(const std::string& name, const std::filesystem::path& file) const;
};

// The leaflet polyline (VTP).
struct Polyline {
  std::vector<double> x, y;  // in connectivity order (closed: first point repeated at the end)
  std::map<std::string, Field> point_fields;
};

struct PvdEntry {
  double time = 0;
  int part = 0;  // 0 fluid (VTU), 1 leaflet (VTP)
  std::filesystem::path file;  // resolved against the .pvd's folder
};

TriMesh read_vtu(const std::filesystem::path& file);
Polyline read_vtp(const std::filesystem::path& file);
std::vector<PvdEntry> read_pvd(const std::filesystem::path& file);

}  // namespace reports
