// PhonemeTargets: what each phoneme asks of the articulators — a λ target per tongue muscle
// (offset from rest, m; negative = activation; Perrier et al. 2003), a lip-tube target (Maeda's
// lip opening and protrusion) and a glottal setting — plus the command timing. Read from a
// documented TOML file (scores/data/targets.toml is glossa's table).
// /k/ and /g/ have virtual targets: λ values that would put the dorsum beyond the palate, so the
// contact with the wall shapes the closure (Perrier et al. 2003, §2.4).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "glossa/LipTube.h"
#include "glossa/scores/Score.h"

namespace glossa::scores {

enum class Glottis { voiced, voiceless, silent };

struct PhonemeTarget {
    std::map<std::string, double> lambda_offset_m;  // muscles not named stay at rest (0)
    LipTube lips;                                   // the lip tube (file: lip_height_mm, lip_width_mm, lip_length_mm)
    Glottis glottis = Glottis::voiced;
    bool stop = false;        // a stop: the score's segment is its closure, from occlusion to release
    double aspiration_s = 0;  // stops: voice onset delay after the segment's end (aspiration)
    // Command timing of this phoneme, when it has its own (file: lead_ms, release_lead_ms):
    //   lead: its command switches this long before its segment starts (else the table's);
    //   release_lead (stops): the next segment's command switches this long before the stop's
    //     segment ends — how long the release takes after the command leaves the stop.
    // A stop planned on utterances (`glossa fit k --closure --contexts …`) has both, so that its
    // occlusion begins with its segment and its release ends it.
    std::optional<double> lead_s, release_lead_s;
    std::string source;  // where the numbers come from
};

struct CommandTiming {
    double transition_s = 0.06;    // λ moves from one target to the next in this time (constant rate)
    double lead_s = 0.04;          // a command switches this long before its segment starts
    double voicing_ramp_s = 0.02;  // voicing rises/falls over this time around boundaries
    void validate() const;         // throws std::invalid_argument
};

struct TargetTable {
    std::string file;
    CommandTiming timing;
    std::map<std::string, PhonemeTarget> phonemes;              // X-SAMPA name → target
    std::vector<std::string> muscles;                           // every muscle named anywhere, sorted
    const PhonemeTarget& at(const std::string& phoneme) const;  // throws std::out_of_range
};

// Reads a target table; every problem is an InputError at FILE:LINE. Phoneme names may be IPA or
// X-SAMPA; `_` (silence) must be present.
TargetTable readTargetTable(const std::string& path);
TargetTable parseTargetTable(const std::string& text, const std::string& name);

// One phoneme's entry as the table's TOML (`[phoneme.X]`, source, lambda_mm, lips; stop,
// glottis and aspiration where they differ from a vowel's), λ and lips to 0.1 mm, aspiration to
// 1 ms: what `glossa fit` writes, and what parseTargetTable reads back to the same target.
std::string formatTargetEntry(const std::string& phoneme, const PhonemeTarget& target);

// The entry a fit starts from: `start` in any spelling, or the phoneme's own when `start` is
// empty; an InputError naming `start_option` (the setting that gave it, "--start") when `start`
// is no phoneme, naming the table when it has no such entry.
const PhonemeTarget& startEntry(const TargetTable& table, const std::string& phoneme, const std::string& start,
                                const std::string& start_option);

// A fit's start written out, so that the fit's recorded command reproduces it without the table
// it came from (`glossa fit --start-lambda`, `--start-lips`, `--start-timing`): λ offsets as
// "GGP=-3.9,STY=-21.1" (mm, 0.1 mm; "rest" when none), the lip tube as "HEIGHT,WIDTH,LENGTH"
// (mm, 0.1 mm), a stop's timing as "LEAD,RELEASE_LEAD" (ms). The readers throw InputError
// naming `option` at line 0.
std::string startLambdaText(const PhonemeTarget& t);
std::string startLipsText(const PhonemeTarget& t);
std::string startTimingText(const PhonemeTarget& t, const CommandTiming& table_timing);
void readStartLambda(const std::string& text, const std::string& option, PhonemeTarget& t);
void readStartLips(const std::string& text, const std::string& option, PhonemeTarget& t);
void readStartTiming(const std::string& text, const std::string& option, PhonemeTarget& t);

// Every phoneme of the score has a target in the table, else an InputError at the score's
// FILE:LINE naming the table.
void requireTargets(const Score& score, const TargetTable& table);

// glossa's own table (scores/data/targets.toml; installed: share/glossa/targets.toml, see
// glossa/DataFiles.h).
std::string defaultTargetTablePath();

}  // namespace glossa::scores
