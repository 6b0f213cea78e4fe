#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glossa::acoustics {
namespace {

constexpr double kPi = std::numbers::pi;
const cplx kJ(0, 1);

// Losses are lumped per T-section; over a long section that misplaces the distributed wall and
// boundary-layer effects (a 9 cm section with one lumped wall shows spurious resonances), so a
// lossy section longer than this is split into equal sub-sections (the lossless part is exact
// at any length and is never split).
constexpr double kMaxLossySection_m = 0.005;

int subdivisions(double length_m, const TractAcoustics& ac) {
    const bool lossy = ac.viscous_thermal_losses || ac.yielding_walls;
    return lossy ? std::max(1, static_cast<int>(std::ceil(length_m / kMaxLossySection_m - 1e-9))) : 1;
}

// Per-section constants that do not depend on frequency.
struct SectionConstants {
    double tau;        // l/c, s
    double z0;         // ρc/A
    double r_sqrt_w;   // R/√ω (whole section)
    double g_sqrt_w;   // G/√ω (whole section)
    double wall_area;  // S·l, m² (0 without yielding walls)
};

SectionConstants sectionConstants(double length_m, double area_m2, const TractAcoustics& ac) {
    const double A = std::max(area_m2, kAreaFloor_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    const double S = 2 * std::sqrt(kPi * A);
    SectionConstants k{};
    k.tau = length_m / c;
    k.z0 = rho * c / A;
    if (ac.viscous_thermal_losses) {
        k.r_sqrt_w = S * length_m / (A * A) * std::sqrt(rho * ac.air_viscosity_pa_s / 2);
        k.g_sqrt_w =
            S * length_m * (ac.heat_ratio - 1) / (rho * c * c) * std::sqrt(ac.conduction_over_cp_kg_m_s / (2 * rho));
    }
    if (ac.yielding_walls) k.wall_area = S * length_m;
    return k;
}

// Frequency-dependent factors shared by all sections at one s.
struct FrequencyFactors {
    cplx s, sqrt_w, wall;  // √ω continued as √(−js); wall = 1/(R_w + s·m_w) or 0
};

FrequencyFactors frequencyFactors(cplx s, const TractAcoustics& ac) {
    FrequencyFactors f{s, std::sqrt(-kJ * s), 0.0};
    if (ac.yielding_walls) f.wall = 1.0 / (ac.wall_resistance_pa_s_m + s * ac.wall_mass_kg_m2);
    return f;
}

// tanh(sτ/2) and sinh(sτ): the lossless line's T-section arms.
ChainMatrix tSection(const SectionConstants& k, const FrequencyFactors& f, cplx tanh_half, cplx sinh_full) {
    const cplx Z = 2 * k.z0 * tanh_half + k.r_sqrt_w * f.sqrt_w;
    const cplx Y = sinh_full / k.z0 + k.g_sqrt_w * f.sqrt_w + k.wall_area * f.wall;
    const cplx zy = Z * Y;
    const cplx a = 1.0 + 0.5 * zy;
    return {a, Z * (1.0 + 0.25 * zy), Y, a};
}

ChainMatrix multiply(const ChainMatrix& p, const ChainMatrix& q) {
    return {p.a * q.a + p.b * q.c, p.a * q.b + p.b * q.d, p.c * q.a + p.d * q.c, p.c * q.b + p.d * q.d};
}

ChainMatrix sectionAt(const SectionConstants& k, const FrequencyFactors& f) {
    const cplx t = std::tanh(0.5 * f.s * k.tau);  // sinh x = 2t/(1 − t²), t = tanh(x/2)
    return tSection(k, f, t, 2.0 * t / (1.0 - t * t));
}

// A section split into `parts` equal sub-sections of constants k.
ChainMatrix partsChain(const SectionConstants& k, int parts, const FrequencyFactors& f) {
    const ChainMatrix one = sectionAt(k, f);
    ChainMatrix m = one;
    for (int p = 1; p < parts; ++p) m = multiply(m, one);
    return m;
}

}  // namespace

cplx radiationImpedance(double lip_area_m2, const TractAcoustics& ac, cplx s) {
    if (!ac.lip_radiation) return 0.0;
    const double A = std::max(lip_area_m2, kAreaFloor_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    const double L = 8 * rho / (3 * kPi * std::sqrt(kPi * A));
    const double R = 128 * rho * c / (9 * kPi * kPi * A);
    return s * L * R / (R + s * L);
}

// 1/Z_g of the glottal source: the waveguide's glottal reflection r_g relative to the first
// section, Z_g = Z₀(1 + r_g)/(1 − r_g); r_g = 1 is the ideal (infinite-impedance) flow source.
static double glottalAdmittance(const AreaFunction& af, const TractAcoustics& ac) {
    const double r = ac.glottal_reflection;
    const double z0 = ac.air_density_kg_m3 * ac.sound_speed_m_s / std::max(af.area_m2.front(), kAreaFloor_m2);
    return (1 - r) / (z0 * (1 + r));
}

// U_source/U_lips for a Norton source U_s ‖ Z_g: c·Z_r + d + (a·Z_r + b)/Z_g.
static cplx denominator(const ChainMatrix& m, cplx zr, double yg) { return m.c * zr + m.d + (m.a * zr + m.b) * yg; }

TransferDenominator::TransferDenominator(const AreaFunction& af, const TractAcoustics& ac)
    : ac_(ac), lip_area_m2_(af.lipArea_m2()), glottal_admittance_(glottalAdmittance(af, ac)) {
    for (int i = 0; i < af.sections(); ++i) {
        const int parts = subdivisions(af.length_m[i], ac);
        const SectionConstants k = sectionConstants(af.length_m[i] / parts, af.area_m2[i], ac);
        sections_.push_back({k.tau, k.z0, k.r_sqrt_w, k.g_sqrt_w, k.wall_area, parts});
    }
}

ChainMatrix TransferDenominator::chain(cplx s) const {
    const FrequencyFactors f = frequencyFactors(s, ac_);  // once, not per section
    ChainMatrix m;
    for (const Section& q : sections_)
        m = multiply(m, partsChain({q.tau, q.z0, q.r_sqrt_w, q.g_sqrt_w, q.wall_area}, q.parts, f));
    return m;
}

cplx TransferDenominator::operator()(cplx s) const {
    return denominator(chain(s), radiationImpedance(lip_area_m2_, ac_, s), glottal_admittance_);
}

std::vector<double> transferMagnitude_db(const AreaFunction& af, const TractAcoustics& ac,
                                         const std::vector<double>& frequency_hz) {
    const size_t nf = frequency_hz.size();
    std::vector<ChainMatrix> m(nf);
    std::vector<FrequencyFactors> ff(nf);
    std::vector<double> log_scale(nf, 0.0);  // the product is rescaled when it grows (long lossy tracts)
    for (size_t f = 0; f < nf; ++f) ff[f] = frequencyFactors(cplx(0, 2 * kPi * frequency_hz[f]), ac);
    // tan(ωτ/2) and sin(ωτ) depend only on the section length: computed once per distinct length.
    std::vector<double> tan_half(nf), sin_full(nf);
    double cached_tau = -1;
    for (int i = 0; i < af.sections(); ++i) {
        const int parts = subdivisions(af.length_m[i], ac);
        const SectionConstants k = sectionConstants(af.length_m[i] / parts, af.area_m2[i], ac);
        if (k.tau != cached_tau) {
            for (size_t f = 0; f < nf; ++f) {  // sin x = 2t/(1 + t²), t = tan(x/2): one libm call
                const double t = std::tan(kPi * frequency_hz[f] * k.tau);
                tan_half[f] = t;
                sin_full[f] = 2 * t / (1 + t * t);
            }
            cached_tau = k.tau;
        }
        for (size_t f = 0; f < nf; ++f) {
            const ChainMatrix t = tSection(k, ff[f], cplx(0, tan_half[f]), cplx(0, sin_full[f]));
            for (int p = 0; p < parts; ++p) m[f] = multiply(m[f], t);
            const double big = std::max(
                {std::abs(m[f].a.real()) + std::abs(m[f].a.imag()), std::abs(m[f].b.real()) + std::abs(m[f].b.imag()),
                 std::abs(m[f].c.real()) + std::abs(m[f].c.imag()), std::abs(m[f].d.real()) + std::abs(m[f].d.imag())});
            if (big > 1e100) {
                m[f] = {m[f].a / big, m[f].b / big, m[f].c / big, m[f].d / big};
                log_scale[f] += std::log10(big);
            }
        }
    }
    std::vector<double> out(nf);
    const double yg = glottalAdmittance(af, ac);
    for (size_t f = 0; f < nf; ++f) {
        const cplx den = denominator(m[f], radiationImpedance(af.lipArea_m2(), ac, ff[f].s), yg);
        out[f] = -20 * (std::log10(std::max(std::abs(den), 1e-300)) + log_scale[f]);
    }
    return out;
}

}  // namespace glossa::acoustics
