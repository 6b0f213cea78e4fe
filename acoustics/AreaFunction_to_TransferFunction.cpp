#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glossa::acoustics {
namespace {

constexpr double kPi = std::numbers::pi;

// Per-section constants that do not depend on frequency.
struct SectionConstants {
    double l, inductance, compliance;  // l [m], L' [kg/m⁴], C' [m⁴·s²/kg]
    double resistance_per_sqrt_w;      // R'/√ω
    double conductance_per_sqrt_w;     // G'/√ω
    double perimeter;                  // S [m]
};

SectionConstants sectionConstants(double length_m, double area_m2, const TractAcoustics& ac) {
    const double A = std::max(area_m2, kOcclusionArea_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    SectionConstants k{};
    k.l = length_m;
    k.inductance = rho / A;
    k.compliance = A / (rho * c * c);
    k.perimeter = 2 * std::sqrt(kPi * A);
    if (ac.viscous_thermal_losses) {
        k.resistance_per_sqrt_w = k.perimeter / (A * A) * std::sqrt(rho * ac.air_viscosity_pa_s / 2);
        k.conductance_per_sqrt_w = k.perimeter * (ac.heat_ratio - 1) / (rho * c * c) *
                                   std::sqrt(ac.conduction_over_cp_kg_m_s / (2 * rho));
    }
    return k;
}

ChainMatrix lineMatrix(const SectionConstants& k, const TractAcoustics& ac, cplx s, cplx sqrt_w) {
    cplx z = s * k.inductance + k.resistance_per_sqrt_w * sqrt_w;
    cplx y = s * k.compliance + k.conductance_per_sqrt_w * sqrt_w;
    if (ac.yielding_walls) y += k.perimeter / (ac.wall_resistance_pa_s_m + s * ac.wall_mass_kg_m2);
    const cplx x = std::sqrt(z * y) * k.l;  // γl
    const cplx e = std::exp(x), ei = 1.0 / e;
    const cplx ch = 0.5 * (e + ei);
    const cplx sc = (std::abs(x) < 1e-4) ? 1.0 + x * x / 6.0 : 0.5 * (e - ei) / x;  // sinh(x)/x
    return {ch, z * k.l * sc, y * k.l * sc, ch};
}

ChainMatrix multiply(const ChainMatrix& p, const ChainMatrix& q) {
    return {p.a * q.a + p.b * q.c, p.a * q.b + p.b * q.d, p.c * q.a + p.d * q.c, p.c * q.b + p.d * q.d};
}

cplx sqrtOmega(cplx s) { return std::sqrt(cplx(0, -1) * s); }  // √ω continued to complex s

}  // namespace

ChainMatrix sectionChainMatrix(double length_m, double area_m2, const TractAcoustics& ac, cplx s) {
    return lineMatrix(sectionConstants(length_m, area_m2, ac), ac, s, sqrtOmega(s));
}

ChainMatrix tractChainMatrix(const AreaFunction& af, const TractAcoustics& ac, cplx s) {
    ChainMatrix m;
    const cplx sw = sqrtOmega(s);
    for (int i = 0; i < af.sections(); ++i)
        m = multiply(m, lineMatrix(sectionConstants(af.length_m[i], af.area_m2[i], ac), ac, s, sw));
    return m;
}

cplx radiationImpedance(double lip_area_m2, const TractAcoustics& ac, cplx s) {
    if (!ac.lip_radiation) return 0.0;
    const double A = std::max(lip_area_m2, kOcclusionArea_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    const double L = 8 * rho / (3 * kPi * std::sqrt(kPi * A));
    const double R = 128 * rho * c / (9 * kPi * kPi * A);
    return s * L * R / (R + s * L);
}

cplx transferDenominator(const AreaFunction& af, const TractAcoustics& ac, cplx s) {
    ChainMatrix m = tractChainMatrix(af, ac, s);
    return m.c * radiationImpedance(af.lipArea_m2(), ac, s) + m.d;
}

cplx transferFunction(const AreaFunction& af, const TractAcoustics& ac, cplx s) {
    return 1.0 / transferDenominator(af, ac, s);
}

std::vector<double> transferMagnitude_db(const AreaFunction& af, const TractAcoustics& ac,
                                         const std::vector<double>& frequency_hz) {
    const size_t nf = frequency_hz.size();
    std::vector<ChainMatrix> m(nf);
    std::vector<cplx> s(nf), sw(nf);
    std::vector<double> log_scale(nf, 0.0);  // the product is rescaled when it grows (long lossy tracts)
    for (size_t f = 0; f < nf; ++f) {
        s[f] = cplx(0, 2 * kPi * frequency_hz[f]);
        sw[f] = std::sqrt(2 * kPi * frequency_hz[f]);
    }
    for (int i = 0; i < af.sections(); ++i) {
        const SectionConstants k = sectionConstants(af.length_m[i], af.area_m2[i], ac);
        for (size_t f = 0; f < nf; ++f) {
            m[f] = multiply(m[f], lineMatrix(k, ac, s[f], sw[f]));
            const double big = std::max(std::abs(m[f].c), std::abs(m[f].d));
            if (big > 1e100) {
                m[f] = {m[f].a / big, m[f].b / big, m[f].c / big, m[f].d / big};
                log_scale[f] += std::log10(big);
            }
        }
    }
    std::vector<double> out(nf);
    for (size_t f = 0; f < nf; ++f) {
        const cplx den = m[f].c * radiationImpedance(af.lipArea_m2(), ac, s[f]) + m[f].d;
        out[f] = -20 * (std::log10(std::max(std::abs(den), 1e-300)) + log_scale[f]);
    }
    return out;
}

}  // namespace glossa::acoustics
