#pragma once
// Reader for Gmsh .msh files, format 4 (4.0 and 4.1) ASCII: 3-node triangles (element type 2)
// make the mesh, 2-node lines (type 1) that belong to a named physical curve make the tagged
// boundary edges; the physical names become Mesh::tag_names.
#include <filesystem>
#include <istream>

#include "engine/mesh/mesh.hpp"

namespace engine {

// Throws MeshError naming the file, the line and what is wrong (unsupported version, binary
// file, unknown node, missing section, untagged boundary edge, ...).
Mesh read_gmsh(const std::filesystem::path& file);
Mesh read_gmsh(std::istream& in, const std::string& source_name = "<stream>");

}  // namespace engine
