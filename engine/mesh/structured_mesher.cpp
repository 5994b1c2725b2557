#include "engine/mesh/structured_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/mesh/gmsh_channel.hpp"

namespace engine {

namespace {

// Parameter names used in the error messages of one axis.
struct AxisNames {
  std::string h;       // the nominal spacing
  std::string lower;   // the lower end a of the interval
  std::string upper;   // the upper end b of the interval
  std::string region;  // the graded region
};

// Bound on the intervals of one axis and on the triangles of a mesh: keeps the int indices far
// from overflow and fails at once instead of exhausting the memory.
constexpr double max_cells = 1e8;

void require_positive(double value, const std::string& name) {
  require(std::isfinite(value) && value > 0.0, name, value, "must be positive and finite");
}

void check_region(const GradedRegion& region, const std::string& name) {
  require(std::isfinite(region.begin), name + ".begin", region.begin, "must be finite");
  require(std::isfinite(region.end) && region.end >= region.begin, name + ".end", region.end,
          "must be finite and >= " + name + ".begin = " + to_text(region.begin));
  require(std::isfinite(region.refinement) && region.refinement >= 1.0, name + ".refinement",
          region.refinement, "must be >= 1");
  require_positive(region.transition, name + ".transition");
}

// Piecewise-linear node density 1/h(x): its values at the sorted knots, linear in between.
struct Density {
  std::vector<double> knots;
  std::vector<double> values;
};

// Fraction of the refinement applied at x: 1 inside the region, 0 outside the transition bands,
// linear in between.
double refinement_weight(double x, const GradedRegion& region) {
  if (x < region.begin) return std::max(0.0, 1.0 - (region.begin - x) / region.transition);
  if (x > region.end) return std::max(0.0, 1.0 - (x - region.end) / region.transition);
  return 1.0;
}

Density node_density(double a, double b, double h, const std::optional<GradedRegion>& region) {
  Density density;
  density.knots = {a, b};
  if (region) {
    for (double knot : {region->begin - region->transition, region->begin, region->end,
                        region->end + region->transition}) {
      if (knot > a && knot < b) density.knots.push_back(knot);
    }
  }
  std::sort(density.knots.begin(), density.knots.end());
  density.knots.erase(std::unique(density.knots.begin(), density.knots.end()), density.knots.end());
  for (double x : density.knots) {
    const double extra = region ? (region->refinement - 1.0) * refinement_weight(x, *region) : 0.0;
    density.values.push_back((1.0 + extra) / h);
  }
  return density;
}

// The integral of the density from the first knot to each knot (exact: trapezoids).
std::vector<double> cumulative_integral(const Density& density) {
  std::vector<double> cumulative(density.knots.size(), 0.0);
  for (std::size_t k = 1; k < density.knots.size(); ++k) {
    cumulative[k] = cumulative[k - 1] + 0.5 * (density.values[k - 1] + density.values[k]) *
                                            (density.knots[k] - density.knots[k - 1]);
  }
  return cumulative;
}

// The x where the cumulative integral reaches `target`, solving the quadratic of the linear
// density on the knot interval that holds it.
double invert_cumulative(const Density& density, const std::vector<double>& cumulative,
                         double target) {
  const auto upper = std::upper_bound(cumulative.begin() + 1, cumulative.end() - 1, target);
  const auto k = static_cast<std::size_t>(upper - cumulative.begin()) - 1;
  const double width = density.knots[k + 1] - density.knots[k];
  const double start = density.values[k];
  const double slope = (density.values[k + 1] - start) / width;
  const double remainder = target - cumulative[k];
  // start*u + slope*u^2/2 = remainder, in the form that stays accurate for slope -> 0.
  const double u =
      2.0 * remainder / (start + std::sqrt(std::max(0.0, start * start + 2.0 * slope * remainder)));
  return std::min(density.knots[k] + u, density.knots[k + 1]);
}

std::vector<double> axis_nodes(double a, double b, double h,
                               const std::optional<GradedRegion>& region, const AxisNames& names) {
  require_positive(h, names.h);
  require(std::isfinite(a), names.lower, a, "must be finite");
  require(std::isfinite(b) && b > a, names.upper, b, "must be finite and exceed " + to_text(a));
  if (region) check_region(*region, names.region);

  const Density density = node_density(a, b, h, region);
  const std::vector<double> cumulative = cumulative_integral(density);
  const double total = cumulative.back();
  require(total <= max_cells, names.h, h,
          "gives more than 1e8 intervals on [" + to_text(a) + ", " + to_text(b) + "]");
  const long intervals = std::max(1L, std::lround(total));

  std::vector<double> nodes(static_cast<std::size_t>(intervals) + 1);
  nodes.front() = a;
  for (long k = 1; k < intervals; ++k) {
    nodes[k] = invert_cumulative(density, cumulative,
                                 total * static_cast<double>(k) / static_cast<double>(intervals));
  }
  nodes.back() = b;
  return nodes;
}

// Tag ids of the four sides of a structured grid.
struct SideTags {
  int left, right, bottom, top;
};

// Structured grid: column i at x[i], node j of a column at y = eta[j] * scale[i]. Vertices are
// numbered column by column: the index bandwidth is then the short (y) side of the channel.
class GridBuilder {
 public:
  GridBuilder(const std::vector<double>& x, const std::vector<double>& eta,
              const std::vector<double>& scale)
      : columns_(static_cast<int>(x.size())), rows_(static_cast<int>(eta.size())) {
    mesh_.vertices.reserve(static_cast<std::size_t>(columns_) * rows_);
    for (int i = 0; i < columns_; ++i) {
      for (int j = 0; j < rows_; ++j) mesh_.vertices.emplace_back(x[i], eta[j] * scale[i]);
    }
  }

  void add_triangles(DiagonalPattern pattern) {
    for (int i = 0; i + 1 < columns_; ++i) {
      for (int j = 0; j + 1 < rows_; ++j) {
        const int lower_left = vertex(i, j), lower_right = vertex(i + 1, j);
        const int upper_left = vertex(i, j + 1), upper_right = vertex(i + 1, j + 1);
        const bool rising = pattern == DiagonalPattern::right || (i + j) % 2 == 0;
        if (rising) {
          mesh_.triangles.push_back({lower_left, lower_right, upper_right});
          mesh_.triangles.push_back({lower_left, upper_right, upper_left});
        } else {
          mesh_.triangles.push_back({lower_left, lower_right, upper_left});
          mesh_.triangles.push_back({lower_right, upper_right, upper_left});
        }
      }
    }
  }

  // Counter-clockwise around the domain: along the bottom to the right, up the right side,
  // back along the top and down the left side.
  void add_boundary(const SideTags& tags, std::vector<std::string> names) {
    const int last_column = columns_ - 1, last_row = rows_ - 1;
    for (int j = 0; j < last_row; ++j) {
      add_edge(vertex(0, j + 1), vertex(0, j), tags.left);
      add_edge(vertex(last_column, j), vertex(last_column, j + 1), tags.right);
    }
    for (int i = 0; i < last_column; ++i) {
      add_edge(vertex(i, 0), vertex(i + 1, 0), tags.bottom);
      add_edge(vertex(i + 1, last_row), vertex(i, last_row), tags.top);
    }
    mesh_.tag_names = std::move(names);
  }

  Mesh finish() {
    validate(mesh_);
    return std::move(mesh_);
  }

 private:
  int vertex(int i, int j) const { return i * rows_ + j; }
  void add_edge(int from, int to, int tag) { mesh_.boundary_edges.push_back({{from, to}, tag}); }

  int columns_, rows_;
  Mesh mesh_;
};

Mesh build_grid(const std::vector<double>& x, const std::vector<double>& eta,
                const std::vector<double>& scale, double h, DiagonalPattern pattern,
                const SideTags& tags, std::vector<std::string> names) {
  require(
      2.0 * static_cast<double>(x.size() - 1) * static_cast<double>(eta.size() - 1) <= max_cells,
      "mesh.h", h, "too small: the mesh would have more than 1e8 triangles");
  GridBuilder builder(x, eta, scale);
  builder.add_triangles(pattern);
  builder.add_boundary(tags, std::move(names));
  return builder.finish();
}

std::vector<double> wall_heights(const ChannelMeshParams& params, const std::vector<double>& x) {
  if (!params.wall_profile) return std::vector<double>(x.size(), params.height);
  std::vector<double> heights;
  heights.reserve(x.size());
  for (double position : x) {
    const double height = params.wall_profile(position);
    if (!(std::isfinite(height) && height > 0.0)) {
      throw InvalidInput("mesh.wall_profile", to_text(height),
                         "y_wall(x = " + to_text(position) + ") must be positive and finite");
    }
    heights.push_back(height);
  }
  return heights;
}

}  // namespace

std::vector<double> graded_nodes(double a, double b, double h,
                                 const std::optional<GradedRegion>& region) {
  return axis_nodes(a, b, h, region,
                    {"mesh.h", "graded_nodes.a", "graded_nodes.b", "graded_region"});
}

Mesh make_half_channel(const ChannelMeshParams& params) {
  if (params.leaflet_region) return make_gmsh_channel(params);
  require_positive(params.length, "mesh.length");
  require_positive(params.height, "mesh.height");
  require_positive(params.h, "mesh.h");
  require(params.h <= params.length, "mesh.h", params.h,
          "must not exceed mesh.length = " + to_text(params.length));
  const std::vector<double> x =
      axis_nodes(0.0, params.length, params.h, params.x_refinement,
                 {"mesh.h", "mesh.x0", "mesh.length", "mesh.x_refinement"});
  const std::vector<double> wall = wall_heights(params, x);
  // Reference height H_ref: the largest wall height over the columns (`height` for a flat wall),
  // so the cells are about h high where the channel is widest (the sinus) and proportionally
  // shorter where it is narrower; eta is spaced h / H_ref on [0, 1].
  const double reference_height = *std::max_element(wall.begin(), wall.end());
  require(params.h <= reference_height, "mesh.h", params.h,
          "must not exceed the channel height " + to_text(reference_height));
  const std::vector<double> eta =
      axis_nodes(0.0, 1.0, params.h / reference_height, params.y_refinement,
                 {"mesh.h", "mesh.y0", "mesh.height", "mesh.y_refinement"});
  return build_grid(x, eta, wall, params.h, params.pattern,
                    {.left = 0, .right = 1, .bottom = 3, .top = 2},
                    {"inlet", "outlet", "wall", "axis"});
}

Mesh make_rectangle(const RectangleMeshParams& params) {
  require(std::isfinite(params.x0), "mesh.x0", params.x0, "must be finite");
  require(std::isfinite(params.y0), "mesh.y0", params.y0, "must be finite");
  require(std::isfinite(params.x1) && params.x1 > params.x0, "mesh.x1", params.x1,
          "must be finite and exceed mesh.x0 = " + to_text(params.x0));
  require(std::isfinite(params.y1) && params.y1 > params.y0, "mesh.y1", params.y1,
          "must be finite and exceed mesh.y0 = " + to_text(params.y0));
  require_positive(params.h, "mesh.h");
  const double shortest_side = std::min(params.x1 - params.x0, params.y1 - params.y0);
  require(params.h <= shortest_side, "mesh.h", params.h,
          "must not exceed the shortest side " + to_text(shortest_side));
  const std::vector<double> x = axis_nodes(params.x0, params.x1, params.h, params.x_refinement,
                                           {"mesh.h", "mesh.x0", "mesh.x1", "mesh.x_refinement"});
  const std::vector<double> y = axis_nodes(params.y0, params.y1, params.h, params.y_refinement,
                                           {"mesh.h", "mesh.y0", "mesh.y1", "mesh.y_refinement"});
  return build_grid(x, y, std::vector<double>(x.size(), 1.0), params.h, params.pattern,
                    {.left = 0, .right = 1, .bottom = 2, .top = 3},
                    {"left", "right", "bottom", "top"});
}

std::function<double(double)> sinus_wall(double x_s, double l_s, double a) {
  require(std::isfinite(x_s), "sinus_wall.x_s", x_s, "must be finite");
  require_positive(l_s, "sinus_wall.l_s");
  require(std::isfinite(a) && a > -1.0, "sinus_wall.a", a,
          "must exceed -1 (the wall would reach the axis)");
  return [x_s, l_s, a](double x) {
    if (x < x_s || x > x_s + l_s) return 1.0;
    const double bulge = std::sin(std::numbers::pi * (x - x_s) / l_s);
    return 1.0 + a * bulge * bulge;
  };
}

}  // namespace engine
