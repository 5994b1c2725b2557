#pragma once
// Gmsh keeps one global model per process: one session per mesh, finalised on every exit path,
// and one session at a time (a process-wide lock, so threads that mesh take turns).
#include <gmsh.h>

#include <exception>
#include <functional>
#include <mutex>
#include <string>

#include "engine/common/errors.hpp"

namespace engine {

class GmshSession {
 public:
  GmshSession() : lock_(mutex()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 0);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
};

// Meshes the session's synchronised model in 2D with the cell sizes of `size(x, y)` alone (none
// from points, curvature or the boundary), at most `max_size`, with Gmsh's Mesh.Algorithm
// `algorithm`. A Gmsh failure becomes a MeshError naming `what`.
inline void generate_2d(const std::function<double(double, double)>& size, double max_size, int algorithm,
                        const std::string& what) {
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.Algorithm", algorithm);
  gmsh::option::setNumber("Mesh.MeshSizeMax", max_size);
  gmsh::model::mesh::setSizeCallback([&](int, int, double x, double y, double) { return size(x, y); });
  try {
    gmsh::model::mesh::generate(2);
  } catch (const std::exception& e) {
    throw MeshError("Gmsh failed to mesh " + what + ": " + e.what());
  } catch (...) {
    throw MeshError("Gmsh failed to mesh " + what);
  }
}

}  // namespace engine
