#pragma once
// Interpolation of P1 (vertex) fields of a triangle mesh onto an image grid: for every pixel
// centre inside a triangle, the barycentric combination of the three vertex values (the exact
// P1 interpolant, not a nearest-node smear). Pixels outside the mesh are masked out.
#include <opencv2/core.hpp>
#include <vector>

#include "reports/vtk.hpp"

namespace reports {

// World (cm, y up) to pixel (x right, y down). Pixel (c, r) covers [c, c+1) x [r, r+1); its centre
// is at (c + 0.5, r + 0.5).
struct View {
  double x0 = 0;     // world x of the left image edge
  double y_top = 1;  // world y of the top image edge
  double scale = 100;  // pixels per cm
  int width = 0, height = 0;
  cv::Point2d to_pixel(double x, double y) const { return {(x - x0) * scale, (y_top - y) * scale}; }
  cv::Point2d to_world(double px, double py) const { return {x0 + px / scale, y_top - py / scale}; }
};

struct Raster {
  cv::Mat mask;                 // CV_8U, 255 inside the mesh
  std::vector<cv::Mat> values;  // CV_64F, one per input array, NaN outside
};

// `arrays[k]` holds one value per mesh vertex.
Raster rasterise(const TriMesh& mesh, const std::vector<std::vector<double>>& arrays, const View& view);

// Component c of a point field as one value per vertex.
std::vector<double> component(const Field& field, int c);

}  // namespace reports
