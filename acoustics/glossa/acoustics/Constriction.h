// Constriction: the narrowest part of the tract, in series with the glottis. The glottis and the
// narrowest supraglottal section are two orifices under one lung pressure: the flow scales by
// A_c/√(A_c² + A_g²) (Stevens 1998, ch. 2), so voicing and aspiration fade as the tract closes
// instead of pumping a closed cavity. Narrower than the glottis, the constriction also dams the
// voiced flow: the fraction max(0, 1 − A_c/A_g) fills the cavity behind it (fully at an
// occlusion, not at all from A_c = A_g on, so open vowels are unchanged; ClosedTractVoicing).
// With the velopharyngeal port open the air has two ways out past the port, through the mouth
// and through the nose: the outlet is the narrower of the part behind the port and the two
// parallel ways' narrowest sections summed (parallel orifices under one pressure drop add their
// areas), so a nasal consonant's oral closure neither chokes the voice nor counts as occluded.
// The shape is set at control rate; tick() splits each sample's glottal flow.
#pragma once
#include <algorithm>
#include <cmath>

#include "glossa/acoustics/TractAcoustics.h"

namespace glossa::acoustics {

struct ConstrictedFlow {
    double passed_m3_s = 0;    // into the tract
    double dammed_m3_s = 0;    // into the cavity behind the constriction
    double open_fraction = 1;  // the share of the flow the constriction passes
};

class Constriction {
public:
    // `glottal_area_m2` 0: no limitation (the whole flow passes, nothing is dammed).
    explicit Constriction(double glottal_area_m2) : glottal_area_m2_(glottal_area_m2) {}
    void reset() { setShape(nullptr, 0); }

    // The tract's sections (glottis → lips): the narrowest interior section (where turbulence
    // arises; the two end sections are left out) and the outlet, the narrowest section overall or,
    // with a nasal branch at junction `port_junction` (sections before it lie behind the port),
    // the outlet through mouth and nose, `nasal_min_area_m2` being the nose's narrowest section
    // (the port included).
    void setShape(const double* area_m2, int sections, int port_junction = 0, double nasal_min_area_m2 = 0) {
        section_ = 1;
        min_area_m2_ = section_area_m2_ = 0;
        if (sections >= 2) {
            for (int k = 1; k < sections - 1; ++k)
                if (area_m2[k] < area_m2[section_]) section_ = k;
            if (port_junction > 0 && port_junction < sections) {
                const double behind = *std::min_element(area_m2, area_m2 + port_junction);
                const double mouth = *std::min_element(area_m2 + port_junction, area_m2 + sections);
                min_area_m2_ = std::min(behind, mouth + nasal_min_area_m2);
            } else {
                min_area_m2_ = *std::min_element(area_m2, area_m2 + sections);
            }
            section_area_m2_ = area_m2[section_];
        }
        const double Ac = min_area_m2_, Ag = glottal_area_m2_;
        series_ = Ag > 0 ? Ac / std::sqrt(Ac * Ac + Ag * Ag) : 1.0;
        dam_ = Ag > 0 ? std::max(0.0, 1 - Ac / Ag) : 0.0;
    }

    int section() const { return section_; }
    double sectionArea_m2() const { return section_area_m2_; }
    double minArea_m2() const { return min_area_m2_; }  // the outlet
    bool occluded() const { return min_area_m2_ < kOcclusionArea_m2; }

    // Total glottal flow (what passes) and its voiced part (what the cavity fills with).
    ConstrictedFlow tick(const double glottal_total_m3_s, const double glottal_voiced_m3_s) const {
        return {series_ * glottal_total_m3_s, dam_ * glottal_voiced_m3_s, series_};
    }

private:
    double glottal_area_m2_;
    int section_ = 1;
    double min_area_m2_ = 0, section_area_m2_ = 0, series_ = 1, dam_ = 0;
};

}  // namespace glossa::acoustics
