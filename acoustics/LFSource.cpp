#include "glossa/acoustics/LFSource.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {

LFPulse::LFPulse(double rd) : rd_(rd) {
    if (!(rd >= 0.3 && rd <= 2.7)) throw std::invalid_argument("LF Rd must be within 0.3..2.7 (Fant 1995)");
    // Rd → timing parameters (Fant 1995), period T0 = 1.
    const double ra = (-1 + 4.8 * rd) / 100, rk = (22.4 + 11.8 * rd) / 100;
    const double rg = (rk / 4) * (0.5 + 1.2 * rk) / (0.11 * rd - ra * (0.5 + 1.2 * rk));
    tp_ = 1 / (2 * rg);
    te_ = tp_ * (1 + rk);
    ta_ = ra;
    if (!(te_ < 1 && ta_ > 0)) throw std::invalid_argument("LF Rd gives an invalid pulse");
    wg_ = std::numbers::pi / tp_;
    // ε·ta = 1 − exp(−ε(1 − te)) by Newton, from ε = 1/ta.
    eps_ = 1 / ta_;
    for (int i = 0; i < 50; ++i) {
        const double ex = std::exp(-eps_ * (1 - te_));
        const double g = eps_ * ta_ - 1 + ex, dg = ta_ - (1 - te_) * ex;
        eps_ -= g / dg;
    }
    // α from zero net flow over the period (bisection: rawFlow(1) decreases with α).
    auto net = [&](double a) {
        alpha_ = a;
        e0_ = -1 / (std::exp(a * te_) * std::sin(wg_ * te_));
        return rawFlow(1);
    };
    double lo = -20, hi = 20;
    while (net(hi) > 0 && hi < 1e4) hi *= 2;
    while (net(lo) < 0 && lo > -1e4) lo *= 2;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) > 0 ? lo : hi) = mid;
    }
    net(0.5 * (lo + hi));
    // Peak flow is where the derivative crosses zero, at t = tp.
    peak_ = rawFlow(tp_);
    table_.resize(kTable + 1);
    for (int i = 0; i <= kTable; ++i) table_[i] = exactFlow(static_cast<double>(i) / kTable);
}

// ∫₀ᵗ E, with Ee = 1 and T0 = 1.
double LFPulse::rawFlow(double t) const {
    const double a = alpha_, w = wg_;
    auto open = [&](double x) {
        return e0_ * (std::exp(a * x) * (a * std::sin(w * x) - w * std::cos(w * x)) + w) / (a * a + w * w);
    };
    if (t <= te_) return open(t);
    const double tail = std::exp(-eps_ * (1 - te_));
    const double x = t - te_;
    return open(te_) - ((1 - std::exp(-eps_ * x)) / eps_ - x * tail) / (eps_ * ta_);
}

double LFPulse::exactFlow(double phase) const { return std::max(0.0, rawFlow(phase)) / peak_; }

double LFPulse::derivative(double phase) const {
    if (phase <= te_) return e0_ * std::exp(alpha_ * phase) * std::sin(wg_ * phase) / peak_;
    return -(std::exp(-eps_ * (phase - te_)) - std::exp(-eps_ * (1 - te_))) / (eps_ * ta_) / peak_;
}

}  // namespace glossa::acoustics
