#include "SvgPlot.h"

#include <cmath>
#include <cstdio>

namespace glossa::tools {

namespace {

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

std::string tickText(double v, double step) {
    char b[32];
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(b, sizeof b, "%.*f", decimals, std::abs(v) < 1e-12 * step ? 0.0 : v);
    return b;
}

std::string pointsAttribute(const Axes& a, const Points& p) {
    std::string s;
    for (const auto& q : p) s += num(a.px(q[0])) + "," + num(a.py(q[1])) + " ";
    return s;
}

std::string titleElement(std::string_view t) { return t.empty() ? "" : "<title>" + escapeXml(t) + "</title>"; }

}  // namespace

void Range::include(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
}

Range Range::padded(double f) const { return {lo - f * (hi - lo), hi + f * (hi - lo)}; }

std::vector<double> niceTicks(Range r, int count) {
    const double raw = (r.hi - r.lo) / std::max(1, count);
    if (!(raw > 0) || !std::isfinite(raw)) return {r.lo};
    const double mag = std::pow(10, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    std::vector<double> t;
    for (double v = std::ceil(r.lo / step - 1e-9) * step; v <= r.hi + 1e-9 * step; v += step) t.push_back(v);
    return t;
}

std::string escapeXml(std::string_view s) {
    std::string o;
    for (char c : s) switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            default:
                o += c;
        }
    return o;
}

std::string strokeAttributes(const Stroke& s) {
    std::string a = " stroke=\"" + s.colour + "\" stroke-width=\"" + num(s.width_px) + "\"";
    if (!s.dash.empty()) a += " stroke-dasharray=\"" + s.dash + "\"";
    if (s.opacity < 1) a += " stroke-opacity=\"" + num(s.opacity) + "\"";
    return a;
}

SvgDocument::SvgDocument(double w, double h, const std::string& title) : width_px(w), height_px(h), title_(title) {}

void SvgDocument::text(double x, double y, std::string_view s, double size, const char* anchor,
                       const std::string& colour, double rotate_deg) {
    body_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"" << num(size)
          << "\" text-anchor=\"" << anchor << "\" fill=\"" << colour << "\"";
    if (rotate_deg != 0) body_ << " transform=\"rotate(" << num(rotate_deg) << " " << num(x) << " " << num(y) << ")\"";
    body_ << ">" << escapeXml(s) << "</text>\n";
}

std::string SvgDocument::str() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
           "xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"" +
           num(width_px) + "\" height=\"" + num(height_px) + "\" viewBox=\"0 0 " + num(width_px) + " " +
           num(height_px) + "\">\n<title>" + escapeXml(title_) + "</title>\n<rect width=\"" + num(width_px) +
           "\" height=\"" + num(height_px) + "\" fill=\"white\"/>\n" + body_.str() + "</svg>\n";
}

Axes::Axes(SvgDocument& doc, double left, double top, double width, double height, Range x, Range y)
    : doc_(doc), left_(left), top_(top), width_(width), height_(height), x_(x), y_(y), clip_(doc.nextId("clip")) {
    doc_.raw("<clipPath id=\"" + clip_ + "\"><rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" +
             num(width) + "\" height=\"" + num(height) + "\"/></clipPath>");
}

void Axes::equalAspect(Range& x, Range& y, double width_px, double height_px) {
    const double sx = (x.hi - x.lo) / width_px, sy = (y.hi - y.lo) / height_px;  // data units per pixel
    if (sx > sy) {
        const double extra = (sx * height_px - (y.hi - y.lo)) / 2;
        y = {y.lo - extra, y.hi + extra};
    } else {
        const double extra = (sy * width_px - (x.hi - x.lo)) / 2;
        x = {x.lo - extra, x.hi + extra};
    }
}

void Axes::line(const Points& p, const Stroke& s, std::string_view title) {
    doc_.raw("<polyline fill=\"none\"" + strokeAttributes(s) + " stroke-linejoin=\"round\"" + clipped() + " points=\"" +
             pointsAttribute(*this, p) + "\">" + titleElement(title) + "</polyline>");
}

void Axes::polygon(const Points& p, const std::string& fill, const Stroke& s, std::string_view title) {
    doc_.raw("<polygon fill=\"" + fill + "\"" + strokeAttributes(s) + clipped() + " points=\"" +
             pointsAttribute(*this, p) + "\">" + titleElement(title) + "</polygon>");
}

void Axes::circle(double x, double y, double r, const std::string& fill, std::string_view title) {
    doc_.raw("<circle cx=\"" + num(px(x)) + "\" cy=\"" + num(py(y)) + "\" r=\"" + num(r) + "\" fill=\"" + fill + "\"" +
             clipped() + ">" + titleElement(title) + "</circle>");
}

void Axes::rect(double x0, double y0, double x1, double y1, const std::string& fill, double opacity) {
    doc_.raw("<rect x=\"" + num(std::min(px(x0), px(x1))) + "\" y=\"" + num(std::min(py(y0), py(y1))) + "\" width=\"" +
             num(std::abs(px(x1) - px(x0))) + "\" height=\"" + num(std::abs(py(y1) - py(y0))) + "\" fill=\"" + fill +
             "\" fill-opacity=\"" + num(opacity) + "\"" + clipped() + "/>");
}

void Axes::label(double x, double y, std::string_view s, double size, const char* anchor, const std::string& colour) {
    doc_.text(px(x), py(y), s, size, anchor, colour);
}

void Axes::image(const std::string& uri, Range x, Range y) {
    doc_.raw("<image x=\"" + num(px(x.lo)) + "\" y=\"" + num(py(y.hi)) + "\" width=\"" + num(px(x.hi) - px(x.lo)) +
             "\" height=\"" + num(py(y.lo) - py(y.hi)) + "\" preserveAspectRatio=\"none\"" + clipped() +
             " xlink:href=\"" + uri + "\"/>");
}

void Axes::axes(std::string_view x_label, std::string_view y_label, bool y_ticks) {
    doc_.raw("<rect x=\"" + num(left_) + "\" y=\"" + num(top_) + "\" width=\"" + num(width_) + "\" height=\"" +
             num(height_) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>");
    const auto xt = niceTicks(x_, std::max(2, static_cast<int>(width_ / 70)));
    const auto yt = y_ticks ? niceTicks(y_, std::max(2, static_cast<int>(height_ / 45))) : std::vector<double>{};
    const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
    const double bottom = top_ + height_;
    for (double v : xt) {
        doc_.raw("<line x1=\"" + num(px(v)) + "\" y1=\"" + num(bottom) + "\" x2=\"" + num(px(v)) + "\" y2=\"" +
                 num(bottom + 5) + "\" stroke=\"black\"/>");
        doc_.text(px(v), bottom + 17, tickText(v, xs), 10, "middle");
    }
    for (double v : yt) {
        doc_.raw("<line x1=\"" + num(left_ - 5) + "\" y1=\"" + num(py(v)) + "\" x2=\"" + num(left_) + "\" y2=\"" +
                 num(py(v)) + "\" stroke=\"black\"/>");
        doc_.text(left_ - 8, py(v) + 3.5, tickText(v, ys), 10, "end");
    }
    doc_.text(left_ + width_ / 2, bottom + 33, x_label, 11, "middle");
    doc_.text(left_ - 42, top_ + height_ / 2, y_label, 11, "middle", "black", -90);
}

void Axes::title(std::string_view s) { doc_.text(left_ + width_ / 2, top_ - 8, s, 12, "middle"); }

double Axes::legendWidth(const std::vector<LegendEntry>& entries) {
    size_t longest = 0;
    for (const auto& e : entries) longest = std::max(longest, e.label.size());
    return 34 + 5.6 * longest;
}

void Axes::legend(const std::vector<LegendEntry>& entries, Place place) {
    const double w = legendWidth(entries), h = 6 + 15.0 * entries.size();
    const double x0 = place == Place::inside_right  ? left_ + width_ - w - 6
                      : place == Place::inside_left ? left_ + 6
                      : place == Place::below       ? left_
                                                    : left_ + width_ + 10;
    const double y0 = place == Place::outside_right ? top_ : place == Place::below ? top_ + height_ + 45 : top_ + 6;
    doc_.raw("<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
             "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#888\" stroke-width=\"0.5\"/>");
    for (size_t i = 0; i < entries.size(); ++i) {
        const double y = y0 + 13 + 15.0 * i;
        const auto& e = entries[i];
        if (e.marker)
            doc_.raw("<circle cx=\"" + num(x0 + 15) + "\" cy=\"" + num(y - 3.5) + "\" r=\"3\" fill=\"" +
                     e.stroke.colour + "\"/>");
        else
            doc_.raw("<line x1=\"" + num(x0 + 5) + "\" y1=\"" + num(y - 3.5) + "\" x2=\"" + num(x0 + 25) + "\" y2=\"" +
                     num(y - 3.5) + "\"" + strokeAttributes(e.stroke) + "/>");
        doc_.text(x0 + 30, y, e.label, 10);
    }
}

void Axes::scaleBar(double length, std::string_view label) {
    const double x0 = left_ + 15, y = top_ + height_ - 15, x1 = x0 + length / (x_.hi - x_.lo) * width_;
    doc_.raw("<line x1=\"" + num(x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y) +
             "\" stroke=\"black\" stroke-width=\"3\"/>");
    doc_.text((x0 + x1) / 2, y - 6, label, 10, "middle");
}

void Axes::colourBar(const std::string& uri, Range values, std::string_view label) {
    const double x0 = left_ + width_ + 12, w = 12;
    doc_.raw("<image x=\"" + num(x0) + "\" y=\"" + num(top_) + "\" width=\"" + num(w) + "\" height=\"" + num(height_) +
             "\" preserveAspectRatio=\"none\" xlink:href=\"" + uri + "\"/>");
    doc_.raw("<rect x=\"" + num(x0) + "\" y=\"" + num(top_) + "\" width=\"" + num(w) + "\" height=\"" + num(height_) +
             "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.5\"/>");
    const auto t = niceTicks(values, 5);
    const double step = t.size() > 1 ? t[1] - t[0] : 1;
    for (double v : t) {
        const double y = top_ + (values.hi - v) / (values.hi - values.lo) * height_;
        doc_.raw("<line x1=\"" + num(x0 + w) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x0 + w + 4) + "\" y2=\"" +
                 num(y) + "\" stroke=\"black\"/>");
        doc_.text(x0 + w + 6, y + 3.5, tickText(v, step), 10);
    }
    doc_.text(x0 + w + 44, top_ + height_ / 2, label, 11, "middle", "black", -90);
}

}  // namespace glossa::tools
