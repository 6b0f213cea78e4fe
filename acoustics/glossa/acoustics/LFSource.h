// LFSource: glottal volume velocity from the Liljencrants–Fant model (Fant, Liljencrants & Lin
// 1985) with the one-parameter Rd shape (Fant 1995):
//   Ra = (−1 + 4.8 Rd)/100,  Rk = (22.4 + 11.8 Rd)/100,
//   Rg = (Rk/4)(0.5 + 1.2 Rk) / (0.11 Rd − Ra (0.5 + 1.2 Rk)),
//   tp = T0/(2 Rg), te = tp (1 + Rk), ta = Ra T0.
// The flow derivative is E0·e^{αt}·sin(πt/tp) up to te, then the exponential return phase
// −(Ee/(ε ta))·(e^{−ε(t−te)} − e^{−ε(T0−te)}); ε and α follow from continuity at te and zero net
// flow over the period. The flow itself (integrated in closed form) is what the tract is driven
// with; it is normalised to a peak of 1 and scaled by the caller.
#pragma once
#include <vector>

namespace glossa::acoustics {

class LFPulse {
public:
    explicit LFPulse(double rd = 1.2);
    double rd() const { return rd_; }
    // Flow at phase φ ∈ [0, 1) of the period, normalised so that the peak flow is 1 (from a
    // table of kTable points, linearly interpolated: error < 2e-5 of the peak, −94 dB).
    double flow(double phase) const {
        const double p = phase * kTable;
        const int i = static_cast<int>(p);
        if (i >= kTable) return table_[kTable];
        return table_[i] + (p - i) * (table_[i + 1] - table_[i]);
    }
    // The same in closed form.
    double exactFlow(double phase) const;
    // Flow derivative at phase φ, per unit period, with the same normalisation.
    double derivative(double phase) const;
    double openQuotient() const { return te_; }

private:
    double rawFlow(double t) const;
    static constexpr int kTable = 8192;
    std::vector<double> table_;
    double rd_, tp_, te_, ta_, wg_, alpha_, eps_, e0_, peak_;
};

// The phase of a glottal cycle driven by a (time-varying) F0.
class GlottalPhase {
public:
    void reset() { phase_ = 0; }
    // Advance by dt seconds at f0_hz; true when a new period starts in this step.
    bool advance(double f0_hz, double dt_s) {
        phase_ += f0_hz * dt_s;
        if (phase_ < 1) return false;
        phase_ -= static_cast<double>(static_cast<long>(phase_));
        return true;
    }
    double phase() const { return phase_; }

private:
    double phase_ = 0;
};

}  // namespace glossa::acoustics
