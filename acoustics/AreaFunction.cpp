#include "glossa/acoustics/AreaFunction.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "glossa/PiecewiseLinear.h"

namespace glossa::acoustics {

double AreaFunction::totalLength_m() const { return std::accumulate(length_m.begin(), length_m.end(), 0.0); }

double AreaFunction::minArea_m2() const {
    return area_m2.empty() ? std::numeric_limits<double>::infinity()
                           : *std::min_element(area_m2.begin(), area_m2.end());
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
    int k = 0;           // current source section
    double k_start = 0;  // its start position
    for (int i = 0; i < n; ++i) {
        const double a = i * dz, b = (i + 1 == n) ? total : (i + 1) * dz;
        double sum = 0, occluded = std::numeric_limits<double>::infinity();
        while (k < af.sections()) {
            const double k_end = k_start + af.length_m[k];
            const double overlap = std::min(b, k_end) - std::max(a, k_start);
            if (overlap > 0) {
                sum += overlap * af.area_m2[k];
                if (af.area_m2[k] < kOcclusionArea_m2) occluded = std::min(occluded, af.area_m2[k]);
            }
            if (k_end > b) break;  // this source section continues into the next new section
            k_start = k_end;
            ++k;
        }
        out[i] = std::min(sum / (b - a), occluded);
    }
}

double AreaFunctionSequence::maxLength_m() const {
    double m = 0;
    for (const auto& f : frames) m = std::max(m, f.totalLength_m());
    return m;
}

double AreaFunctionSequence::length_m(double t) const {
    if (frames.size() == 1) return frames[0].totalLength_m();
    const PiecewiseLinear p = PiecewiseLinear::at(time_s, t);
    return p.mix(frames[p.lo].totalLength_m(), frames[p.hi].totalLength_m());
}

}  // namespace glossa::acoustics
