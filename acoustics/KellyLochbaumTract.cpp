#include "glossa/acoustics/KellyLochbaumTract.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

KellyLochbaumTract::KellyLochbaumTract(int sections, const TractAcoustics& acoustics) : n_(sections), ac_(acoustics) {
    if (n_ < 2) throw std::invalid_argument("KellyLochbaumTract needs at least 2 sections");
    ac_.validate();
    for (Coefficients* c : {&cur_, &target_, &step_}) {
        c->admittance.assign(n_, 0.0);
        c->attenuation.assign(n_, 1.0);
        for (auto* v : {&c->w_left, &c->w_right, &c->w_hist, &c->wall_g, &c->wall_q}) v->assign(n_, 0.0);
    }
    f_.assign(n_, 0.0);
    b_.assign(n_, 0.0);
    wall_state_.assign(n_, 0.0);
    source_.assign(n_, 0.0);
    std::vector<double> uniform(n_, 3e-4);
    setShape(uniform.data(), 0.175 / n_, 0);
}

void KellyLochbaumTract::reset() {
    std::fill(f_.begin(), f_.end(), 0.0);
    std::fill(b_.begin(), b_.end(), 0.0);
    std::fill(wall_state_.begin(), wall_state_.end(), 0.0);
    std::fill(source_.begin(), source_.end(), 0.0);
    lip_x1_ = lip_y1_ = 0;
}

void KellyLochbaumTract::computeCoefficients(const double* area, double dz, Coefficients& c) const {
    const double rho = ac_.air_density_kg_m3, sc = ac_.sound_speed_m_s;
    const double T = 2 * dz / sc;  // one sample: every junction updates once per sample
    const double w_ref = 2 * kPi * ac_.waveguide_loss_reference_hz;
    std::vector<double> perimeter(n_);
    for (int k = 0; k < n_; ++k) {
        const double A = std::max(area[k], kAreaFloor_m2);
        perimeter[k] = 2 * std::sqrt(kPi * A);
        c.admittance[k] = A / (rho * sc);
        double alpha = 0;  // attenuation per metre, as in the chain-matrix section at w_ref
        if (ac_.viscous_thermal_losses) {
            const double Z = rho * sc / A;
            const double R = perimeter[k] / (A * A) * std::sqrt(rho * ac_.air_viscosity_pa_s * w_ref / 2);
            const double G = perimeter[k] * (ac_.heat_ratio - 1) / (rho * sc * sc) *
                             std::sqrt(ac_.conduction_over_cp_kg_m_s * w_ref / (2 * rho));
            alpha = R / (2 * Z) + G * Z / 2;
        }
        c.attenuation[k] = std::exp(-alpha * dz);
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
    if (!ac_.lip_radiation) {
        c.lip_b0 = -1;
        c.lip_b1 = 0;
        c.lip_a1 = 0;
        return;
    }
    // Flanagan's piston load normalised by the lip section's impedance (acoustics.md, Titze).
    const double A = std::max(area[n_ - 1], kAreaFloor_m2);
    const double I = (2 / T / sc) * (8.0 / 3.0) * std::sqrt(A / (kPi * kPi * kPi));  // 2·fs·L_r/Z
    const double R = 128 / (9 * kPi * kPi);                                          // R_r/Z
    const double a0 = I * (R + 1) + R, a1 = R - I * (R + 1);
    c.lip_b0 = (I * (R - 1) - R) / a0;
    c.lip_b1 = -(I * (R - 1) + R) / a0;
    c.lip_a1 = a1 / a0;
}

void KellyLochbaumTract::setShape(const double* area_m2, double section_length_m, int ramp_samples) {
    if (!(section_length_m > 0)) throw std::invalid_argument("section length must be > 0");
    fs_ = ac_.sound_speed_m_s / (2 * section_length_m);
    computeCoefficients(area_m2, section_length_m, target_);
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
    step_.glottis_gain = (target_.glottis_gain - cur_.glottis_gain) / ramp_samples;
    step_.lip_b0 = (target_.lip_b0 - cur_.lip_b0) / ramp_samples;
    step_.lip_b1 = (target_.lip_b1 - cur_.lip_b1) / ramp_samples;
    step_.lip_a1 = (target_.lip_a1 - cur_.lip_a1) / ramp_samples;
    step_.lip_impedance = (target_.lip_impedance - cur_.lip_impedance) / ramp_samples;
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
}

void KellyLochbaumTract::tick(const double* glottal_flow, double* lip_flow, int count) {
    for (int i = 0; i < count; ++i) lip_flow[i] = tick(glottal_flow[i]);
}

}  // namespace glossa::acoustics
