// Voicing against an occlusion: what happens behind the closure of a voiced stop.
//
// While the tract is closed the glottal flow cannot leave by the lips: it fills the
// supraglottal cavity, whose walls yield. The cavity pressure P_s rises, the transglottal
// pressure P_L − P_s falls, and with it the glottal flow (∝ √ΔP for an orifice), so passive
// voicing fades within some 50–100 ms of closure (Rothenberg 1968; Westbury 1983; Stevens 1998,
// ch. 2 and 8). The walls' motion radiates the "voice bar": their volume velocity is the filling
// flow through the walls' mass and resistance, a low-pass at R_w/(2π·m_w) (≈ 170 Hz with
// Maeda's wall constants), radiated like the lips' flow (p = ρ/(4πr)·dU/dt).
//
// Model (one state each, sample by sample):
//   dP_s/dt = U_fill / C − P_s·open/τ_vent      C: the closed tract's compliance (walls + air)
//   drive   = √(max(0, (P_L − P_s − P_th)/(P_L − P_th)))   scales the glottal flow; the folds
//             stop below the phonation threshold pressure P_th
//   U_wall  = U_fill low-passed at the wall corner
// where U_fill is the part of the glottal flow the constriction does not pass and `open` ∈ [0, 1]
// is that passing fraction (the release vents the cavity in τ_vent).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {

struct ClosedTractSettings {
    bool enabled = true;
    double lung_pressure_pa = 800;  // 8 cmH₂O, conversational speech (Stevens 1998)
    double threshold_pa = 300;      // phonation threshold pressure, ≈ 3 cmH₂O (Titze 1988)
    // Compliance of the closed tract, walls and air (an assumption of the order Rothenberg and
    // Westbury estimate for passive walls, ≈ 1e-3 cm⁵/dyn): with ≈ 1e-4 m³/s of mean glottal flow
    // the cavity reaches lung pressure in ≈ 80 ms.
    double compliance_m3_pa = 1e-8;
    double vent_time_s = 0.002;  // the cavity empties this fast once open
    void validate() const {
        if (!(lung_pressure_pa > 0 && compliance_m3_pa > 0 && vent_time_s > 0 && threshold_pa >= 0 &&
              threshold_pa < lung_pressure_pa))
            throw std::invalid_argument(
                "closed-tract voicing: lung pressure, compliance and vent time must be > 0, "
                "the threshold within [0, lung pressure)");
    }
};

class ClosedTractVoicing {
public:
    ClosedTractVoicing(const ClosedTractSettings& s, double wall_corner_hz) : s_(s), corner_hz_(wall_corner_hz) {}

    void reset() {
        ps_ = 0;
        wall_flow_ = 0;
    }  // (the filter coefficient is kept)
    double cavityPressure_pa() const { return ps_; }
    // The factor on the glottal flow: 1 with the tract open, 0 once the transglottal pressure is
    // below the phonation threshold.
    double drive() const {
        if (!s_.enabled) return 1.0;
        const double span = s_.lung_pressure_pa - s_.threshold_pa;
        return std::sqrt(std::max(0.0, (span - ps_) / span));
    }

    // One sample of length T: the flow that fills the cavity and the fraction the constriction
    // passes; returns the walls' volume velocity (m³/s).
    double tick(double fill_m3_s, double open_fraction, double T) {
        if (!s_.enabled || (fill_m3_s == 0 && ps_ == 0 && wall_flow_ == 0)) return 0;  // an open tract: idle
        ps_ += T * fill_m3_s / s_.compliance_m3_pa;
        if (ps_ > 0) ps_ *= std::exp(-T * open_fraction / s_.vent_time_s);
        ps_ = std::clamp(ps_, 0.0, s_.lung_pressure_pa);
        if (ps_ < 1e-9) ps_ = 0;
        if (T != T_) {
            T_ = T;
            a_ = 1 - std::exp(-2 * std::numbers::pi * corner_hz_ * T);
        }
        wall_flow_ += a_ * (fill_m3_s - wall_flow_);
        if (fill_m3_s == 0 && std::abs(wall_flow_) < 1e-15) wall_flow_ = 0;
        return wall_flow_;
    }

private:
    ClosedTractSettings s_;
    double corner_hz_;
    double ps_ = 0, wall_flow_ = 0, T_ = -1, a_ = 0;
};

}  // namespace glossa::acoustics
