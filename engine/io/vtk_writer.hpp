#pragma once
// ParaView output: VTU (unstructured grid) snapshots of the fluid fields, VTP polylines (the
// embedded leaflet) and a PVD collection with time values. The encoding is one and documented in
// docs/results.md: VTK XML, <AppendedData encoding="raw">, header_type="UInt64",
// byte_order="LittleEndian", Float64 data, Int64 connectivity/offsets, UInt8 cell types.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace engine {

// A named field: `components` values per entity (vertex or triangle), entity-major.
// Two-component vectors are written with three components (z = 0) so ParaView treats them as
// vectors (glyphs, stream tracers).
struct FieldView {
  std::string name;
  int components = 1;
  std::span<const double> values;
};

// Writes the mesh with point and cell fields; the file is written atomically.
// Throws InvalidInput if a field's size does not match the mesh, its components are not 1, 2 or 3,
// its name is empty or repeated within point (or cell) data.
void write_vtu(const std::filesystem::path& file, const Mesh& mesh, const std::vector<FieldView>& point_data,
               const std::vector<FieldView>& cell_data = {});

// Writes one open polyline (closed=false) or closed polygon through `points`, with point fields.
// Throws InvalidInput for fewer than 2 points or a field as in write_vtu.
void write_vtp_polyline(const std::filesystem::path& file, std::span<const Point> points, bool closed,
                        const std::vector<FieldView>& point_data = {});

// A .pvd collection. Every add() rewrites the collection file atomically, so it is valid (and
// lists exactly the datasets written so far) at any moment of a run. The collection starts empty
// even if `file` already exists (its old content is replaced at the first add()): a resumed run
// must re-add the datasets it wants listed.
class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path file);
  // `dataset` is stored relative to the collection's folder; `part` separates datasets shown
  // together at one time (0 = fluid, 1 = leaflet). A plain file name is taken as already in the
  // collection's folder; any other path is taken like `file` (absolute, or relative to the
  // working directory) and made relative lexically (symbolic links are not resolved).
  // Throws InvalidInput for a non-finite time or a negative part.
  void add(double time, const std::filesystem::path& dataset, int part = 0);
  // Writes the collection as it stands, possibly empty (add writes it after every entry).
  void write() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  struct Entry {
    double time;
    int part;
    std::string dataset;
  };
  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

}  // namespace engine
