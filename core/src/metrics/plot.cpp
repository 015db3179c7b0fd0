#include "sosvr/core/metrics/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "fonts.hpp"

namespace sosvr {

namespace {

constexpr const char* kFont = kSansFont;

// Drawing primitives both back ends provide, in pixel coordinates with y down.
class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void line(double x0, double y0, double x1, double y1, const std::string& color, double width) = 0;
  virtual void rect(double x0, double y0, double x1, double y1, const std::string& color) = 0;
  virtual void dot(double x, double y, double r, const std::string& color) = 0;
  /// anchor: 0 left, 1 centre, 2 right
  virtual void text(double x, double y, const std::string& s, int size, int anchor, bool vertical = false) = 0;
};

class SvgCanvas : public Canvas {
 public:
  SvgCanvas(int w, int h) {
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
            "\" font-family=\"DejaVu Sans, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  }
  void line(double x0, double y0, double x1, double y1, const std::string& c, double w) override {
    char b[256];
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n", x0, y0, x1, y1, c.c_str(), w);
    out_ += b;
  }
  void rect(double x0, double y0, double x1, double y1, const std::string& c) override {
    char b[256];
    std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>\n", std::min(x0, x1),
                  std::min(y0, y1), std::abs(x1 - x0), std::abs(y1 - y0), c.c_str());
    out_ += b;
  }
  void dot(double x, double y, double r, const std::string& c) override {
    char b[160];
    std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\"/>\n", x, y, r, c.c_str());
    out_ += b;
  }
  void text(double x, double y, const std::string& s, int size, int anchor, bool vertical) override {
    static const char* anchors[] = {"start", "middle", "end"};
    std::string escaped;
    for (char ch : s) escaped += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    char b[160];
    std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%d\" text-anchor=\"%s\"%s>", x, y, size, anchors[anchor],
                  vertical ? (" transform=\"rotate(-90 " + std::to_string(x) + " " + std::to_string(y) + ")\"").c_str() : "");
    out_ += b + escaped + "</text>\n";
  }
  std::string finish() { return out_ + "</svg>\n"; }

 private:
  std::string out_;
};

std::vector<float> rgbOf(const std::string& hex) {
  unsigned v = 0;
  std::sscanf(hex.c_str() + 1, "%x", &v);
  return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f};
}

class RasterCanvas : public Canvas {
 public:
  RasterCanvas(int w, int h) : image_(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)) {
    OIIO::ImageBufAlgo::fill(image_, {1.0f, 1.0f, 1.0f});
  }
  void line(double x0, double y0, double x1, double y1, const std::string& c, double w) override {
    const int n = std::max(1, static_cast<int>(std::lround(w)));
    for (int o = 0; o < n; ++o) {
      const int dx = std::abs(x1 - x0) < std::abs(y1 - y0) ? o - n / 2 : 0, dy = dx == 0 ? o - n / 2 : 0;
      OIIO::ImageBufAlgo::render_line(image_, static_cast<int>(x0) + dx, static_cast<int>(y0) + dy, static_cast<int>(x1) + dx,
                                      static_cast<int>(y1) + dy, rgbOf(c));
    }
  }
  void rect(double x0, double y0, double x1, double y1, const std::string& c) override {
    OIIO::ImageBufAlgo::render_box(image_, static_cast<int>(std::min(x0, x1)), static_cast<int>(std::min(y0, y1)),
                                   static_cast<int>(std::max(x0, x1)), static_cast<int>(std::max(y0, y1)), rgbOf(c), true);
  }
  void dot(double x, double y, double r, const std::string& c) override { rect(x - r, y - r, x + r, y + r, c); }
  void text(double x, double y, const std::string& s, int size, int anchor, bool vertical) override {
    if (vertical) {  // rotated text: draw into a strip, rotate by 90°, paste
      OIIO::ImageBuf strip(OIIO::ImageSpec(static_cast<int>(s.size()) * size, size * 2, 3, OIIO::TypeDesc::FLOAT));
      OIIO::ImageBufAlgo::fill(strip, {1.0f, 1.0f, 1.0f});
      OIIO::ImageBufAlgo::render_text(strip, strip.spec().width / 2, size * 3 / 2, s, size, kFont, {0.0f, 0.0f, 0.0f},
                                      OIIO::ImageBufAlgo::TextAlignX::Center);
      OIIO::ImageBuf rotated = OIIO::ImageBufAlgo::rotate270(strip);
      OIIO::ImageBufAlgo::paste(image_, static_cast<int>(x) - size, static_cast<int>(y) - rotated.spec().height / 2, 0, 0, rotated);
      return;
    }
    using A = OIIO::ImageBufAlgo::TextAlignX;
    OIIO::ImageBufAlgo::render_text(image_, static_cast<int>(x), static_cast<int>(y), s, size, kFont, {0.0f, 0.0f, 0.0f},
                                    anchor == 0 ? A::Left : anchor == 1 ? A::Center : A::Right);
  }
  void write(const std::filesystem::path& path) {
    if (!image_.write(path.string())) throw Error(path.string() + ": cannot write plot: " + image_.geterror());
  }

 private:
  OIIO::ImageBuf image_;
};

// Ticks at 1, 2 or 5 × 10^k, about five per axis.
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / magnitude < 2 ? magnitude : raw / magnitude < 5 ? 2 * magnitude : 5 * magnitude;
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) out.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
  return out;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

void drawPanel(Canvas& c, const PlotPanel& p, double ox, double w, double h) {
  const double left = ox + 70, right = ox + w - 20, top = 40, bottom = h - 55;
  c.text(ox + w / 2, 24, p.title, 15, 1);
  c.text(ox + w / 2, h - 12, p.xLabel, 13, 1);
  c.text(ox + 18, (top + bottom) / 2, p.yLabel, 13, 1, true);
  c.line(left, bottom, right, bottom, "#000000", 1);
  c.line(left, top, left, bottom, "#000000", 1);
  if (!p.bars.empty()) {
    // Bars from zero, which may lie inside the range (negative scores).
    double hi = 0.0, lo = 0.0;
    for (const auto& b : p.bars) hi = std::max(hi, b.value + b.error), lo = std::min(lo, b.value - b.error);
    if (hi - lo <= 0.0) hi = 1.0;
    const double pad = 0.1 * (hi - lo);
    hi = hi > 0 ? hi + pad : hi, lo = lo < 0 ? lo - pad : lo;
    auto by = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
    for (double t : ticks(lo, hi)) {
      c.line(left - 4, by(t), left, by(t), "#000000", 1);
      c.text(left - 7, by(t) + 4, number(t), 11, 2);
    }
    c.line(left, by(0.0), right, by(0.0), "#000000", 1);
    const double slot = (right - left) / p.bars.size();
    for (size_t i = 0; i < p.bars.size(); ++i) {
      const PlotBar& b = p.bars[i];
      const double x0 = left + slot * (i + 0.2), x1 = left + slot * (i + 0.8), xm = 0.5 * (x0 + x1);
      c.rect(x0, by(0.0), x1, by(b.value), p.barColor);
      if (b.error > 0.0) {
        c.line(xm, by(b.value - b.error), xm, by(b.value + b.error), "#000000", 1);
        c.line(xm - 4, by(b.value + b.error), xm + 4, by(b.value + b.error), "#000000", 1);
        c.line(xm - 4, by(b.value - b.error), xm + 4, by(b.value - b.error), "#000000", 1);
      }
      c.text(xm, bottom + 16, b.label, p.bars.size() > 12 ? 8 : 11, 1);
      if (p.bars.size() <= 12) c.text(xm, by(std::max(b.value, 0.0) + b.error) - 4, number(std::round(b.value * 100) / 100), 10, 1);
    }
    return;
  }
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  auto tx = [&](double x) { return p.logX ? std::log10(x) : x; };
  for (const auto& s : p.series)
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!p.logX || s.x[i] > 0)) {
        xlo = std::min(xlo, tx(s.x[i])), xhi = std::max(xhi, tx(s.x[i]));
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (xhi - xlo < 1e-12) xlo -= 0.5, xhi += 0.5;
  if (yhi - ylo < 1e-12) ylo -= 0.5, yhi += 0.5;
  const double padX = 0.05 * (xhi - xlo), padY = 0.05 * (yhi - ylo);
  xlo -= padX, xhi += padX, ylo -= padY, yhi += padY;
  auto px = [&](double x) { return left + (tx(x) - xlo) / (xhi - xlo) * (right - left); };
  auto py = [&](double y) { return bottom - (y - ylo) / (yhi - ylo) * (bottom - top); };
  std::vector<double> xticks;
  if (p.logX) {  // 1, 2, 5 × 10^k
    for (int k = static_cast<int>(std::floor(xlo)); k <= static_cast<int>(std::ceil(xhi)); ++k)
      for (double m : {1.0, 2.0, 5.0}) {
        const double t = std::log10(m) + k;
        if (t >= xlo && t <= xhi) xticks.push_back(t);
      }
  } else {
    xticks = ticks(xlo, xhi);
  }
  for (double t : xticks) {
    const double x = left + (t - xlo) / (xhi - xlo) * (right - left);
    c.line(x, bottom, x, bottom + 4, "#000000", 1);
    c.text(x, bottom + 17, p.logX ? number(std::round(std::pow(10.0, t))) : number(t), 11, 1);
  }
  for (double t : ticks(ylo, yhi)) {
    c.line(left - 4, py(t), left, py(t), "#000000", 1);
    c.line(left, py(t), right, py(t), "#e0e0e0", 1);
    c.text(left - 7, py(t) + 4, number(t), 11, 2);
  }
  // Legend in the lower right, where speed/accuracy plots leave room.
  double legendY = bottom - 10 - 16.0 * static_cast<double>(std::count_if(p.series.begin(), p.series.end(), [](const PlotSeries& s) { return !s.label.empty(); }));
  legendY += 16;
  for (const auto& s : p.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (s.line && i > 0 && std::isfinite(s.x[i - 1]) && std::isfinite(s.y[i - 1]))
        c.line(px(s.x[i - 1]), py(s.y[i - 1]), px(s.x[i]), py(s.y[i]), s.color, 2);
      if (s.markers) c.dot(px(s.x[i]), py(s.y[i]), 3.5, s.color);
    }
    if (!s.label.empty()) {
      c.rect(right - 150, legendY - 9, right - 140, legendY + 1, s.color);
      c.text(right - 135, legendY, s.label, 11, 0);
      legendY += 16;
    }
  }
}

}  // namespace

void writeFigure(const std::filesystem::path& path, const Figure& f) {
  const std::string ext = path.extension().string();
  const int width = f.panelWidth * static_cast<int>(std::max<size_t>(1, f.panels.size())), height = f.panelHeight;
  if (ext == ".svg") {
    SvgCanvas canvas(width, height);
    for (size_t i = 0; i < f.panels.size(); ++i) drawPanel(canvas, f.panels[i], static_cast<double>(i) * f.panelWidth, f.panelWidth, height);
    const std::string text = canvas.finish();
    writeFileAtomically(path, [&](const std::filesystem::path& p) {
      std::ofstream out(p, std::ios::binary);
      out << text;
      if (!out) throw Error(path.string() + ": write failed");
    });
  } else if (ext == ".png") {
    RasterCanvas canvas(width, height);
    for (size_t i = 0; i < f.panels.size(); ++i) drawPanel(canvas, f.panels[i], static_cast<double>(i) * f.panelWidth, f.panelWidth, height);
    writeFileAtomically(path, [&](const std::filesystem::path& p) { canvas.write(p); });
  } else {
    requirePlotFormat(path);
  }
}

void requirePlotFormat(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext != ".svg" && ext != ".png") throw Error(path.string() + ": plots are written as .svg or .png");
}

}  // namespace sosvr
