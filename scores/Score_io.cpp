#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "TextGridTiers.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/scores/Score.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::scores {
namespace {

constexpr double kTimeTolerance_s = 1e-6;  // boundaries closer than this are the same time

std::string shortest(double x) {  // the shortest text that reads back as x
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

// Checks the segments: known phonemes, non-negative, increasing, contiguous.
void validate(const Score& s) {
    if (s.segments.empty()) throw InputError(s.file, 0, "no segments");
    for (size_t i = 0; i < s.segments.size(); ++i) {
        const Segment& g = s.segments[i];
        if (g.start_s < 0) throw InputError(s.file, g.line, "negative time");
        if (!(g.end_s > g.start_s)) throw InputError(s.file, g.line, "a segment must end after it starts");
        if (i > 0) {
            const double prev = s.segments[i - 1].end_s;
            if (g.start_s < prev - kTimeTolerance_s) throw InputError(s.file, g.line, "overlaps the previous segment");
            if (g.start_s > prev + kTimeTolerance_s) throw InputError(s.file, g.line, "gap after the previous segment");
        }
    }
    for (const PitchPoint& p : s.pitch)
        if (p.time_s > s.segments.back().end_s + kTimeTolerance_s)
            throw InputError(s.file, p.line, "pitch point after the score's end");
}

double number(const std::string& field, const std::string& file, int line, const char* what) {
    double v;
    if (!parseFiniteDouble(field, v))
        throw InputError(file, line, std::string("'") + field + "' is not a number (" + what + ")");
    return v;
}

// A pitch point after those of `s`: non-negative time, 40..800 Hz, increasing.
void checkPitchPoint(const Score& s, const PitchPoint& p) {
    if (p.time_s < 0) throw InputError(s.file, p.line, "negative time");
    if (!(p.f0_hz >= 40 && p.f0_hz <= 800)) throw InputError(s.file, p.line, "F0 must be within 40..800 Hz");
    if (!s.pitch.empty() && p.time_s <= s.pitch.back().time_s)
        throw InputError(s.file, p.line, "pitch times must increase");
}

Score parseText(const std::string& text, const std::string& name) {
    Score s;
    s.file = name;
    std::istringstream in(text);
    std::string raw;
    for (int line = 1; std::getline(in, raw); ++line) {
        std::string l(trim(raw.substr(0, raw.find('#'))));
        if (l.empty()) continue;
        std::istringstream fs(l);
        std::vector<std::string> f;
        for (std::string w; fs >> w;) f.push_back(w);
        if (f.empty()) continue;  // only blanks trim() keeps (vertical tab, form feed)
        if (f[0] == "f0") {
            if (f.size() != 3) throw InputError(name, line, "expected `f0 TIME_S HZ`");
            const PitchPoint p{number(f[1], name, line, "time"), number(f[2], name, line, "F0"), line};
            checkPitchPoint(s, p);
            s.pitch.push_back(p);
            continue;
        }
        if (f.size() != 3) throw InputError(name, line, "expected `START_S END_S PHONEME`");
        Segment g{number(f[0], name, line, "start"), number(f[1], name, line, "end"), canonicalPhoneme(f[2]), line};
        if (g.phoneme.empty()) throw InputError(name, line, "unknown phoneme '" + f[2] + "'");
        s.segments.push_back(g);
    }
    return s;
}

// The score in a TextGrid's tiers (scores/TextGrid.h; either of Praat's text formats). The phones
// come from the chosen interval tier only (other tiers may hold words); pitch from a point tier
// named `f0` whose marks are F0 values in Hz (what formatTextGrid writes).
Score scoreFromTiers(const std::vector<TextGridTier>& tiers, const std::string& name) {
    const TextGridTier* chosen = nullptr;
    for (const auto& t : tiers)
        if (t.isInterval() && t.name == "phones") chosen = &t;
    for (const auto& t : tiers)
        if (!chosen && t.isInterval()) chosen = &t;
    if (!chosen) throw InputError(name, 0, "the TextGrid has no interval tier");
    Score s;
    s.file = name;
    for (const TextGridItem& it : chosen->items) {
        const std::string ph = it.text.empty() ? "_" : canonicalPhoneme(it.text);
        if (ph.empty()) throw InputError(name, it.line, "unknown phoneme '" + it.text + "'");
        s.segments.push_back({it.xmin_s, it.xmax_s, ph, it.line});
    }
    for (const auto& t : tiers)
        if (t.tier_class == "TextTier" && t.name == "f0")
            for (const TextGridItem& it : t.items) {
                const double hz = number(it.text, name, it.line, "F0 in Hz");
                if (!(hz >= 40 && hz <= 800)) throw InputError(name, it.line, "F0 must be within 40..800 Hz");
                if (!s.pitch.empty() && it.xmin_s <= s.pitch.back().time_s)
                    throw InputError(name, it.line, "pitch times must increase");
                s.pitch.push_back({it.xmin_s, hz, it.line});
            }
    return s;
}

}  // namespace

std::string canonicalPhoneme(const std::string& w) {
    static const std::map<std::string, std::string> table = {
        {"i", "i"}, {"e", "e"}, {"E", "E"}, {"ɛ", "E"}, {"a", "a"}, {"O", "O"}, {"ɔ", "O"},
        {"o", "o"}, {"u", "u"}, {"y", "y"}, {"2", "2"}, {"ø", "2"}, {"9", "9"}, {"œ", "9"},
        {"@", "@"}, {"ə", "@"}, {"k", "k"}, {"g", "g"}, {"ɡ", "g"}, {"_", "_"}};
    const auto it = table.find(w);
    return it == table.end() ? std::string() : it->second;
}

Score parseScore(const std::string& text, const std::string& name) {
    if (text.find('\0') != std::string::npos) throw InputError(name, 1, "not a text file (contains NUL bytes)");
    const bool textgrid = looksLikeTextGrid(text);
    Score s = !textgrid               ? parseText(text, name)
              : isShortTextGrid(text) ? scoreFromTiers(readShortTextGridTiers(text, name), name)
                                      : scoreFromTiers(parseTextGridTiers(text, name), name);
    validate(s);
    return s;
}

Score readScore(const std::string& path) { return parseScore(readTextFile(path), path); }

Score scoreFromSegments(const std::vector<Segment>& segments, const std::vector<PitchPoint>& pitch,
                        const std::string& name) {
    Score s;
    s.file = name;
    for (Segment g : segments) {
        const std::string written = g.phoneme;
        g.phoneme = canonicalPhoneme(written);
        if (g.phoneme.empty()) throw InputError(name, g.line, "unknown phoneme '" + written + "'");
        s.segments.push_back(g);
    }
    for (const PitchPoint& p : pitch) {
        checkPitchPoint(s, p);
        s.pitch.push_back(p);
    }
    validate(s);
    return s;
}

std::string ipaPhoneme(const std::string& x) {
    static const std::map<std::string, std::string> table = {{"E", "ɛ"}, {"O", "ɔ"}, {"2", "ø"},
                                                             {"9", "œ"}, {"@", "ə"}, {"_", ""}};
    const auto it = table.find(x);
    return it == table.end() ? x : it->second;
}

std::string formatTextGrid(const std::vector<Segment>& segments, double xmin_s, double xmax_s,
                           const std::vector<PitchPoint>& pitch) {
    std::ostringstream o;
    const std::string a = shortest(xmin_s), b = shortest(xmax_s);
    o << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = " << a << "\nxmax = " << b
      << "\ntiers? <exists>\nsize = " << (pitch.empty() ? 1 : 2)
      << "\nitem []:\n    item [1]:\n        class = \"IntervalTier\"\n"
      << "        name = \"phones\"\n        xmin = " << a << "\n        xmax = " << b
      << "\n        intervals: size = " << segments.size() << "\n";
    for (size_t i = 0; i < segments.size(); ++i)
        o << "        intervals [" << i + 1 << "]:\n            xmin = " << shortest(segments[i].start_s)
          << "\n            xmax = " << shortest(segments[i].end_s) << "\n            text = \""
          << ipaPhoneme(segments[i].phoneme) << "\"\n";
    if (!pitch.empty()) {
        o << "    item [2]:\n        class = \"TextTier\"\n        name = \"f0\"\n        xmin = " << a
          << "\n        xmax = " << b << "\n        points: size = " << pitch.size() << "\n";
        for (size_t i = 0; i < pitch.size(); ++i)
            o << "        points [" << i + 1 << "]:\n            number = " << shortest(pitch[i].time_s)
              << "\n            mark = \"" << shortest(pitch[i].f0_hz) << "\"\n";
    }
    return o.str();
}

}  // namespace glossa::scores
