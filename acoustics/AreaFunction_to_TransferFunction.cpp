#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {
namespace {

constexpr double kPi = std::numbers::pi;
const cplx kJ(0, 1);

// Losses are lumped per T-section; over a long section that misplaces the distributed wall and
// boundary-layer effects (a 9 cm section with one lumped wall shows spurious resonances), so a
// lossy section longer than this is split into equal sub-sections (the lossless part is exact
// at any length and is never split).
constexpr double kMaxLossySection_m = 0.005;

// The loss settings of the nose: the tract's, its walls rigid when NasalTract says so.
TractAcoustics noseAcoustics(const TractAcoustics& ac) {
    TractAcoustics nose = ac;
    nose.yielding_walls = ac.yielding_walls && ac.nasal.yielding_walls;
    return nose;
}

int subdivisions(double length_m, const TractAcoustics& ac) {
    const bool lossy = ac.viscous_thermal_losses || ac.yielding_walls;
    return lossy ? std::max(1, static_cast<int>(std::ceil(length_m / kMaxLossySection_m - 1e-9))) : 1;
}

// Per-section constants that do not depend on frequency. `perimeter_factor` scales the wetted
// perimeter of a circle, 2√(πA) (1 in the vocal tract; NasalTract::perimeter_factor in the nose).
struct SectionConstants {
    double tau;        // l/c, s
    double z0;         // ρc/A
    double r_sqrt_w;   // R/√ω (whole section)
    double g_sqrt_w;   // G/√ω (whole section)
    double wall_area;  // S·l, m² (0 without yielding walls)
};

SectionConstants sectionConstants(double length_m, double area_m2, const TractAcoustics& ac, double perimeter_factor) {
    const double A = std::max(area_m2, kAreaFloor_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    const double S = 2 * std::sqrt(kPi * A) * perimeter_factor;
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

std::vector<TransferFunction::Section> sectionsOf(const AreaFunction& af, const TractAcoustics& ac,
                                                  double perimeter_factor) {
    std::vector<TransferFunction::Section> out;
    for (int i = 0; i < af.sections(); ++i) {
        const int parts = subdivisions(af.length_m[i], ac);
        const SectionConstants k = sectionConstants(af.length_m[i] / parts, af.area_m2[i], ac, perimeter_factor);
        out.push_back({k.tau, k.z0, k.r_sqrt_w, k.g_sqrt_w, k.wall_area, parts});
    }
    return out;
}

// The product of a tube's chain matrices at every frequency of a jω grid, rescaled when it grows
// (long lossy tracts): the true product is m[f]·10^log_scale[f].
struct GridChain {
    std::vector<ChainMatrix> m;
    std::vector<double> log_scale;
};

GridChain gridChain(const AreaFunction& af, const TractAcoustics& ac, double perimeter_factor,
                    const std::vector<double>& frequency_hz, const std::vector<FrequencyFactors>& ff) {
    const size_t nf = frequency_hz.size();
    GridChain g{std::vector<ChainMatrix>(nf), std::vector<double>(nf, 0.0)};
    // tan(ωτ/2) and sin(ωτ) depend only on the section length: computed once per distinct length.
    std::vector<double> tan_half(nf), sin_full(nf);
    double cached_tau = -1;
    for (int i = 0; i < af.sections(); ++i) {
        const int parts = subdivisions(af.length_m[i], ac);
        const SectionConstants k = sectionConstants(af.length_m[i] / parts, af.area_m2[i], ac, perimeter_factor);
        if (k.tau != cached_tau) {
            for (size_t f = 0; f < nf; ++f) {  // sin x = 2t/(1 + t²), t = tan(x/2): one libm call
                const double t = std::tan(kPi * frequency_hz[f] * k.tau);
                tan_half[f] = t;
                sin_full[f] = 2 * t / (1 + t * t);
            }
            cached_tau = k.tau;
        }
        for (size_t f = 0; f < nf; ++f) {
            ChainMatrix& m = g.m[f];
            const ChainMatrix t = tSection(k, ff[f], cplx(0, tan_half[f]), cplx(0, sin_full[f]));
            for (int p = 0; p < parts; ++p) m = multiply(m, t);
            const double big =
                std::max({std::abs(m.a.real()) + std::abs(m.a.imag()), std::abs(m.b.real()) + std::abs(m.b.imag()),
                          std::abs(m.c.real()) + std::abs(m.c.imag()), std::abs(m.d.real()) + std::abs(m.d.imag())});
            if (big > 1e100) {
                m = {m.a / big, m.b / big, m.c / big, m.d / big};
                g.log_scale[f] += std::log10(big);
            }
        }
    }
    return g;
}

// 1/Z_g of the glottal source: the waveguide's glottal reflection r_g relative to the first
// section, Z_g = Z₀(1 + r_g)/(1 − r_g); r_g = 1 is the ideal (infinite-impedance) flow source.
double glottalAdmittance(const AreaFunction& af, const TractAcoustics& ac) {
    const double r = ac.glottal_reflection;
    const double z0 = ac.air_density_kg_m3 * ac.sound_speed_m_s / std::max(af.area_m2.front(), kAreaFloor_m2);
    return (1 - r) / (z0 * (1 + r));
}

// U_source/U_lips for a Norton source U_s ‖ Z_g: c·Z_r + d + (a·Z_r + b)/Z_g.
cplx denominator(const ChainMatrix& m, cplx zr, double yg) { return m.c * zr + m.d + (m.a * zr + m.b) * yg; }

// A chain loaded by its radiation Z_r: P_in = α·U_out, U_in = β·U_out.
struct Loaded {
    cplx alpha, beta;
};
Loaded loaded(const ChainMatrix& m, cplx zr) { return {m.a * zr + m.b, m.c * zr + m.d}; }

// D of the branched tract (header): γ·α_f·α_n + δ·(β_f·α_n + β_n·α_f).
cplx branchedDenominator(const ChainMatrix& back, const Loaded& f, const Loaded& n, double yg) {
    const cplx gamma = back.c + back.a * yg, delta = back.d + back.b * yg;
    return gamma * f.alpha * n.alpha + delta * (f.beta * n.alpha + n.beta * f.alpha);
}

}  // namespace

cplx radiationImpedance(double opening_area_m2, const TractAcoustics& ac, cplx s) {
    if (!ac.lip_radiation) return 0.0;
    const double A = std::max(opening_area_m2, kAreaFloor_m2);
    const double rho = ac.air_density_kg_m3, c = ac.sound_speed_m_s;
    const double L = 8 * rho / (3 * kPi * std::sqrt(kPi * A));
    const double R = 128 * rho * c / (9 * kPi * kPi * A);
    return s * L * R / (R + s * L);
}

void splitAtNasalPort(const AreaFunction& af, AreaFunction& back, AreaFunction& front) {
    const double p = af.nasal_port_position_m;
    if (!(p > 0 && p < af.totalLength_m()))
        throw std::invalid_argument("the nasal port must lie inside the tract (0 < position < its length)");
    back = front = AreaFunction{};
    double start = 0;
    for (int i = 0; i < af.sections(); ++i) {
        const double end = start + af.length_m[i];
        const double l = af.length_m[i], A = af.area_m2[i];
        if (end <= p + 1e-12) {  // wholly behind the port (a port within 1 pm of a boundary is on it)
            back.length_m.push_back(l);
            back.area_m2.push_back(A);
        } else if (start >= p - 1e-12) {
            front.length_m.push_back(l);
            front.area_m2.push_back(A);
        } else {  // the port falls inside this section
            back.length_m.push_back(p - start);
            back.area_m2.push_back(A);
            front.length_m.push_back(end - p);
            front.area_m2.push_back(A);
        }
        start = end;
    }
}

TransferFunction::TransferFunction(const AreaFunction& af, const TractAcoustics& ac)
    : ac_(ac), lip_area_m2_(af.lipArea_m2()), glottal_admittance_(glottalAdmittance(af, ac)) {
    if (!af.nasalPortOpen()) {
        back_ = sectionsOf(af, ac, 1.0);
        return;
    }
    AreaFunction back, front;
    splitAtNasalPort(af, back, front);
    back_ = sectionsOf(back, ac, 1.0);
    front_ = sectionsOf(front, ac, 1.0);
    nasal_ = sectionsOf(ac.nasal.withPort(af.nasal_port_area_m2), noseAcoustics(ac), ac.nasal.perimeter_factor);
    nostril_area_m2_ = ac.nasal.cavity.lipArea_m2();
    branched_ = true;
}

ChainMatrix TransferFunction::chain(const std::vector<Section>& sections, cplx s) const {
    const FrequencyFactors f = frequencyFactors(s, ac_);  // once, not per section
    ChainMatrix m;
    for (const Section& q : sections)
        m = multiply(m, partsChain({q.tau, q.z0, q.r_sqrt_w, q.g_sqrt_w, q.wall_area}, q.parts, f));
    return m;
}

cplx TransferFunction::denominator(cplx s) const {
    if (!branched_)
        return acoustics::denominator(chain(back_, s), radiationImpedance(lip_area_m2_, ac_, s), glottal_admittance_);
    return branchedDenominator(chain(back_, s), loaded(chain(front_, s), radiationImpedance(lip_area_m2_, ac_, s)),
                               loaded(chain(nasal_, s), radiationImpedance(nostril_area_m2_, ac_, s)),
                               glottal_admittance_);
}

cplx TransferFunction::numerator(cplx s) const {
    if (!branched_) return 1.0;
    return loaded(chain(front_, s), radiationImpedance(lip_area_m2_, ac_, s)).alpha +
           loaded(chain(nasal_, s), radiationImpedance(nostril_area_m2_, ac_, s)).alpha;
}

TransferGrid transferGrid_db(const AreaFunction& af, const TractAcoustics& ac,
                             const std::vector<double>& frequency_hz) {
    const size_t nf = frequency_hz.size();
    std::vector<FrequencyFactors> ff(nf);
    for (size_t f = 0; f < nf; ++f) ff[f] = frequencyFactors(cplx(0, 2 * kPi * frequency_hz[f]), ac);
    const double yg = glottalAdmittance(af, ac);
    TransferGrid out{std::vector<double>(nf, 0.0), std::vector<double>(nf)};
    if (!af.nasalPortOpen()) {
        const GridChain g = gridChain(af, ac, 1.0, frequency_hz, ff);
        for (size_t f = 0; f < nf; ++f) {
            const cplx den = denominator(g.m[f], radiationImpedance(af.lipArea_m2(), ac, ff[f].s), yg);
            out.denominator_db[f] = 20 * (std::log10(std::max(std::abs(den), 1e-300)) + g.log_scale[f]);
        }
        return out;
    }
    AreaFunction back, front;
    splitAtNasalPort(af, back, front);
    const GridChain gb = gridChain(back, ac, 1.0, frequency_hz, ff), gf = gridChain(front, ac, 1.0, frequency_hz, ff);
    const GridChain gn = gridChain(ac.nasal.withPort(af.nasal_port_area_m2), noseAcoustics(ac),
                                   ac.nasal.perimeter_factor, frequency_hz, ff);
    const double nostrils = ac.nasal.cavity.lipArea_m2();
    for (size_t f = 0; f < nf; ++f) {
        const Loaded lf = loaded(gf.m[f], radiationImpedance(af.lipArea_m2(), ac, ff[f].s));
        const Loaded ln = loaded(gn.m[f], radiationImpedance(nostrils, ac, ff[f].s));
        const cplx den = branchedDenominator(gb.m[f], lf, ln, yg);  // every term scales with all three chains
        out.denominator_db[f] =
            20 * (std::log10(std::max(std::abs(den), 1e-300)) + gb.log_scale[f] + gf.log_scale[f] + gn.log_scale[f]);
        const double top = std::max(gf.log_scale[f], gn.log_scale[f]);  // N = α_f + α_n on a common scale
        const cplx num =
            lf.alpha * std::pow(10.0, gf.log_scale[f] - top) + ln.alpha * std::pow(10.0, gn.log_scale[f] - top);
        out.numerator_db[f] = 20 * (std::log10(std::max(std::abs(num), 1e-300)) + top);
    }
    return out;
}

std::vector<double> transferMagnitude_db(const AreaFunction& af, const TractAcoustics& ac,
                                         const std::vector<double>& frequency_hz) {
    TransferGrid g = transferGrid_db(af, ac, frequency_hz);
    std::vector<double>& db = g.denominator_db;
    for (size_t f = 0; f < db.size(); ++f) db[f] = af.nasalPortOpen() ? g.numerator_db[f] - db[f] : -db[f];
    return db;
}

}  // namespace glossa::acoustics
