#include "glossa/acoustics/KellyLochbaumTract.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {
namespace {
constexpr double kPi = std::numbers::pi;

// Viscous and thermal attenuation per metre of a section of area A and perimeter S, as in the
// chain-matrix section at w_ref (R/2Z + G·Z/2).
double lossPerMetre(double A, double S, double w_ref, const TractAcoustics& ac) {
    if (!ac.viscous_thermal_losses) return 0;
    const double rho = ac.air_density_kg_m3, sc = ac.sound_speed_m_s;
    const double Z = rho * sc / A;
    const double R = S / (A * A) * std::sqrt(rho * ac.air_viscosity_pa_s * w_ref / 2);
    const double G =
        S * (ac.heat_ratio - 1) / (rho * sc * sc) * std::sqrt(ac.conduction_over_cp_kg_m_s * w_ref / (2 * rho));
    return R / (2 * Z) + G * Z / 2;
}

// Flanagan's piston load of an opening of area A, normalised by its section's impedance and
// bilinear-transformed (acoustics.md, Titze): the reflection filter b0, b1, a1 (normalised by a0).
void radiationFilter(double area_m2, double T, const TractAcoustics& ac, double& b0, double& b1, double& a1) {
    if (!ac.lip_radiation) {
        b0 = -1;
        b1 = 0;
        a1 = 0;
        return;
    }
    const double sc = ac.sound_speed_m_s;
    const double A = std::max(area_m2, kAreaFloor_m2);
    const double I = (2 / T / sc) * (8.0 / 3.0) * std::sqrt(A / (kPi * kPi * kPi));  // 2·fs·L_r/Z
    const double R = 128 / (9 * kPi * kPi);                                          // R_r/Z
    const double a0 = I * (R + 1) + R;
    b0 = (I * (R - 1) - R) / a0;
    b1 = -(I * (R - 1) + R) / a0;
    a1 = (R - I * (R + 1)) / a0;
}

}  // namespace

KellyLochbaumTract::KellyLochbaumTract(int sections, const TractAcoustics& acoustics, int nasal_sections,
                                       int port_junction)
    : n_(sections), m_(nasal_sections), jv_(nasal_sections > 0 ? port_junction : 0), ac_(acoustics) {
    if (n_ < 2) throw std::invalid_argument("KellyLochbaumTract needs at least 2 sections");
    if (m_ < 0 || m_ == 1) throw std::invalid_argument("KellyLochbaumTract: a nasal branch needs at least 2 sections");
    if (m_ > 0 && (jv_ < 1 || jv_ > n_ - 1))
        throw std::invalid_argument("KellyLochbaumTract: the nasal port must join an interior junction");
    ac_.validate();
    const int total = n_ + m_;
    for (Coefficients* c : {&cur_, &target_, &step_}) {
        c->admittance.assign(total, 0.0);
        c->attenuation.assign(total, 1.0);
        for (auto* v : {&c->w_left, &c->w_right, &c->w_hist, &c->wall_g, &c->wall_q}) v->assign(total, 0.0);
    }
    f_.assign(total, 0.0);
    b_.assign(total, 0.0);
    wall_state_.assign(total, 0.0);
    source_.assign(total, 0.0);
    std::vector<double> uniform(n_, 3e-4), nose(m_, 0.0);  // the port closed
    setShape(uniform.data(), 0.175 / n_, 0, nose.data());
}

void KellyLochbaumTract::reset() {
    std::fill(f_.begin(), f_.end(), 0.0);
    std::fill(b_.begin(), b_.end(), 0.0);
    std::fill(wall_state_.begin(), wall_state_.end(), 0.0);
    std::fill(source_.begin(), source_.end(), 0.0);
    lip_x1_ = lip_y1_ = 0;
    nose_x1_ = nose_y1_ = 0;
}

void KellyLochbaumTract::computeCoefficients(const double* area, const double* nasal_area, double dz,
                                             Coefficients& c) const {
    const double rho = ac_.air_density_kg_m3, sc = ac_.sound_speed_m_s;
    const double T = 2 * dz / sc;  // one sample: every junction updates once per sample
    const double w_ref = 2 * kPi * ac_.waveguide_loss_reference_hz;
    std::vector<double> perimeter(n_);
    for (int k = 0; k < n_; ++k) {
        const double A = std::max(area[k], kAreaFloor_m2);
        perimeter[k] = 2 * std::sqrt(kPi * A);
        c.admittance[k] = A / (rho * sc);
        c.attenuation[k] = std::exp(-lossPerMetre(A, perimeter[k], w_ref, ac_) * dz);
    }
    const double two_m_over_T = 2 * ac_.wall_mass_kg_m2 / T, rw = ac_.wall_resistance_pa_s_m;
    for (int j = 1; j < n_; ++j) {
        const double g = ac_.yielding_walls ? 0.5 * (perimeter[j - 1] + perimeter[j]) * dz / (two_m_over_T + rw) : 0.0;
        const double D = c.admittance[j - 1] + c.admittance[j] + g;
        c.w_left[j] = 2 * c.admittance[j - 1] / D;
        c.w_right[j] = 2 * c.admittance[j] / D;
        c.w_hist[j] = 1 / D;
        c.wall_g[j] = g;
        c.wall_q[j] = ac_.yielding_walls ? (rw - two_m_over_T) / (two_m_over_T + rw) : 0.0;
    }
    c.glottis_gain = (1 + ac_.glottal_reflection) / 2 / c.admittance[0];
    c.lip_impedance = 1 / c.admittance[n_ - 1];
    radiationFilter(area[n_ - 1], T, ac_, c.lip_b0, c.lip_b1, c.lip_a1);
    if (m_ > 0) computeNasal(nasal_area, perimeter, dz, c);
}

// The nasal sections, their junctions, the nostrils, and the port's share of the port junction.
void KellyLochbaumTract::computeNasal(const double* nasal_area, const std::vector<double>& oral_perimeter, double dz,
                                      Coefficients& c) const {
    const double rho = ac_.air_density_kg_m3, sc = ac_.sound_speed_m_s;
    const double T = 2 * dz / sc;
    const double w_ref = 2 * kPi * ac_.waveguide_loss_reference_hz;
    std::vector<double> perimeter(m_);
    for (int i = 0; i < m_; ++i) {
        // The port (i = 0) is not floored: closed, it carries no flow and no wall.
        const double A = i == 0 ? std::max(nasal_area[0], 0.0) : std::max(nasal_area[i], kAreaFloor_m2);
        perimeter[i] = 2 * std::sqrt(kPi * A) * ac_.nasal.perimeter_factor;
        c.admittance[n_ + i] = A / (rho * sc);
        c.attenuation[n_ + i] = std::exp(-lossPerMetre(std::max(A, kAreaFloor_m2), perimeter[i], w_ref, ac_) * dz);
    }
    const double two_m_over_T = 2 * ac_.wall_mass_kg_m2 / T, rw = ac_.wall_resistance_pa_s_m;
    auto wall = [&](double half_perimeters) {
        return ac_.yielding_walls ? 0.5 * half_perimeters * dz / (two_m_over_T + rw) : 0.0;
    };
    const bool nose_yields = ac_.yielding_walls && ac_.nasal.yielding_walls;
    for (int i = 1; i < m_; ++i) {
        const int j = n_ + i;
        const double g = nose_yields ? wall(perimeter[i - 1] + perimeter[i]) : 0.0;
        const double D = c.admittance[j - 1] + c.admittance[j] + g;
        c.w_left[j] = 2 * c.admittance[j - 1] / D;
        c.w_right[j] = 2 * c.admittance[j] / D;
        c.w_hist[j] = 1 / D;
        c.wall_g[j] = g;
        c.wall_q[j] = nose_yields ? (rw - two_m_over_T) / (two_m_over_T + rw) : 0.0;
    }
    // The port junction: the oral adaptor with the port's admittance and half its wall added (a
    // closed port adds exact zeros: the oral weights are those of the unbranched tract).
    const int j = jv_;
    const double g = wall(oral_perimeter[j - 1] + oral_perimeter[j] + (nose_yields ? perimeter[0] : 0.0));
    const double D = c.admittance[j - 1] + c.admittance[j] + g + c.admittance[n_];
    c.w_left[j] = 2 * c.admittance[j - 1] / D;
    c.w_right[j] = 2 * c.admittance[j] / D;
    c.w_port = 2 * c.admittance[n_] / D;
    c.w_hist[j] = 1 / D;
    c.wall_g[j] = g;
    c.nostril_impedance = 1 / c.admittance[n_ + m_ - 1];
    radiationFilter(nasal_area[m_ - 1], T, ac_, c.nose_b0, c.nose_b1, c.nose_a1);
}

void KellyLochbaumTract::setShape(const double* area_m2, double section_length_m, int ramp_samples,
                                  const double* nasal_area_m2) {
    if (!(section_length_m > 0)) throw std::invalid_argument("section length must be > 0");
    if (m_ > 0 && nasal_area_m2 == nullptr) throw std::invalid_argument("a nasal branch needs its areas");
    fs_ = ac_.sound_speed_m_s / (2 * section_length_m);
    computeCoefficients(area_m2, nasal_area_m2, section_length_m, target_);
    if (ramp_samples <= 0) {
        cur_ = target_;
        ramp_left_ = 0;
        return;
    }
    auto delta = [&](const std::vector<double>& t, const std::vector<double>& c, std::vector<double>& s) {
        for (size_t i = 0; i < t.size(); ++i) s[i] = (t[i] - c[i]) / ramp_samples;
    };
    delta(target_.admittance, cur_.admittance, step_.admittance);
    delta(target_.attenuation, cur_.attenuation, step_.attenuation);
    delta(target_.w_left, cur_.w_left, step_.w_left);
    delta(target_.w_right, cur_.w_right, step_.w_right);
    delta(target_.w_hist, cur_.w_hist, step_.w_hist);
    delta(target_.wall_g, cur_.wall_g, step_.wall_g);
    delta(target_.wall_q, cur_.wall_q, step_.wall_q);
    auto scalars = [](const Coefficients& t, const Coefficients& c, int n) {
        Coefficients s;
        s.glottis_gain = (t.glottis_gain - c.glottis_gain) / n;
        s.lip_b0 = (t.lip_b0 - c.lip_b0) / n;
        s.lip_b1 = (t.lip_b1 - c.lip_b1) / n;
        s.lip_a1 = (t.lip_a1 - c.lip_a1) / n;
        s.lip_impedance = (t.lip_impedance - c.lip_impedance) / n;
        s.w_port = (t.w_port - c.w_port) / n;
        s.nose_b0 = (t.nose_b0 - c.nose_b0) / n;
        s.nose_b1 = (t.nose_b1 - c.nose_b1) / n;
        s.nose_a1 = (t.nose_a1 - c.nose_a1) / n;
        s.nostril_impedance = (t.nostril_impedance - c.nostril_impedance) / n;
        return s;
    };
    const Coefficients s = scalars(target_, cur_, ramp_samples);
    step_.glottis_gain = s.glottis_gain;
    step_.lip_b0 = s.lip_b0;
    step_.lip_b1 = s.lip_b1;
    step_.lip_a1 = s.lip_a1;
    step_.lip_impedance = s.lip_impedance;
    step_.w_port = s.w_port;
    step_.nose_b0 = s.nose_b0;
    step_.nose_b1 = s.nose_b1;
    step_.nose_a1 = s.nose_a1;
    step_.nostril_impedance = s.nostril_impedance;
    ramp_left_ = ramp_samples;
}

void KellyLochbaumTract::stepRamp() {
    if (--ramp_left_ == 0) {
        cur_ = target_;  // land exactly on the target, no drift
        return;
    }
    auto add = [](std::vector<double>& c, const std::vector<double>& s) {
        for (size_t i = 0; i < c.size(); ++i) c[i] += s[i];
    };
    add(cur_.admittance, step_.admittance);
    add(cur_.attenuation, step_.attenuation);
    add(cur_.w_left, step_.w_left);
    add(cur_.w_right, step_.w_right);
    add(cur_.w_hist, step_.w_hist);
    add(cur_.wall_g, step_.wall_g);
    add(cur_.wall_q, step_.wall_q);
    cur_.glottis_gain += step_.glottis_gain;
    cur_.lip_b0 += step_.lip_b0;
    cur_.lip_b1 += step_.lip_b1;
    cur_.lip_a1 += step_.lip_a1;
    cur_.lip_impedance += step_.lip_impedance;
    if (m_ > 0) {
        cur_.w_port += step_.w_port;
        cur_.nose_b0 += step_.nose_b0;
        cur_.nose_b1 += step_.nose_b1;
        cur_.nose_a1 += step_.nose_a1;
        cur_.nostril_impedance += step_.nostril_impedance;
    }
}

double KellyLochbaumTract::waveEnergy() const {
    double e = 0;
    for (size_t k = 0; k < f_.size(); ++k) e += cur_.admittance[k] * (f_[k] * f_[k] + b_[k] * b_[k]);
    return e;
}

void KellyLochbaumTract::tick(const double* glottal_flow, double* lip_flow, int count) {
    for (int i = 0; i < count; ++i) lip_flow[i] = tick(glottal_flow[i]);
}

}  // namespace glossa::acoustics
