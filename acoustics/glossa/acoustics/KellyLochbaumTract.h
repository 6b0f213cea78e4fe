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
// The nasal branch (optional): M more sections of the same Δz, port → nostrils, joined to the
// oral junction `port_junction` by a three-port parallel adaptor (all three sections share its
// pressure, their flows add: p = (Σ 2·Y_i·p_i⁺ − J_wall)/(Σ Y_i + g); acoustics.md's
// r_j = (2A_j − ΣA)/ΣA). The first nasal section is the port: its admittance is its area/(ρc)
// with no floor, so a closed port (area 0) leaves the oral tract exactly as without a branch. The
// nasal sections have the oral tract's losses over NasalTract::perimeter_factor × the circle's
// perimeter; the nostrils radiate through the same R‖L load as the lips, and tick() returns the
// lips' and the nostrils' flow summed. Nasal junction i (1..M−1, between nasal sections i−1 and i)
// is updated at the parity of oral junction port_junction + i, so waves take half a sample per
// section in the nose too.
// Shapes change smoothly: setShape() ramps every coefficient linearly over a block of samples.
// Occlusions (area → 0) are stable: every adaptor is passive and areas are floored.
#pragma once
#include <vector>

#include "glossa/acoustics/TractAcoustics.h"

namespace glossa::acoustics {

class KellyLochbaumTract {
public:
    // `nasal_sections` 0: no nasal branch; else the branch joins at `port_junction` (1..sections−1).
    KellyLochbaumTract(int sections, const TractAcoustics& acoustics, int nasal_sections = 0, int port_junction = 0);

    int sections() const { return n_; }
    int nasalSections() const { return m_; }
    int portJunction() const { return jv_; }
    void reset();  // silence: all waves and filter states to zero

    // New target shape: `area_m2` holds sections() areas, each section `section_length_m` long
    // (so the simulation rate is c/(2·section_length)); `nasal_area_m2` the nasal branch's
    // nasalSections() areas at the same section length, port first (required with a branch).
    // Coefficients reach it linearly after `ramp_samples` calls to tick(); 0 = at once.
    void setShape(const double* area_m2, double section_length_m, int ramp_samples,
                  const double* nasal_area_m2 = nullptr);
    double sampleRate_hz() const { return fs_; }

    // A pressure source in series at junction j (1..sections()-1) for the next sample (turbulence).
    void addPressureSource(int junction, double pressure_pa) { source_[junction] += pressure_pa; }
    // Volume velocity in oral section k, m³/s (mean of its two travelling waves' flows).
    double flow(int k) const { return (f_[k] - b_[k]) * cur_.admittance[k]; }
    // The last sample's volume velocity out of the nostrils, m³/s (0 without a nasal branch).
    double nostrilFlow() const { return m_ == 0 ? 0.0 : (nose_x1_ - nose_y1_) / cur_.nostril_impedance; }
    // Σ Y_k·(f_k² + b_k²) over every section, oral and nasal (∝ the acoustic energy held): a
    // lossless tract with ideal ends and no source keeps it constant from tick to tick.
    double waveEnergy() const;

    // One sample: glottal volume velocity in (m³/s), lip (+ nostril) volume velocity out (m³/s).
    inline double tick(double glottal_flow_m3_s);
    void tick(const double* glottal_flow, double* lip_flow, int count);

private:
    struct Coefficients {                             // everything that depends on the shape; ramped as one block
        std::vector<double> admittance;               // Y_k = A_k/(ρc), per section (oral, then nasal)
        std::vector<double> attenuation;              // per traversal of one section (half a sample)
        std::vector<double> w_left, w_right, w_hist;  // adaptor weights per junction (1..n-1, then n+1..n+m-1)
        std::vector<double> wall_g, wall_q;           // trapezoidal wall branch per junction
        double glottis_gain = 0;                      // Z₀(1+r_g)/2
        double lip_b0 = -1, lip_b1 = 0, lip_a1 = 0;   // reflection filter, normalised by a0
        double lip_impedance = 0;                     // ρc/A at the lips
        double w_port = 0;                            // the port section's weight at the port junction
        double nose_b0 = -1, nose_b1 = 0, nose_a1 = 0, nostril_impedance = 0;  // the nostrils' radiation
    };
    void computeCoefficients(const double* area_m2, const double* nasal_area_m2, double dz, Coefficients& c) const;
    void computeNasal(const double* nasal_area_m2, const std::vector<double>& oral_perimeter, double dz,
                      Coefficients& c) const;
    void stepRamp();
    template <bool kNose>
    inline double step(double glottal_flow_m3_s);  // tick(), with or without the nose
    template <bool kPort = false>
    inline void junction(int j);
    inline void nasalJunctions(int parity);

    int n_, m_, jv_;
    TractAcoustics ac_;
    double fs_ = 0;
    Coefficients cur_, target_, step_;
    int ramp_left_ = 0;
    std::vector<double> f_, b_;       // right- and left-going pressure waves per section (nasal: away from the port)
    std::vector<double> wall_state_;  // trapezoidal history J per junction
    std::vector<double> source_;      // series pressure sources per junction, this sample
    double lip_x1_ = 0, lip_y1_ = 0;  // reflection filter memory
    double nose_x1_ = 0, nose_y1_ = 0;
};

// The parallel adaptor of junction j between sections j−1 and j; kPort: the port junction jv_,
// with the nose's first section n_ as a third branch (its weights include the port's admittance;
// a series source acts on the oral line only).
template <bool kPort>
inline void KellyLochbaumTract::junction(int j) {
    const double fin = f_[j - 1] * cur_.attenuation[j - 1];
    const double bin = b_[j] * cur_.attenuation[j];
    double nin = 0, p;
    if constexpr (kPort) {
        nin = b_[n_] * cur_.attenuation[n_];
        p = cur_.w_left[j] * fin + cur_.w_right[j] * bin + cur_.w_port * nin - cur_.w_hist[j] * wall_state_[j];
    } else {
        p = cur_.w_left[j] * fin + cur_.w_right[j] * bin - cur_.w_hist[j] * wall_state_[j];
    }
    const double wall_flow = cur_.wall_g[j] * p + wall_state_[j];
    wall_state_[j] = cur_.wall_g[j] * p - cur_.wall_q[j] * wall_flow;
    const double half_src = 0.5 * source_[j];
    source_[j] = 0;
    f_[j] = p - bin + half_src;
    b_[j - 1] = p - fin - half_src;
    if constexpr (kPort) f_[n_] = p - nin;
}

// The nose's two-port junctions of this parity, and the nostrils at theirs.
inline void KellyLochbaumTract::nasalJunctions(int parity) {
    const int first = ((jv_ + 1) & 1) == parity ? 1 : 2;  // nasal junction i has the parity of jv_ + i
    for (int i = first; i < m_; i += 2) junction(n_ + i);
    if (((jv_ + m_) & 1) == parity) {
        const double x = f_[n_ + m_ - 1] * cur_.attenuation[n_ + m_ - 1];
        const double y = cur_.nose_b0 * x + cur_.nose_b1 * nose_x1_ - cur_.nose_a1 * nose_y1_;
        nose_x1_ = x;
        nose_y1_ = y;
        b_[n_ + m_ - 1] = y;
    }
}

template <bool kNose>
inline double KellyLochbaumTract::step(double glottal_flow_m3_s) {
    if (ramp_left_ > 0) stepRamp();
    // Even junctions at the sample instant, odd ones half a sample later.
    for (int parity = 0; parity < 2; ++parity) {
        if (parity == 0)
            f_[0] = cur_.glottis_gain * glottal_flow_m3_s + ac_.glottal_reflection * b_[0] * cur_.attenuation[0];
        if constexpr (kNose) {
            for (int j = 2 - parity; j < n_; j += 2)
                if (j == jv_)
                    junction<true>(j);
                else
                    junction(j);
            nasalJunctions(parity);
        } else {
            for (int j = 2 - parity; j < n_; j += 2) junction(j);
        }
        if ((n_ & 1) == parity) {  // the lip junction has index n
            const double x = f_[n_ - 1] * cur_.attenuation[n_ - 1];
            const double y = cur_.lip_b0 * x + cur_.lip_b1 * lip_x1_ - cur_.lip_a1 * lip_y1_;
            lip_x1_ = x;
            lip_y1_ = y;
            b_[n_ - 1] = y;
        }
    }
    const double lips = (lip_x1_ - lip_y1_) / cur_.lip_impedance;
    if constexpr (kNose) return lips + nostrilFlow();
    return lips;
}

inline double KellyLochbaumTract::tick(double glottal_flow_m3_s) {
    return m_ == 0 ? step<false>(glottal_flow_m3_s) : step<true>(glottal_flow_m3_s);
}

}  // namespace glossa::acoustics
