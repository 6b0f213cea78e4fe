#include "glossa/scores/Score_to_Articulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glossa/PiecewiseLinear.h"

namespace glossa::scores {

namespace {

// Breakpoints of a vector-valued ramp sequence (λ or lips): `rampTo` starts a ramp at t from the
// value the previous ramps give there, cutting an unfinished ramp short.
struct Ramps {
    std::vector<double> t;
    std::vector<std::vector<double>> v;

    void rampTo(double start, double duration, const std::vector<double>& target) {
        const std::vector<double> from = interpolateRows(t, v, start);
        while (!t.empty() && t.back() >= start - 1e-12) {
            t.pop_back();
            v.pop_back();
        }
        t.push_back(start);
        v.push_back(from);
        t.push_back(start + duration);
        v.push_back(target);
    }
};

std::vector<double> lambdaTarget(const PhonemeTarget& p, const std::vector<std::string>& muscles) {
    std::vector<double> out;
    for (const auto& m : muscles) {
        const auto it = p.lambda_offset_m.find(m);
        out.push_back(it == p.lambda_offset_m.end() ? 0.0 : it->second);
    }
    return out;
}

// The lip tube as a row of Ramps, and back: the one place that knows the order.
std::vector<double> lipRow(const LipTube& l) { return {l.opening_height_m, l.opening_width_m, l.length_m}; }
LipTube lipTube(const std::vector<double>& row) {
    return {.length_m = row[2], .opening_height_m = row[0], .opening_width_m = row[1]};
}

}  // namespace

// Voicing and aspiration: a level per segment, ramps centred on the boundaries. A voiceless
// stop opens the glottis from its middle on (the abduction peaks near the release; Löfqvist
// 1980): aspiration noise is silent while the tract is closed (the source is in series with the
// occlusion) and sounds from the release, wherever the tongue makes it, until the voice returns
// `aspiration` after the release (the stop's release_s when given, else its segment's end; the
// middle of the voicing ramp, as at every other boundary).
std::vector<GlottalPoint> glottalPlan(const std::vector<Segment>& segs, const TargetTable& table, double scale,
                                      const std::vector<double>& release_s) {
    const double ramp = table.timing.voicing_ramp_s * scale, edge = 0.005 * scale;
    std::vector<GlottalPoint> g;
    auto add = [&](double t, double voicing, double aspiration) {
        if (!g.empty() && t <= g.back().time_s + 1e-9) t = g.back().time_s + 1e-6;
        g.push_back({t, voicing, aspiration});
    };
    auto voiced = [&](const Segment& s) { return table.at(s.phoneme).glottis == Glottis::voiced ? 1.0 : 0.0; };
    add(segs.front().start_s, voiced(segs.front()), 0);
    for (size_t i = 0; i < segs.size(); ++i) {
        const PhonemeTarget& p = table.at(segs[i].phoneme);
        const double from = voiced(segs[i]), b = segs[i].end_s;
        const bool aspirated = p.stop && p.glottis == Glottis::voiceless;
        if (aspirated) {
            const double mid = 0.5 * (segs[i].start_s + b);
            add(mid, from, 0);
            add(mid + edge, from, 1);
        }
        if (i + 1 == segs.size()) {
            if (aspirated) { add(b, from, 1); }
            break;
        }
        const double to = voiced(segs[i + 1]);
        if (aspirated) {
            const double vot = p.aspiration_s * scale;
            const double r = i < release_s.size() && std::isfinite(release_s[i]) ? release_s[i] : b;
            const double half = std::max(edge, 0.5 * ramp), back = r + vot;  // the voice's return: its ramp's middle
            add(std::max(back - half, 0.5 * (segs[i].start_s + b) + 2 * edge), from, 1);
            add(back + half, to, 0);
        } else if (from != to) {
            add(b - 0.5 * ramp, from, 0);
            add(b + 0.5 * ramp, to, 0);
        }
    }
    add(segs.back().end_s, voiced(segs.back()), 0);
    return g;
}

void ArticulationSettings::validate() const {
    if (!(rate >= kMinRate && rate <= kMaxRate)) {
        char text[64];
        std::snprintf(text, sizeof text, "the rate must be within %g..%g", kMinRate, kMaxRate);
        throw std::invalid_argument(text);
    }
    if (!(default_f0_start_hz > 20 && default_f0_end_hz > 20))
        throw std::invalid_argument("default F0 must exceed 20 Hz");
}

LipTube Articulation::lipsAt(double t) const {
    const PiecewiseLinear p = PiecewiseLinear::at(lips, t, &LipPoint::time_s);
    const LipTube &a = lips[p.lo].tube, &b = lips[p.hi].tube;
    return {.length_m = p.mix(a.length_m, b.length_m),
            .opening_height_m = p.mix(a.opening_height_m, b.opening_height_m),
            .opening_width_m = p.mix(a.opening_width_m, b.opening_width_m)};
}

Articulation scoreToArticulation(const Score& score, const TargetTable& table, const ArticulationSettings& settings) {
    settings.validate();
    table.timing.validate();
    if (score.segments.empty()) throw std::invalid_argument("the score has no segments");
    const double scale = 1.0 / settings.rate, t0 = score.segments.front().start_s;
    auto when = [&](double t) { return (t - t0) * scale; };  // outputs count from the first boundary
    Articulation a;
    for (Segment s : score.segments) {
        table.at(s.phoneme);  // throws for a phoneme without a target
        s.start_s = when(s.start_s);
        s.end_s = when(s.end_s);
        a.segments.push_back(s);
    }
    a.start_s = a.segments.front().start_s;
    a.end_s = a.segments.back().end_s;
    // 1. λ and lip ramps, from rest.
    a.lambda.muscles = table.muscles;
    const PhonemeTarget& rest = table.at("_");
    Ramps lam{{a.start_s}, {std::vector<double>(table.muscles.size(), 0.0)}};
    Ramps lip{{a.start_s}, {lipRow(rest.lips)}};
    const double command_scale = settings.transitions == Transitions::scaled ? scale : 1.0;
    const double transition = table.timing.transition_s * command_scale;
    for (size_t i = 0; i < a.segments.size(); ++i) {
        const Segment& s = a.segments[i];
        const PhonemeTarget& p = table.at(s.phoneme);
        const PhonemeTarget* before = i > 0 ? &table.at(a.segments[i - 1].phoneme) : nullptr;
        const double lead = before && before->stop && before->release_lead_s ? *before->release_lead_s
                            : p.lead_s                                       ? *p.lead_s
                                                                             : table.timing.lead_s;
        // Switches never go back in time: a short segment's command may be overtaken at once.
        const double t = std::max(a.switch_s.empty() ? a.start_s : a.switch_s.back(), s.start_s - lead * command_scale);
        a.switch_s.push_back(std::max(a.start_s, t));
        lam.rampTo(a.switch_s.back(), transition, lambdaTarget(p, table.muscles));
        lip.rampTo(a.switch_s.back(), transition, lipRow(p.lips));
    }
    a.lambda.time_s = lam.t;
    a.lambda.offset_m = lam.v;
    for (size_t i = 0; i < lip.t.size(); ++i) a.lips.push_back({lip.t[i], lipTube(lip.v[i])});
    // 2. Glottis and pitch.
    a.glottis = glottalPlan(a.segments, table, scale);
    for (const PitchPoint& p : score.pitch) a.pitch.push_back({when(p.time_s), p.f0_hz});
    if (a.pitch.empty()) a.pitch = {{a.start_s, settings.default_f0_start_hz}, {a.end_s, settings.default_f0_end_hz}};
    return a;
}

}  // namespace glossa::scores
