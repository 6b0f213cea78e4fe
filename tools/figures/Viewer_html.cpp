#include "Viewer_html.h"

#include <cmath>
#include <cstdio>

#include "ViewerAssets.h"  // kViewerHtml, kViewerJs: tools/figures/viewer/, embedded by CMake

namespace glossa::tools {

namespace {

// A number for JSON: finite, 2 decimals (0.01 mm, 0.01 cm², 0.01 s are below what is drawn).
std::string num(double v, const char* fmt = "%.2f") {
    if (!std::isfinite(v)) return "null";
    char b[32];
    std::snprintf(b, sizeof b, fmt, v);
    return b;
}

std::string jsonString(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if (c == '<')
            o += "\\u003c";  // never "</script>" inside the data
        else if (static_cast<unsigned char>(c) >= 0x20)
            o += c;
    }
    return o + "\"";
}

std::string pointsJson(const Points& p) {
    std::string o = "[";
    for (size_t i = 0; i < p.size(); ++i) {
        o += i ? ",[" : "[";
        o += num(p[i][0]);
        o += ',';
        o += num(p[i][1]);
        o += ']';
    }
    return o + "]";
}

std::string framesJson(const ViewerInput& in) {
    std::string t = "[", nodes = "[";
    for (size_t k = 0; k < in.frames->size(); ++k) {
        const auto& f = (*in.frames)[k];
        t += k ? "," : "";
        t += num(f.time_s, "%.4f");
        nodes += k ? ",[" : "[";
        for (size_t n = 0; n < f.x.size(); ++n) {
            nodes += n ? "," : "";
            nodes += num(f.x[n].x() * 1e3);
            nodes += ',';
            nodes += num(f.x[n].y() * 1e3);
        }
        nodes += "]";
    }
    return "{\"t\":" + t + "],\"nodes\":" + nodes + "]}";
}

std::string areasJson(const acoustics::AreaFunctionSequence& seq, double& max_length_cm, double& max_area_cm2) {
    std::string o = "[";
    for (size_t k = 0; k < seq.frames.size(); ++k) {
        const auto& a = seq.frames[k];
        std::string l = "[", v = "[";
        for (int s = 0; s < a.sections(); ++s) {
            l += s ? "," : "";
            l += num(a.length_m[s] * 100, "%.3f");
            v += s ? "," : "";
            v += num(a.area_m2[s] * 1e4, "%.3f");
            max_area_cm2 = std::max(max_area_cm2, a.area_m2[s] * 1e4);
        }
        max_length_cm = std::max(max_length_cm, a.totalLength_m() * 100);
        o += k ? ",{\"l\":" : "{\"l\":";
        o += l;
        o += "],\"a\":";
        o += v;
        o += "]}";
    }
    return o + "]";
}

std::string formantsJson(const ViewerInput& in) {
    std::string t = "[", f = "[";
    for (size_t k = 0; k < in.formants->size(); ++k) {
        t += k ? "," : "";
        t += num((*in.frames)[k].time_s, "%.4f");
        f += k ? ",[" : "[";
        for (size_t i = 0; i < std::min<size_t>(4, (*in.formants)[k].size()); ++i) {
            f += i ? "," : "";
            f += num((*in.formants)[k][i].frequency_hz, "%.0f");
        }
        f += "]";
    }
    return "{\"t\":" + t + "],\"f\":" + f + "]}";
}

void replace(std::string& s, const std::string& key, const std::string& value) {
    for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size()))
        s.replace(p, key.size(), value);
}

}  // namespace

std::string viewerHtml(const ViewerInput& in) {
    const biomech::TongueModel& m = *in.model;
    std::string walls = "[";
    Range x{1e9, -1e9}, y{1e9, -1e9};
    for (const auto& w : tractWalls(m)) {
        walls += walls.size() > 1 ? "," : "";
        walls += pointsJson(w.points_mm);
        for (const auto& p : w.points_mm) x.include(p[0]), y.include(p[1]);
    }
    for (const auto& f : *in.frames)
        for (const auto& p : f.x) x.include(p.x() * 1e3), y.include(p.y() * 1e3);
    std::string quads = "[";
    for (size_t q = 0; q < m.mesh.quads.size(); ++q) {
        const auto& e = m.mesh.quads[q];
        quads += q ? ",[" : "[";
        for (int a = 0; a < 4; ++a) {
            quads += std::to_string(e[a]);
            quads += a < 3 ? "," : "]";
        }
    }
    std::string surface = "[";
    for (int n : biomech::findTongueSurface(m.mesh).contour) {
        surface += surface.size() > 1 ? "," : "";
        surface += std::to_string(n);
    }
    double max_length_cm = 0, max_area_cm2 = 0;
    const std::string areas = areasJson(*in.areas, max_length_cm, max_area_cm2);
    std::string segments = "[";
    for (const auto& s : in.segments) {
        segments += segments.size() > 1 ? ",{\"s\":" : "{\"s\":";
        segments += num(s.start_s, "%.4f");
        segments += ",\"e\":";
        segments += num(s.end_s, "%.4f");
        segments += ",\"l\":";
        segments += jsonString(s.label);
        segments += '}';
    }
    const auto& sg = in.spectrogram;
    const std::string data = "{\"title\":" + jsonString(in.title) + ",\"duration_s\":" + num(in.duration_s, "%.6f") +
                             ",\"extent\":{\"x0\":" + num(x.lo) + ",\"x1\":" + num(x.hi) + ",\"y0\":" + num(y.lo) +
                             ",\"y1\":" + num(y.hi) + "},\"walls\":" + walls + "],\"quads\":" + quads +
                             "],\"surface\":" + surface + "],\"frames\":" + framesJson(in) + ",\"areas\":" + areas +
                             ",\"max_length_cm\":" + num(std::ceil(max_length_cm)) +
                             ",\"max_area_cm2\":" + num(std::ceil(max_area_cm2)) + ",\"spectrogram\":{\"uri\":\"" +
                             pngDataUri(spectrogramImage(sg)) + "\",\"t0\":" + num(sg.t1_s - sg.dt_s / 2, "%.4f") +
                             ",\"t1\":" + num(sg.time_s(sg.frames - 1) + sg.dt_s / 2, "%.4f") +
                             ",\"f_max\":" + num(sg.frequency_hz(sg.bands - 1) + sg.df_hz / 2, "%.0f") +
                             "},\"formants\":" + formantsJson(in) + ",\"segments\":" + segments + "]}";
    std::string html = kViewerHtml;
    replace(html, "@TITLE@", escapeXml(in.title));
    replace(html, "@WAV@", base64(in.wav_bytes));
    replace(html, "@DATA@", data);
    replace(html, "@SCRIPT@", kViewerJs);
    return html;
}

}  // namespace glossa::tools
