// AreaFunction: the vocal tract as a chain of cylindrical sections from the glottis to the lips,
// each with a length and a cross-sectional area (SI inside: metres, square metres), and the
// velopharyngeal port through which the nasal tract (NasalTract.h) branches off it.
// AreaFunctionSequence: such shapes at increasing times; between frames the shape is
// interpolated (see AreaFunctionSequence::sampleUniform), so frames may differ in section count
// and length.
#pragma once
#include <vector>

namespace glossa::acoustics {

// A tract narrower than this counts as closed (0.1 mm²): no frication, a release burst when it
// opens, no vowel formants (glossa render --formants, glossa fit, glossa check's closure).
inline constexpr double kOcclusionArea_m2 = 1e-7;

struct AreaFunction {
    std::vector<double> length_m;  // per section, > 0
    std::vector<double> area_m2;   // per section, >= 0 (0 = occlusion)
    // The velopharyngeal port: its area (0 = closed: the nasal tract is disconnected) and where
    // the nasal tract branches off, as the distance from the glottis along the tract (strictly
    // between 0 and totalLength_m(); only meaningful while the port is open).
    double nasal_port_area_m2 = 0;
    double nasal_port_position_m = 0;

    int sections() const { return static_cast<int>(length_m.size()); }
    double totalLength_m() const;
    double lipArea_m2() const { return area_m2.empty() ? 0.0 : area_m2.back(); }
    double minArea_m2() const;  // the narrowest section (0 when closed; +∞ when empty)
    bool nasalPortOpen() const { return nasal_port_area_m2 > 0; }

    // A uniform tube (tests, examples).
    static AreaFunction uniform(int sections, double section_length_m, double area_m2);
};

// The area of `af` resampled onto `n` equal sections of length totalLength/n: each new section's
// area is the length-weighted mean of the old areas it overlaps (exact for piecewise-constant
// tubes whose boundaries fall on the new grid), except that a new section overlapping an
// occluded old one (area < kOcclusionArea_m2) is occluded too, with the smallest such area: an
// occlusion in series closes the tube however short it is, and averaged away it would open and
// close the waveguide as the closed stretch moves along the grid. out must hold n values. (The
// nasal port is not resampled: it is a point, not a section.)
void resampleUniform(const AreaFunction& af, int n, double* out_area_m2);

struct AreaFunctionSequence {
    std::vector<double> time_s;        // strictly increasing
    std::vector<AreaFunction> frames;  // same size as time_s

    bool empty() const { return frames.empty(); }
    double startTime_s() const { return time_s.front(); }
    double endTime_s() const { return time_s.back(); }
    double maxLength_m() const;
    // Tract length at time t (linear between frames, held outside: PiecewiseLinear).
    double length_m(double t) const;
};

}  // namespace glossa::acoustics
