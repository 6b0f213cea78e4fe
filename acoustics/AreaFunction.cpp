#include "glossa/acoustics/AreaFunction.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace glossa::acoustics {

double AreaFunction::totalLength_m() const {
    return std::accumulate(length_m.begin(), length_m.end(), 0.0);
}

double AreaFunction::minArea_m2() const {
    return area_m2.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(area_m2.begin(), area_m2.end());
}

AreaFunction AreaFunction::uniform(int sections, double section_length_m, double area_m2) {
    AreaFunction af;
    af.length_m.assign(sections, section_length_m);
    af.area_m2.assign(sections, area_m2);
    return af;
}

void resampleUniform(const AreaFunction& af, int n, double* out) {
    const double total = af.totalLength_m();
    const double dz = total / n;
    int k = 0;            // current source section
    double k_start = 0;   // its start position
    for (int i = 0; i < n; ++i) {
        const double a = i * dz, b = (i + 1 == n) ? total : (i + 1) * dz;
        double sum = 0;
        while (k < af.sections()) {
            const double k_end = k_start + af.length_m[k];
            const double overlap = std::min(b, k_end) - std::max(a, k_start);
            if (overlap > 0) sum += overlap * af.area_m2[k];
            if (k_end > b) break;  // this source section continues into the next new section
            k_start = k_end;
            ++k;
        }
        out[i] = sum / (b - a);
    }
}

double AreaFunctionSequence::maxLength_m() const {
    double m = 0;
    for (const auto& f : frames) m = std::max(m, f.totalLength_m());
    return m;
}

void AreaFunctionSequence::locate(double t, int& i, double& w) const {
    const int n = static_cast<int>(time_s.size());
    if (n == 1 || t <= time_s.front()) { i = 0; w = 0; return; }
    if (t >= time_s.back()) { i = n - 2; w = 1; return; }
    auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
    i = static_cast<int>(it - time_s.begin()) - 1;
    w = (t - time_s[i]) / (time_s[i + 1] - time_s[i]);
}

double AreaFunctionSequence::length_m(double t) const {
    int i; double w;
    locate(t, i, w);
    if (frames.size() == 1) return frames[0].totalLength_m();
    return (1 - w) * frames[i].totalLength_m() + w * frames[i + 1].totalLength_m();
}

}  // namespace glossa::acoustics
