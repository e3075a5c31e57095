#include "core/drawing/line_plot_svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace reebdex {
namespace {

using Layout = LinePlotSvgLayout;

constexpr double kLegendRow = 20;

// Fixed-point with at most two decimals, trailing zeros dropped; independent of the C locale.
std::string number(double v) {
  if (std::abs(v) < 0.005) v = 0;  // no "-0"
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 2);
  std::string s(buffer, ec == std::errc() ? end : buffer);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab, LF and CR are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') {
          out += c;
        }
    }
  }
  return out;
}

std::string hex_rgb(double r, double g, double b) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(std::lround(r * 255)),
                int(std::lround(g * 255)), int(std::lround(b * 255)));
  return buffer;
}

// The Tableau 10 palette, then hues spaced by the golden angle (lightness 0.45, saturation 0.65).
std::string colour(std::size_t index) {
  static const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                         "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];
  if (index < kPaletteSize) return kPalette[index];
  const double hue = std::fmod(double(index - kPaletteSize) * 137.50776405 + 15.0, 360.0) / 60.0;
  const double lightness = 0.45, saturation = 0.65;
  const double chroma = (1 - std::abs(2 * lightness - 1)) * saturation;
  const double x = chroma * (1 - std::abs(std::fmod(hue, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = chroma, g = x;
      break;
    case 1:
      r = x, g = chroma;
      break;
    case 2:
      g = chroma, b = x;
      break;
    case 3:
      g = x, b = chroma;
      break;
    case 4:
      r = x, b = chroma;
      break;
    default:
      r = chroma, b = x;
      break;
  }
  const double m = lightness - chroma / 2;
  return hex_rgb(r + m, g + m, b + m);
}

// Maps plot coordinates to SVG user units.
struct Axes {
  const LinePlot& plot;
  double x(double v) const {
    const double t = (v - plot.x_min) / (plot.x_max - plot.x_min);
    return Layout::left + std::clamp(t, 0.0, 1.0) * Layout::width;
  }
  double y(double v) const {
    const double t = (v - plot.y_min) / (plot.y_max - plot.y_min);
    return Layout::top + (1 - std::clamp(t, 0.0, 1.0)) * Layout::height;
  }
  double x_tick(int t) const { return plot.x_min + (plot.x_max - plot.x_min) * t / plot.ticks; }
  double y_tick(int t) const { return plot.y_min + (plot.y_max - plot.y_min) * t / plot.ticks; }
};

}  // namespace

std::string line_plot_svg(const LinePlot& plot) {
  const Axes axes{plot};
  const int n = std::max(1, plot.ticks);
  const auto& curves = plot.curves;
  const double legend_top = Layout::top + 10;
  const double height =
      std::max(Layout::canvas_height, legend_top + kLegendRow * double(curves.size()) + 10);
  const double right = Layout::left + Layout::width, bottom = Layout::top + Layout::height;
  const std::string w = number(Layout::canvas_width), h = number(height);

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<title>" + xml_escaped(plot.title) + "</title>\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"white\"/>\n";
  svg += "<text x=\"" + number(Layout::left + Layout::width / 2) + "\" y=\"" +
         number(Layout::top - 25) + "\" text-anchor=\"middle\" font-size=\"16\">" +
         xml_escaped(plot.title) + "</text>\n";

  // Grid and ticks.
  svg += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (int t = 1; t < n; ++t) {
    const std::string x = number(axes.x(axes.x_tick(t))), y = number(axes.y(axes.y_tick(t)));
    svg += "<line x1=\"" + x + "\" y1=\"" + number(Layout::top) + "\" x2=\"" + x + "\" y2=\"" +
           number(bottom) + "\"/>\n";
    svg += "<line x1=\"" + number(Layout::left) + "\" y1=\"" + y + "\" x2=\"" + number(right) +
           "\" y2=\"" + y + "\"/>\n";
  }
  svg += "</g>\n";
  svg += "<g stroke=\"black\" stroke-width=\"1\">\n";
  for (int t = 0; t <= n; ++t) {
    const std::string x = number(axes.x(axes.x_tick(t))), y = number(axes.y(axes.y_tick(t)));
    svg += "<line x1=\"" + x + "\" y1=\"" + number(bottom) + "\" x2=\"" + x + "\" y2=\"" +
           number(bottom + 5) + "\"/>\n";
    svg += "<line x1=\"" + number(Layout::left - 5) + "\" y1=\"" + y + "\" x2=\"" +
           number(Layout::left) + "\" y2=\"" + y + "\"/>\n";
  }
  svg += "</g>\n";
  svg += "<rect x=\"" + number(Layout::left) + "\" y=\"" + number(Layout::top) + "\" width=\"" +
         number(Layout::width) + "\" height=\"" + number(Layout::height) +
         "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";
  svg += "<g>\n";
  for (int t = 0; t <= n; ++t) {
    svg += "<text x=\"" + number(axes.x(axes.x_tick(t))) + "\" y=\"" + number(bottom + 18) +
           "\" text-anchor=\"middle\">" + number(axes.x_tick(t)) + "</text>\n";
    svg += "<text x=\"" + number(Layout::left - 8) + "\" y=\"" +
           number(axes.y(axes.y_tick(t)) + 4) + "\" text-anchor=\"end\">" + number(axes.y_tick(t)) +
           "</text>\n";
  }
  svg += "</g>\n";
  svg += "<text x=\"" + number(Layout::left + Layout::width / 2) + "\" y=\"" + number(bottom + 40) +
         "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escaped(plot.x_label) + "</text>\n";
  const std::string px = number(Layout::left - 45), py = number(Layout::top + Layout::height / 2);
  svg += "<text x=\"" + px + "\" y=\"" + py + "\" transform=\"rotate(-90 " + px + " " + py +
         ")\" text-anchor=\"middle\" font-size=\"14\">" + xml_escaped(plot.y_label) + "</text>\n";

  // Curves, then the legend.
  auto stroke = [&](std::size_t c) {
    return curves[c].colour.empty() ? colour(c) : curves[c].colour;
  };
  for (std::size_t c = 0; c < curves.size(); ++c) {
    std::string points;
    for (const auto& [x, y] : curves[c].points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if (!points.empty()) points += ' ';
      points += number(axes.x(x)) + "," + number(axes.y(y));
    }
    svg += "<polyline fill=\"none\" stroke=\"" + stroke(c) +
           "\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"" + points + "\"><title>" +
           xml_escaped(curves[c].name) + "</title></polyline>\n";
  }
  svg += "<g>\n";
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const double y = legend_top + kLegendRow * double(c);
    svg += "<line x1=\"" + number(Layout::legend_left) + "\" y1=\"" + number(y) + "\" x2=\"" +
           number(Layout::legend_left + 24) + "\" y2=\"" + number(y) + "\" stroke=\"" + stroke(c) +
           "\" stroke-width=\"2\"/>\n";
    svg += "<text x=\"" + number(Layout::legend_left + 30) + "\" y=\"" + number(y + 4) + "\">" +
           xml_escaped(curves[c].name) + "</text>\n";
  }
  svg += "</g>\n";
  svg += "</svg>";
  return svg;
}

}  // namespace reebdex
