#pragma once
// Degrees of freedom of the P1/P1 fluid: interleaved per vertex, (u_x, u_y, p) of vertex v at
// 3v, 3v+1, 3v+2. Interleaving makes every vertex pair a dense 3x3 block of the matrix, which the
// assembly scatters as contiguous runs (see block_pattern.hpp).
namespace engine::dof {

inline constexpr int per_vertex = 3;
inline constexpr int ux = 0, uy = 1, p = 2;
inline constexpr int index(int vertex, int component) { return per_vertex * vertex + component; }

}  // namespace engine::dof
