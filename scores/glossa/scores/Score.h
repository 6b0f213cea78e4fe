// Score: what a phonetician writes — contiguous timed phoneme segments and pitch points — read
// from glossa's plain-text score or from a Praat TextGrid.
//   text:      one segment per line `START_S END_S PHONEME` (seconds, contiguous, increasing),
//              `f0 TIME_S HZ` lines for pitch points, `#` starts a comment;
//   TextGrid:  the interval tier named `phones`, else the first interval tier; empty intervals
//              are silence; pitch points from a point tier named `f0` (marks in Hz).
// Phonemes: the French oral vowels i e ɛ a ɔ o u y ø œ ə (UTF-8 IPA or X-SAMPA i e E a O o u y 2 9
// @), the velar stops k g, and `_` (silence). Stored in their X-SAMPA spelling.
#pragma once
#include <string>
#include <vector>

namespace glossa::scores {

struct Segment {
    double start_s = 0, end_s = 0;
    std::string phoneme;  // X-SAMPA: i e E a O o u y 2 9 @ k g _
    int line = 0;         // where it was read (for messages)
};

struct PitchPoint {
    double time_s = 0, f0_hz = 0;
    int line = 0;  // where it was read (for messages)
};

struct Score {
    std::string file;
    std::vector<Segment> segments;  // contiguous, increasing
    std::vector<PitchPoint> pitch;  // increasing time; empty: the default contour
    double duration_s() const { return segments.empty() ? 0.0 : segments.back().end_s - segments.front().start_s; }
};

// The X-SAMPA name of a phoneme written in IPA or X-SAMPA, or "" if glossa does not know it.
std::string canonicalPhoneme(const std::string& written);

// Reads a score; a file starting with Praat's `File type = "ooTextFile"` is read as a TextGrid.
// Every problem is an InputError at FILE:LINE.
Score readScore(const std::string& path);
Score parseScore(const std::string& text, const std::string& name);
// A score from segments and pitch points given as values (phonemes as written, IPA or X-SAMPA;
// `line` = the item's place for messages), with the readers' checks: NAME:LINE errors.
Score scoreFromSegments(const std::vector<Segment>& segments, const std::vector<PitchPoint>& pitch,
                        const std::string& name);

}  // namespace glossa::scores

namespace glossa::scores {

// A Praat long-text TextGrid with an interval tier `phones` holding the segments (IPA labels,
// `_` as an empty interval) over xmin..xmax, and, when given, a point tier `f0` (marks in Hz),
// so that readScore gives the same score back.
std::string formatTextGrid(const std::vector<Segment>& segments, double xmin_s, double xmax_s,
                           const std::vector<PitchPoint>& pitch = {});

// The IPA spelling of an X-SAMPA phoneme glossa knows ("" for silence).
std::string ipaPhoneme(const std::string& xsampa);

}  // namespace glossa::scores
