// SvgPlot: the one SVG writer of glossa's figures — a document with text, and axes that map data
// to pixels with ticks, numbers and units on every axis, a legend, a scale bar and embedded PNG
// images. Plain SVG 1.1: generic font families only (no fonts fetched from the network), every
// element closed and every text XML-escaped, so the output is well-formed XML that librsvg and
// browsers draw alike.
#pragma once
#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glossa::tools {

using Points = std::vector<std::array<double, 2>>;

struct Range {
    double lo = 0, hi = 1;
    void include(double v);
    Range padded(double fraction) const;  // widened by this fraction of its span at each end
};

// "Nice" ticks (1, 2, 5 × 10^k) inside r, about `count` of them.
std::vector<double> niceTicks(Range r, int count = 6);
std::string escapeXml(std::string_view s);

struct Stroke {
    Stroke(std::string c = "black", double w = 1, std::string d = "", double o = 1)
        : colour(std::move(c)), width_px(w), dash(std::move(d)), opacity(o) {}
    std::string colour;
    double width_px;
    std::string dash;  // SVG stroke-dasharray, "" = solid
    double opacity;
};

struct LegendEntry {
    LegendEntry(std::string l, Stroke s, bool m = false) : label(std::move(l)), stroke(std::move(s)), marker(m) {}
    std::string label;
    Stroke stroke;
    bool marker;  // a dot instead of a line
};

class SvgDocument {
public:
    SvgDocument(double width_px, double height_px, const std::string& title);
    void raw(const std::string& element) { body_ << element << '\n'; }
    void text(double x_px, double y_px, std::string_view s, double size_px = 11, const char* anchor = "start",
              const std::string& colour = "black", double rotate_deg = 0);
    std::string nextId(const char* prefix) { return prefix + std::to_string(++ids_); }
    std::string str() const;
    double width_px, height_px;

private:
    std::ostringstream body_;
    std::string title_;
    int ids_ = 0;
};

class Axes {
public:
    Axes(SvgDocument& doc, double left_px, double top_px, double width_px, double height_px, Range x, Range y);
    // Widens x or y so that one data unit has the same length on both axes (drawings in mm).
    static void equalAspect(Range& x, Range& y, double width_px, double height_px);

    double px(double x) const { return left_ + (x - x_.lo) / (x_.hi - x_.lo) * width_; }
    double py(double y) const { return top_ + (y_.hi - y) / (y_.hi - y_.lo) * height_; }
    const Range& x() const { return x_; }
    const Range& y() const { return y_; }

    void line(const Points& p, const Stroke& s, std::string_view title = "");
    void polygon(const Points& p, const std::string& fill, const Stroke& s, std::string_view title = "");
    void circle(double x, double y, double r_px, const std::string& fill, std::string_view title = "");
    void rect(double x0, double y0, double x1, double y1, const std::string& fill, double opacity = 1);
    void label(double x, double y, std::string_view s, double size_px = 10, const char* anchor = "middle",
               const std::string& colour = "black");
    void image(const std::string& data_uri, Range x, Range y);  // stretched over x × y
    // The frame, ticks with their numbers, and the axis labels (with units); y_ticks = false for
    // a strip without a y scale (segments).
    void axes(std::string_view x_label, std::string_view y_label, bool y_ticks = true);
    void title(std::string_view s);
    enum class Place { inside_right, inside_left, outside_right, below };
    void legend(const std::vector<LegendEntry>& entries, Place place = Place::inside_right);
    static double legendWidth(const std::vector<LegendEntry>& entries);
    void scaleBar(double length, std::string_view label);  // lower left, in data units
    // A vertical colour bar right of the axes for an image's value range.
    void colourBar(const std::string& data_uri, Range values, std::string_view label);

private:
    std::string clipped() const { return " clip-path=\"url(#" + clip_ + ")\""; }
    SvgDocument& doc_;
    double left_, top_, width_, height_;
    Range x_, y_;
    std::string clip_;
};

std::string strokeAttributes(const Stroke& s);

}  // namespace glossa::tools
