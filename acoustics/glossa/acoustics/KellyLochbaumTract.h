// KellyLochbaumTract: the vocal tract as N equal cylindrical sections in a Kelly–Lochbaum
// waveguide with half-sample delays, Δz = c/(2·fs) (Story 1995; acoustics.md). Even and odd
// junctions are updated alternately, so one sample costs one update per junction.
//
// The physics is that of AreaFunction_to_TransferFunction, discretised:
//  - junctions are wave-digital parallel adaptors; each carries the yielding wall of the half
//    sections on either side as a shunt mass–resistance, p = (R_w + s·m_w)/A_wall · U_wall,
//    discretised with the trapezoidal rule (bilinear transform);
//  - viscous and thermal losses become a frequency-independent attenuation per traversal, the
//    chain-matrix loss R'/(2Z)+G'Z/2 evaluated at TractAcoustics::waveguide_loss_reference_hz;
//  - the lips see Flanagan's R‖L radiation load, bilinear-transformed (Titze 2006, acoustics.md);
//  - the glottis is a flow source behind a real reflection (1 = closed).
// Shapes change smoothly: setShape() ramps every coefficient linearly over a block of samples.
// Occlusions (area → 0) are stable: every adaptor is passive and areas are floored.
#pragma once
#include <vector>

#include "glossa/acoustics/TractAcoustics.h"

namespace glossa::acoustics {

class KellyLochbaumTract {
public:
    KellyLochbaumTract(int sections, const TractAcoustics& acoustics);

    int sections() const { return n_; }
    void reset();  // silence: all waves and filter states to zero

    // New target shape: `area_m2` holds sections() areas, each section `section_length_m` long
    // (so the simulation rate is c/(2·section_length)). Coefficients reach it linearly after
    // `ramp_samples` calls to tick(); 0 = at once.
    void setShape(const double* area_m2, double section_length_m, int ramp_samples);
    double sampleRate_hz() const { return fs_; }

    // A pressure source in series at junction j (1..sections()-1) for the next sample (turbulence).
    void addPressureSource(int junction, double pressure_pa) { source_[junction] += pressure_pa; }
    // Volume velocity in section k, m³/s (mean of its two travelling waves' flows).
    double flow(int k) const { return (f_[k] - b_[k]) * cur_.admittance[k]; }

    // One sample: glottal volume velocity in (m³/s), lip volume velocity out (m³/s).
    inline double tick(double glottal_flow_m3_s);
    void tick(const double* glottal_flow, double* lip_flow, int count);

private:
    struct Coefficients {                             // everything that depends on the shape; ramped as one block
        std::vector<double> admittance;               // Y_k = A_k/(ρc), per section
        std::vector<double> attenuation;              // per traversal of one section (half a sample)
        std::vector<double> w_left, w_right, w_hist;  // adaptor weights per junction (1..n-1)
        std::vector<double> wall_g, wall_q;           // trapezoidal wall branch per junction
        double glottis_gain = 0;                      // Z₀(1+r_g)/2
        double lip_b0 = -1, lip_b1 = 0, lip_a1 = 0;   // reflection filter, normalised by a0
        double lip_impedance = 0;                     // ρc/A at the lips
    };
    void computeCoefficients(const double* area_m2, double dz, Coefficients& c) const;
    void stepRamp();
    inline void junction(int j);

    int n_;
    TractAcoustics ac_;
    double fs_ = 0;
    Coefficients cur_, target_, step_;
    int ramp_left_ = 0;
    std::vector<double> f_, b_;       // right- and left-going pressure waves per section
    std::vector<double> wall_state_;  // trapezoidal history J per junction
    std::vector<double> source_;      // series pressure sources per junction, this sample
    double lip_x1_ = 0, lip_y1_ = 0;  // reflection filter memory
};

inline void KellyLochbaumTract::junction(int j) {
    const double fin = f_[j - 1] * cur_.attenuation[j - 1];
    const double bin = b_[j] * cur_.attenuation[j];
    const double p = cur_.w_left[j] * fin + cur_.w_right[j] * bin - cur_.w_hist[j] * wall_state_[j];
    const double wall_flow = cur_.wall_g[j] * p + wall_state_[j];
    wall_state_[j] = cur_.wall_g[j] * p - cur_.wall_q[j] * wall_flow;
    const double half_src = 0.5 * source_[j];
    source_[j] = 0;
    f_[j] = p - bin + half_src;
    b_[j - 1] = p - fin - half_src;
}

inline double KellyLochbaumTract::tick(double glottal_flow_m3_s) {
    if (ramp_left_ > 0) stepRamp();
    // Even junctions at the sample instant, odd ones half a sample later.
    for (int parity = 0; parity < 2; ++parity) {
        if (parity == 0)
            f_[0] = cur_.glottis_gain * glottal_flow_m3_s + ac_.glottal_reflection * b_[0] * cur_.attenuation[0];
        for (int j = 2 - parity; j < n_; j += 2) junction(j);
        if ((n_ & 1) == parity) {  // the lip junction has index n
            const double x = f_[n_ - 1] * cur_.attenuation[n_ - 1];
            const double y = cur_.lip_b0 * x + cur_.lip_b1 * lip_x1_ - cur_.lip_a1 * lip_y1_;
            lip_x1_ = x;
            lip_y1_ = y;
            b_[n_ - 1] = y;
        }
    }
    return (lip_x1_ - lip_y1_) / cur_.lip_impedance;
}

}  // namespace glossa::acoustics
