#include "glossa/synth/CheckSuite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <toml++/toml.h>

#include "glossa/CsvTable.h"
#include "glossa/DurationLimit.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::synth {

namespace {

int lineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

Expectation readExpectation(const toml::table& t, const std::string& file) {
    Expectation e;
    e.line = lineOf(t);
    for (const auto& [key, node] : t) {
        const std::string k(key.str());
        if (k == "segment") {
            const std::string s = node.value_or(std::string());
            e.segment = scores::canonicalPhoneme(s);
            if (e.segment.empty()) throw InputError(file, lineOf(node), "unknown phoneme '" + s + "'");
        } else if (k == "occurrence") {
            const auto v = node.value<int64_t>();
            if (!v || *v < 1) throw InputError(file, lineOf(node), "occurrence must be a whole number ≥ 1");
            e.occurrence = static_cast<int>(*v);
        } else if (k == "source") {
            e.source = node.value_or(std::string());
            if (e.source != "audio" && e.source != "area")
                throw InputError(file, lineOf(node), "source must be \"audio\" or \"area\"");
        } else if (k == "closure") {
            if (!node.is_boolean()) throw InputError(file, lineOf(node), "closure must be true or false");
            e.closure = node.value_or(false) ? 1 : 0;
        } else if (k.size() == 5 && k[0] == 'F' && k[1] >= '1' && k[1] <= '4' && k.substr(2) == "_hz") {
            const toml::array* a = node.as_array();
            const auto lo = a && a->size() == 2 ? (*a)[0].value<double>() : std::nullopt;
            const auto hi = a && a->size() == 2 ? (*a)[1].value<double>() : std::nullopt;
            if (!lo || !hi || !(*lo >= 0 && *lo <= *hi))
                throw InputError(file, lineOf(node), k + " must be [lo, hi] with 0 ≤ lo ≤ hi (Hz)");
            e.formants.push_back({k[1] - '0', *lo, *hi});
        } else {
            throw InputError(file, lineOf(node), "unknown key '" + k + "' in [[case.expect]]");
        }
    }
    if (e.segment.empty()) throw InputError(file, e.line, "an expectation needs a segment");
    if (e.formants.empty() && e.closure < 0)
        throw InputError(file, e.line, "an expectation needs F1_hz…F4_hz or closure");
    return e;
}

CheckCase readCase(const toml::table& t, const std::string& file) {
    CheckCase c;
    c.line = lineOf(t);
    for (const auto& [key, node] : t) {
        const std::string k(key.str());
        if (k == "name")
            c.name = node.value_or(std::string());
        else if (k == "score") {
            const std::string s = node.value_or(std::string());
            if (s.empty()) throw InputError(file, lineOf(node), "score must be a file name");
            const std::string p = (std::filesystem::path(file).parent_path() / s).string();
            if (const std::string problem = inputFileProblem(p); !problem.empty())
                throw InputError(file, lineOf(node), "score '" + s + "' (" + p + "): " + problem);
            c.score = p;
        } else if (k == "rate") {
            const auto v = node.value<double>();
            using Rate = scores::ArticulationSettings;
            if (!v || !(*v >= Rate::kMinRate && *v <= Rate::kMaxRate)) {
                char text[64];
                std::snprintf(text, sizeof text, "rate must be a number in [%g, %g]", Rate::kMinRate, Rate::kMaxRate);
                throw InputError(file, lineOf(node), text);
            }
            c.rate = *v;
        } else if (k == "expect") {
            const toml::array* a = node.as_array();
            if (!a) throw InputError(file, lineOf(node), "expect must be [[case.expect]] tables");
            for (const auto& en : *a) {
                if (!en.is_table()) throw InputError(file, lineOf(en), "expect must be [[case.expect]] tables");
                c.expect.push_back(readExpectation(*en.as_table(), file));
            }
        } else {
            throw InputError(file, lineOf(node), "unknown key '" + k + "' in [[case]]");
        }
    }
    if (c.name.empty()) throw InputError(file, c.line, "a case needs a name");
    if (c.score.empty()) throw InputError(file, c.line, "case '" + c.name + "' needs a score");
    if (c.expect.empty()) throw InputError(file, c.line, "case '" + c.name + "' has no [[case.expect]]");
    return c;
}

// The segments an expectation names: every occurrence, or the one it picks (1-based).
std::vector<scores::Segment> selected(const Speech& sp, const Expectation& e) {
    std::vector<scores::Segment> out;
    int k = 0;
    for (const auto& s : sp.articulation.segments)
        if (s.phoneme == e.segment && (e.occurrence == 0 || ++k == e.occurrence)) out.push_back(s);
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// Whether a frame within [t0, t1) is occluded. Segments are half-open: a frame on a boundary
// belongs to the segment it starts.
bool occluded(const Speech& sp, double t0, double t1) {
    for (size_t k = 0; k < sp.areas.time_s.size(); ++k)
        if (sp.areas.time_s[k] >= t0 && sp.areas.time_s[k] < t1 &&
            sp.areas.frames[k].minArea_m2() < acoustics::kOcclusionArea_m2)
            return true;
    return false;
}

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}

std::string range(double lo, double hi) {
    char b[64];
    std::snprintf(b, sizeof b, "[%.0f, %.0f]", lo, hi);
    return b;
}

}  // namespace

CheckSuite readCheckSuite(const std::string& path) { return parseCheckSuite(readTextFile(path), path); }

CheckSuite parseCheckSuite(const std::string& text, const std::string& path) {
    toml::table doc;
    try {
        doc = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw InputError(path, static_cast<int>(e.source().begin.line), std::string(e.description()));
    }
    CheckSuite s;
    s.file = path;
    for (const auto& [key, node] : doc) {
        if (key.str() != "case" || !node.is_array_of_tables())
            throw InputError(path, lineOf(node),
                             "unknown key '" + std::string(key.str()) + "' (a suite holds [[case]] tables)");
        for (const auto& cn : *node.as_array()) s.cases.push_back(readCase(*cn.as_table(), path));
    }
    if (s.cases.empty()) throw InputError(path, 0, "the suite has no [[case]]");
    return s;
}

std::vector<CheckResult> runCheckCase(const CheckCase& c, const scores::Score& score,
                                      const scores::TargetTable& targets, const biomech::TongueModel& model,
                                      const biomech::SimulationSettings& simulation, scores::Transitions transitions) {
    const auto t_start = std::chrono::steady_clock::now();
    SpeechSettings s;
    s.simulation = simulation;
    s.articulation.rate = c.rate;
    s.articulation.transitions = transitions;
    s.formants = std::any_of(c.expect.begin(), c.expect.end(),
                             [](const Expectation& e) { return e.source == "area" && !e.formants.empty(); });
    const Speech sp = scoreToSpeech(score, targets, model, s);
    acoustics::FormantTrack track;
    if (std::any_of(c.expect.begin(), c.expect.end(),
                    [](const Expectation& e) { return e.source == "audio" && !e.formants.empty(); }))
        track = acoustics::soundToFormants(sp.sound);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::vector<CheckResult> out;
    for (const Expectation& e : c.expect) {
        const auto segs = selected(sp, e);
        std::vector<std::pair<double, double>> w;  // their middle halves
        for (const auto& sg : segs) {
            const double q = 0.25 * (sg.end_s - sg.start_s);
            w.push_back({sg.start_s + q, sg.end_s - q});
        }
        std::string where = e.segment;
        if (e.occurrence) where.append(" #").append(std::to_string(e.occurrence));
        for (const auto& r : e.formants) {
            std::vector<double> v;
            for (const auto& [a, b] : w) {
                if (e.source == "area") {
                    for (size_t k = 0; k < sp.areas.time_s.size(); ++k)
                        if (sp.areas.time_s[k] >= a && sp.areas.time_s[k] <= b &&
                            sp.formants[k].size() >= static_cast<size_t>(r.formant))
                            v.push_back(sp.formants[k][r.formant - 1].frequency_hz);
                } else {
                    for (const auto& f : track.frames)
                        if (f.time_s >= a && f.time_s <= b && f.formants.size() >= static_cast<size_t>(r.formant))
                            v.push_back(f.formants[r.formant - 1].frequency_hz);
                }
            }
            const double m = median(v);
            std::string what = where;
            what.append(" F").append(std::to_string(r.formant)).append("_hz (").append(e.source).append(")");
            out.push_back(
                {c.name, what, m >= r.lo && m <= r.hi, m, std::isfinite(m) ? fmt(m) : "none", range(r.lo, r.hi), 0});
        }
        if (e.closure >= 0) {
            bool all = !segs.empty();
            for (const auto& sg : segs) all = all && occluded(sp, sg.start_s, sg.end_s) == (e.closure == 1);
            const bool found = all == (e.closure == 1);
            out.push_back({c.name, where + " closure", all, found ? 1.0 : 0.0, found ? "true" : "false",
                           e.closure ? "true" : "false", 0});
        }
    }
    if (!out.empty()) out.front().seconds = seconds;
    return out;
}

std::vector<scores::Score> readCheckScores(const CheckSuite& suite, const scores::TargetTable& targets,
                                           double max_duration_s, const std::string& limit) {
    std::vector<scores::Score> out;
    for (const auto& c : suite.cases) {
        out.push_back(scores::readScore(c.score));
        scores::requireTargets(out.back(), targets);
        const scores::Score& sc = out.back();
        requireDuration(sc.file, sc.segments.back().line, sc.duration_s() / c.rate, max_duration_s,
                        "the score, after the rate,", limit);
    }
    return out;
}

std::string formatCheckLine(const CheckResult& r) {
    return std::string(r.pass ? "PASS " : "FAIL ") + r.case_name + ": " + r.what + " = " + r.measured_text +
           ", expected " + r.expected;
}

std::string formatJUnit(const std::string& suite_name, const std::vector<CheckResult>& results) {
    auto esc = [](const std::string& s) {
        std::string o;
        for (char ch : s) {
            if (ch == '&')
                o += "&amp;";
            else if (ch == '<')
                o += "&lt;";
            else if (ch == '>')
                o += "&gt;";
            else if (ch == '"')
                o += "&quot;";
            else
                o += ch;
        }
        return o;
    };
    int failures = 0;
    double total = 0;
    for (const auto& r : results) {
        failures += !r.pass;
        total += r.seconds;
    }
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"" << esc(suite_name) << "\" tests=\""
      << results.size() << "\" failures=\"" << failures << "\" time=\"" << total << "\">\n";
    for (const auto& r : results) {
        o << "  <testcase classname=\"" << esc(r.case_name) << "\" name=\"" << esc(r.what) << "\" time=\"" << r.seconds
          << "\"";
        if (r.pass)
            o << "/>\n";
        else
            o << ">\n    <failure message=\"measured " << esc(r.measured_text) << ", expected " << esc(r.expected)
              << "\"/>\n  </testcase>\n";
    }
    o << "</testsuite>\n";
    return o.str();
}

}  // namespace glossa::synth
