#include "glossa/synth/Speech_to_StopClosures.h"

#include <algorithm>
#include <cmath>

#include "glossa/acoustics/TractAcoustics.h"
#include "glossa/biomech/Polyline.h"
#include "glossa/synth/VocalTract.h"

namespace glossa::synth {

namespace {

struct Interval {
    double from_s, to_s;
};

// The occluded intervals of the narrowest section's area, linear between frames.
std::vector<Interval> occlusions(const Speech& sp) {
    const double thr = acoustics::kOcclusionArea_m2;
    const auto& t = sp.areas.time_s;
    std::vector<double> a;
    for (const auto& f : sp.areas.frames) a.push_back(f.minArea_m2());
    std::vector<Interval> out;
    auto crossing = [&](size_t k) { return t[k] + (thr - a[k]) / (a[k + 1] - a[k]) * (t[k + 1] - t[k]); };
    for (size_t k = 0; k < a.size(); ++k) {
        if (a[k] >= thr) continue;
        Interval iv{k == 0 ? t[0] : crossing(k - 1), 0};
        while (k + 1 < a.size() && a[k + 1] < thr) ++k;
        iv.to_s = k + 1 < a.size() ? crossing(k) : t[k];
        out.push_back(iv);
    }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

double palateForce(const biomech::TongueFrame& f) {
    return f.wall_contact_force_n.empty() ? f.contact_force_n : f.wall_contact_force_n.front();
}

void measureContact(const Speech& sp, StopClosure& c) {
    std::vector<double> forces;
    for (size_t k = 0; k < sp.frames.size(); ++k) {
        const biomech::TongueFrame& f = sp.frames[k];
        if (f.time_s >= c.start_s && f.time_s <= c.end_s) {
            c.peak_penetration_m = std::max(c.peak_penetration_m, f.penetration_m);
            for (size_t m = 0; m < f.muscle_force_n.size(); ++m)
                c.peak_muscle_force_n[m] = std::max(c.peak_muscle_force_n[m], f.muscle_force_n[m]);
        }
        if (c.occluded && f.time_s >= c.onset_s && f.time_s <= c.release_s &&
            sp.areas.frames[k].minArea_m2() < acoustics::kOcclusionArea_m2)
            forces.push_back(palateForce(f));
    }
    if (!forces.empty()) c.peak_contact_n = *std::max_element(forces.begin(), forces.end());
    c.median_contact_n = median(forces);
}

// Where the stop is made: at the frame nearest the occlusion's middle, the middle of the longest
// run of occluded grid lines along the outer wall (a closure spans several lines; its narrowest
// line alone would be the run's first, the one nearest the glottis). Without an occluded line in
// that frame, the narrowest one.
void placeOf(const Speech& sp, const VocalTract& tract, const biomech::TongueModel& model, StopClosure& c) {
    const double mid = 0.5 * (c.onset_s + c.release_s);
    size_t k = 0;
    for (size_t j = 1; j < sp.frames.size(); ++j)
        if (std::abs(sp.frames[j].time_s - mid) < std::abs(sp.frames[k].time_s - mid)) k = j;
    std::vector<acoustics::SagittalCut> cuts;
    tract.areaFunction(sp.frames[k].x, LipTube{}, &cuts);
    const auto& wall = model.walls.front().points_m;
    auto arc = [&](size_t i) { return biomech::arcPositionOnPolyline(wall, {cuts[i].outer.x_m, cuts[i].outer.y_m}); };
    size_t best_from = 0, best_to = 0;  // [from, to) of the longest occluded run; the glottis (cut 0) left out
    for (size_t i = 1; i < cuts.size(); ++i) {
        if (cuts[i].area_m2 >= acoustics::kOcclusionArea_m2) continue;
        size_t j = i;
        while (j < cuts.size() && cuts[j].area_m2 < acoustics::kOcclusionArea_m2) ++j;
        if (j - i > best_to - best_from) best_from = i, best_to = j;
        i = j;
    }
    if (best_to == best_from) {
        best_from =
            static_cast<size_t>(std::min_element(cuts.begin() + 1, cuts.end(),
                                                 [](const auto& a, const auto& b) { return a.area_m2 < b.area_m2; }) -
                                cuts.begin());
        best_to = best_from + 1;
    }
    c.place_arc_m = 0.5 * (arc(best_from) + arc(best_to - 1));
    const Eigen::Vector2d p = biomech::pointAtArcPosition(wall, c.place_arc_m);
    c.place_x_m = p.x();
    c.place_y_m = p.y();
}

}  // namespace

std::vector<StopClosure> stopClosures(const Speech& sp, const scores::TargetTable& targets,
                                      const biomech::TongueModel& model) {
    const std::vector<Interval> occ = occlusions(sp);
    const VocalTract tract(model);
    std::vector<StopClosure> out;
    const auto& segs = sp.articulation.segments;
    for (size_t i = 0; i < segs.size(); ++i) {
        if (!targets.at(segs[i].phoneme).stop) continue;
        StopClosure c;
        c.phoneme = segs[i].phoneme;
        c.segment = static_cast<int>(i);
        c.start_s = segs[i].start_s;
        c.end_s = segs[i].end_s;
        c.peak_muscle_force_n.assign(model.muscles.size(), 0.0);
        for (const Interval& iv : occ) {
            const double a = std::max(iv.from_s, c.start_s), b = std::min(iv.to_s, c.end_s);
            if (b <= a) continue;
            c.onset_s = c.occluded ? std::min(c.onset_s, iv.from_s) : iv.from_s;
            c.release_s = c.occluded ? std::max(c.release_s, iv.to_s) : iv.to_s;
            c.occluded = true;
            c.occluded_s += b - a;
            c.longest_s = std::max(c.longest_s, iv.to_s - iv.from_s);
        }
        measureContact(sp, c);
        if (c.occluded) placeOf(sp, tract, model, c);
        out.push_back(c);
    }
    return out;
}

int closedFramesWithoutContact(const Speech& sp) {
    int n = 0;
    for (size_t k = 0; k < sp.frames.size(); ++k) {
        const auto& area = sp.areas.frames[k].area_m2;
        // The lip tube (the last two sections) closes without the tongue; the rest is the tongue's.
        const auto tongue_end = area.size() >= 2 ? area.end() - 2 : area.end();
        const bool closed = std::find(area.begin(), tongue_end, 0.0) != tongue_end;
        if (closed && !(sp.frames[k].contact_force_n > 0)) ++n;
    }
    return n;
}

}  // namespace glossa::synth
