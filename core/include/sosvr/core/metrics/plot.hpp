#pragma once
// A small plotting module for the figures the tools write (speed/accuracy, viewing-volume lean, study statistics):
// panels of scatter/line series or bars, written as SVG (vector, for papers) or PNG (through OpenImageIO, text in
// DejaVu Sans). Chosen by the file extension.
#include <filesystem>
#include <string>
#include <vector>

namespace sosvr {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool line = false;     ///< connect the points in order
  bool markers = true;
};

struct PlotBar {
  std::string label;
  double value = 0.0;
  double error = 0.0;  ///< half-length of an error whisker (0: none)
};

/// One set of axes: series (scatter/line) or bars (when `bars` is non-empty).
struct PlotPanel {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  std::vector<PlotBar> bars;
  std::string barColor = "#ff7f0e";
  bool logX = false;
};

/// Panels side by side.
struct Figure {
  std::vector<PlotPanel> panels;
  int panelWidth = 520;
  int panelHeight = 400;
};

/// Writes `.svg` or `.png`; throws sosvr::Error for another extension or a failed write.
void writeFigure(const std::filesystem::path& path, const Figure& figure);
/// Throws writeFigure's error for a path it would refuse by its extension (checked before the work that plots).
void requirePlotFormat(const std::filesystem::path& path);

}  // namespace sosvr
