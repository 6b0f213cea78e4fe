// What every stop of rendered utterances does: build/tests/probe_stops [--contact nodes|curve]
//     [--targets TABLE] [--rate R] [--no-stiffening] [--stiffening S] SCORE…
// SCORE: a score file, an example's name (kak, kik, kuk, longer), or a generated utterance
// C1-V-C2 written like "kak:100:220:100" (the segments' durations in ms, 100 ms of silence
// around; "aka:200:100:200" is V–k–V likewise). One row per stop (synth::stopClosures):
//   score,rate,stop,start_s,end_s,occluded,onset_ms,release_ms,occluded_pct,longest_ms,
//   peak_contact_n,median_contact_n,penetration_mm,place_x_mm,place_y_mm,place_arc_mm,closed_without_contact,
//   then each muscle's peak force in N over the segment.
// onset_ms is the occlusion's start minus the segment's start, release_ms its end minus the
// segment's end (0 and 0: the occlusion is the segment).
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"
#include "glossa/synth/Speech_to_StopClosures.h"

using namespace glossa;

namespace {

scores::Score scoreNamed(const std::string& name) {
    const size_t colon = name.find(':');
    if (colon != std::string::npos) {  // P1P2P3:d1:d2:d3
        const std::string ph = name.substr(0, colon);
        std::vector<double> ms;
        std::stringstream ss(name.substr(colon + 1));
        for (std::string d; std::getline(ss, d, ':');) ms.push_back(std::atof(d.c_str()));
        std::vector<scores::Segment> segs{{0.0, 0.1, "_", 1}};
        double t = 0.1;
        for (size_t i = 0; i < ph.size() && i < ms.size(); ++i) {
            segs.push_back({t, t + ms[i] * 1e-3, std::string(1, ph[i]), static_cast<int>(i) + 2});
            t += ms[i] * 1e-3;
        }
        segs.push_back({t, t + 0.1, "_", 9});
        return scores::scoreFromSegments(segs, {}, name);
    }
    if (name.find('/') != std::string::npos || name.find('.') != std::string::npos) return scores::readScore(name);
    return scores::readScore(std::string(GLOSSA_SOURCE_DIR) + "/scores/examples/" + name + ".score");
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> names;
    std::string table = scores::defaultTargetTablePath();
    synth::SpeechSettings settings;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--contact" && k + 1 < argc)
            settings.simulation.forces.contact.surface =
                std::string(argv[++k]) == "curve" ? biomech::ContactSurface::curve : biomech::ContactSurface::nodes;
        else if (a == "--targets" && k + 1 < argc)
            table = argv[++k];
        else if (a == "--rate" && k + 1 < argc)
            settings.articulation.rate = std::atof(argv[++k]);
        else if (a == "--stiffening-law" && k + 1 < argc)
            settings.simulation.forces.muscle.stiffening = std::string(argv[++k]) == "isotropic"
                                                               ? biomech::MuscleLaw::Stiffening::isotropic
                                                               : biomech::MuscleLaw::Stiffening::fibre_shear;
        else if (a == "--stiffening" && k + 1 < argc)
            settings.simulation.forces.muscle.max_stiffening = std::atof(argv[++k]);
        else
            names.push_back(a);
    }
    if (names.empty()) names = {"kak", "kik", "kuk"};
    const auto model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const auto targets = scores::readTargetTable(table);
    std::printf(
        "score,rate,stop,start_s,end_s,occluded,onset_ms,release_ms,occluded_pct,longest_ms,peak_contact_n,"
        "median_contact_n,penetration_mm,place_x_mm,place_y_mm,place_arc_mm,closed_without_contact");
    for (const auto& m : model.muscles) std::printf(",%s_n", m.name.c_str());
    std::printf("\n");
    for (const auto& name : names) {
        const synth::Speech s = synth::scoreToSpeech(scoreNamed(name), targets, model, settings);
        const int bad = synth::closedFramesWithoutContact(s);
        for (const auto& c : synth::stopClosures(s, targets, model)) {
            std::printf("%s,%g,%s,%.3f,%.3f,%d,%.1f,%.1f,%.0f,%.1f,%.2f,%.2f,%.3f,%.1f,%.1f,%.1f,%d", name.c_str(),
                        settings.articulation.rate, c.phoneme.c_str(), c.start_s, c.end_s, c.occluded ? 1 : 0,
                        (c.onset_s - c.start_s) * 1e3, (c.release_s - c.end_s) * 1e3, 100 * c.occludedFraction(),
                        c.longest_s * 1e3, c.peak_contact_n, c.median_contact_n, c.peak_penetration_m * 1e3,
                        c.place_x_m * 1e3, c.place_y_m * 1e3, c.place_arc_m * 1e3, bad);
            for (double f : c.peak_muscle_force_n) std::printf(",%.1f", f);
            std::printf("\n");
        }
    }
}
