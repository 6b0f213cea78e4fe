#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include <toml++/toml.h>

#include "glossa/CsvTable.h"
#include "glossa/DataFiles.h"
#include "glossa/InputError.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"

namespace glossa::scores {

namespace {

int lineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

double number(const toml::node& n, const std::string& file, const std::string& what, double lo, double hi) {
    const auto v = n.value<double>();
    if (!v || !std::isfinite(*v)) throw InputError(file, lineOf(n), what + " must be a number");
    if (*v < lo || *v > hi)
        throw InputError(
            file, lineOf(n),
            what + " = " + std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *v;
}

PhonemeTarget readPhoneme(const toml::table& t, const std::string& file) {
    PhonemeTarget p;
    for (const auto& [key, node] : t) {
        const std::string k(key.str());
        if (k == "lambda_mm") {
            const toml::table* lt = node.as_table();
            if (!lt) throw InputError(file, lineOf(node), "lambda_mm must be a table of muscle = mm");
            for (const auto& [m, v] : *lt)
                p.lambda_offset_m[std::string(m.str())] =
                    1e-3 * number(v, file, "λ offset of " + std::string(m.str()), -100, 100);
        } else if (k == "lip_height_mm")
            p.lips.opening_height_m = 1e-3 * number(node, file, k, 0, 40);
        else if (k == "lip_width_mm")
            p.lips.opening_width_m = 1e-3 * number(node, file, k, 1, 80);
        else if (k == "lip_length_mm")
            p.lips.length_m = 1e-3 * number(node, file, k, 2, 40);
        else if (k == "aspiration_ms")
            p.aspiration_s = 1e-3 * number(node, file, k, 0, 200);
        else if (k == "lead_ms")
            p.lead_s = 1e-3 * number(node, file, k, -200, 200);
        else if (k == "release_lead_ms")
            p.release_lead_s = 1e-3 * number(node, file, k, -200, 200);
        else if (k == "stop") {
            if (!node.is_boolean()) throw InputError(file, lineOf(node), "stop must be true or false");
            p.stop = node.value_or(false);
        } else if (k == "glottis") {
            const std::string g = node.value_or(std::string());
            if (g == "voiced")
                p.glottis = Glottis::voiced;
            else if (g == "voiceless")
                p.glottis = Glottis::voiceless;
            else if (g == "silent")
                p.glottis = Glottis::silent;
            else
                throw InputError(file, lineOf(node), "glottis must be \"voiced\", \"voiceless\" or \"silent\"");
        } else if (k == "source")
            p.source = node.value_or(std::string());
        else
            throw InputError(file, lineOf(node), "unknown key '" + k + "'");
    }
    if (p.release_lead_s && !p.stop)
        throw InputError(file, lineOf(*t.get("release_lead_ms")), "release_lead_ms is a stop's (stop = true)");
    return p;
}

void readTiming(const toml::table& t, const std::string& file, CommandTiming& c) {
    for (const auto& [key, node] : t) {
        const std::string k(key.str());
        if (k == "transition_ms")
            c.transition_s = 1e-3 * number(node, file, k, 1, 1000);
        else if (k == "lead_ms")
            c.lead_s = 1e-3 * number(node, file, k, -200, 200);
        else if (k == "voicing_ramp_ms")
            c.voicing_ramp_s = 1e-3 * number(node, file, k, 1, 100);
        else
            throw InputError(file, lineOf(node), "unknown key '" + k + "' in [timing]");
    }
}

}  // namespace

void CommandTiming::validate() const {
    if (!(transition_s > 0) || !std::isfinite(lead_s) || !(voicing_ramp_s > 0))
        throw std::invalid_argument("command timing: transition and voicing ramp must be > 0 s");
}

const PhonemeTarget& TargetTable::at(const std::string& phoneme) const {
    const auto it = phonemes.find(phoneme);
    if (it == phonemes.end()) throw std::out_of_range("no target for phoneme '" + phoneme + "' in " + file);
    return it->second;
}

TargetTable parseTargetTable(const std::string& text, const std::string& name) {
    TargetTable table;
    table.file = name;
    toml::table doc;
    try {
        doc = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw InputError(name, static_cast<int>(e.source().begin.line), std::string(e.description()));
    }
    std::set<std::string> muscles;
    for (const auto& [key, node] : doc) {
        const std::string k(key.str());
        const toml::table* t = node.as_table();
        if (!t) throw InputError(name, lineOf(node), "'" + k + "' must be a table");
        if (k == "timing") {
            readTiming(*t, name, table.timing);
            continue;
        }
        if (k != "phoneme")
            throw InputError(name, lineOf(node), "unknown table [" + k + "] (expected [timing] or [phoneme.X])");
        for (const auto& [pk, pn] : *t) {
            const std::string ph = canonicalPhoneme(std::string(pk.str()));
            if (ph.empty()) throw InputError(name, lineOf(pn), "unknown phoneme '" + std::string(pk.str()) + "'");
            const toml::table* pt = pn.as_table();
            if (!pt) throw InputError(name, lineOf(pn), "[phoneme." + ph + "] must be a table");
            if (table.phonemes.count(ph)) throw InputError(name, lineOf(pn), "phoneme '" + ph + "' given twice");
            table.phonemes[ph] = readPhoneme(*pt, name);
            for (const auto& [m, v] : table.phonemes[ph].lambda_offset_m) muscles.insert(m);
        }
    }
    if (!table.phonemes.count("_")) throw InputError(name, 0, "the table needs a target for silence, [phoneme._]");
    table.muscles.assign(muscles.begin(), muscles.end());
    return table;
}

const PhonemeTarget& startEntry(const TargetTable& table, const std::string& phoneme, const std::string& start,
                                const std::string& start_option) {
    const std::string from = start.empty() ? phoneme : canonicalPhoneme(start);
    if (from.empty()) throw InputError(start_option, 0, "unknown phoneme '" + start + "'");
    if (!table.phonemes.count(from)) throw InputError(table.file, 0, "no entry '" + from + "' to start from");
    return table.at(from);
}

void requireTargets(const Score& score, const TargetTable& table) {
    for (const auto& seg : score.segments)
        if (!table.phonemes.count(seg.phoneme))
            throw InputError(score.file, seg.line, "no target for phoneme '" + seg.phoneme + "' in " + table.file);
}

namespace {

// A TOML basic string: quotes, backslashes and control characters escaped (TOML 1.0, §String).
std::string tomlString(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
            out += buf;
        } else
            out += c;
    }
    return out + "\"";
}

// A bare key where TOML allows one (A–Z a–z 0–9 _ -), else a quoted key ("@", IPA symbols).
std::string tomlKey(const std::string& k) {
    const bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    return bare ? k : tomlString(k);
}

const char* glottisName(Glottis g) {
    switch (g) {
        case Glottis::voiced:
            return "voiced";
        case Glottis::voiceless:
            return "voiceless";
        case Glottis::silent:
            return "silent";
    }
    return "voiced";
}

}  // namespace

std::string formatTargetEntry(const std::string& phoneme, const PhonemeTarget& t) {
    std::string out = "[phoneme." + tomlKey(phoneme) + "]\n";
    if (!t.source.empty()) out += "source = " + tomlString(t.source) + "\n";
    char buf[96];
    out += "lambda_mm = {";
    bool first = true;
    for (const auto& [m, v] : t.lambda_offset_m) {
        std::snprintf(buf, sizeof buf, "%s %s = %.1f", first ? "" : ",", tomlKey(m).c_str(), v * 1e3);
        out += buf;
        first = false;
    }
    out += " }\n";
    std::snprintf(buf, sizeof buf, "lip_height_mm = %.1f\nlip_width_mm = %.1f\nlip_length_mm = %.1f\n",
                  t.lips.opening_height_m * 1e3, t.lips.opening_width_m * 1e3, t.lips.length_m * 1e3);
    out += buf;
    if (t.stop) out += "stop = true\n";
    if (t.stop || t.glottis != Glottis::voiced) out += std::string("glottis = \"") + glottisName(t.glottis) + "\"\n";
    if (t.stop || t.aspiration_s != 0) {
        std::snprintf(buf, sizeof buf, "aspiration_ms = %.0f\n", t.aspiration_s * 1e3);
        out += buf;
    }
    for (const auto& [key, value] : {std::pair{"lead_ms", t.lead_s}, std::pair{"release_lead_ms", t.release_lead_s}})
        if (value) {
            std::snprintf(buf, sizeof buf, "%s = %.0f\n", key, *value * 1e3);
            out += buf;
        }
    return out;
}

namespace {

std::vector<double> numberList(const std::string& text, const std::string& option, size_t count, double lo, double hi) {
    std::vector<double> out;
    for (std::string_view f : splitFields(text)) {
        double v = 0;
        if (!parseFiniteDouble(f, v) || v < lo || v > hi)
            throw InputError(
                option, 0,
                "'" + std::string(f) + "' is not a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        out.push_back(v);
    }
    if (out.size() != count)
        throw InputError(option, 0, "expects " + std::to_string(count) + " comma-separated numbers");
    return out;
}

}  // namespace

std::string startLambdaText(const PhonemeTarget& t) {
    std::string out;
    char buf[64];
    for (const auto& [m, v] : t.lambda_offset_m) {
        std::snprintf(buf, sizeof buf, "%s%s=%.1f", out.empty() ? "" : ",", m.c_str(), v * 1e3);
        out += buf;
    }
    return out.empty() ? "rest" : out;
}

std::string startLipsText(const PhonemeTarget& t) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.1f,%.1f,%.1f", t.lips.opening_height_m * 1e3, t.lips.opening_width_m * 1e3,
                  t.lips.length_m * 1e3);
    return buf;
}

std::string startTimingText(const PhonemeTarget& t, const CommandTiming& timing) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f,%.0f", t.lead_s.value_or(timing.lead_s) * 1e3,
                  t.release_lead_s.value_or(timing.lead_s) * 1e3);
    return buf;
}

void readStartLambda(const std::string& text, const std::string& option, PhonemeTarget& t) {
    t.lambda_offset_m.clear();
    if (text == "rest") return;
    for (std::string_view f : splitFields(text)) {
        const size_t eq = f.find('=');
        double v = 0;
        if (eq == std::string_view::npos || eq == 0 || !parseFiniteDouble(f.substr(eq + 1), v) || std::abs(v) > 100)
            throw InputError(option, 0, "'" + std::string(f) + "' is not MUSCLE=MM with |MM| ≤ 100 (or 'rest')");
        t.lambda_offset_m[std::string(f.substr(0, eq))] = v * 1e-3;
    }
}

void readStartLips(const std::string& text, const std::string& option, PhonemeTarget& t) {
    const std::vector<double> v = numberList(text, option, 3, 0, 80);
    t.lips = {.length_m = v[2] * 1e-3, .opening_height_m = v[0] * 1e-3, .opening_width_m = v[1] * 1e-3};
}

void readStartTiming(const std::string& text, const std::string& option, PhonemeTarget& t) {
    const std::vector<double> v = numberList(text, option, 2, -200, 200);
    t.lead_s = v[0] * 1e-3;
    t.release_lead_s = v[1] * 1e-3;
}

TargetTable readTargetTable(const std::string& path) { return parseTargetTable(readTextFile(path), path); }

std::string defaultTargetTablePath() { return findDataFile("targets.toml", GLOSSA_SCORES_DATA_DIR); }

}  // namespace glossa::scores
