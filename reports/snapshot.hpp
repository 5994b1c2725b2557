#pragma once
// Field snapshot of a fluid VTU (+ the leaflet VTP): a scalar field (pressure or vorticity) as a
// colour map interpolated from the triangles, a labelled colour bar, velocity arrows on a
// subsampled grid with a legend arrow, the leaflet, the wall, the inlet/outlet and the axis,
// optionally mirrored about the axis y = 0 to show the whole (symmetric) valve.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>

#include "reports/colormap.hpp"
#include "reports/raster.hpp"
#include "reports/vtk.hpp"

namespace reports {

enum class SnapshotField { pressure, vorticity };

struct SnapshotOptions {
  SnapshotField field = SnapshotField::pressure;
  bool mirror = true;   // show y in [-H, H]: pressure and u_x even, u_y and vorticity odd in y
  bool arrows = true;   // velocity arrows
  int width = 1200;
  std::string title;
  std::optional<std::pair<double, double>> range;  // colour range; default symmetric about 0
};

struct Snapshot {
  cv::Mat image;  // CV_8UC3
  View view;      // world -> pixel of the field region, offset by `origin` in the image
  cv::Point origin;
  ColorScale scale;  // the colour scale used
  bool clipped = false;  // the colour range clips the field (vorticity peaks)
  cv::Point2d to_image(double x, double y) const {
    const cv::Point2d p = view.to_pixel(x, y);
    return {p.x + origin.x, p.y + origin.y};
  }
};

// Needs point fields "pressure" or "vorticity" (scalar) and "velocity" (3 components) when arrows
// are on. `leaflet` may be null. Throws ReportError (naming `file`) when a field is missing.
Snapshot render_snapshot(const TriMesh& mesh, const Polyline* leaflet, const SnapshotOptions& options,
                         const std::filesystem::path& file = {});

}  // namespace reports
