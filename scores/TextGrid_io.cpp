#include <cstdio>
#include <sstream>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::scores {
namespace {

// The value after `=`, its quotes removed and Praat's "" escapes undone.
std::string value(const std::string& l) {
    std::string v(trim(l.substr(l.find('=') + 1)));
    if (v.size() < 2 || v.front() != '"' || v.back() != '"') return v;
    std::string out;
    for (size_t i = 1; i + 1 < v.size(); ++i) {
        out += v[i];
        if (v[i] == '"' && v[i + 1] == '"') ++i;
    }
    return out;
}

double number(const std::string& field, const std::string& file, int line, const char* what) {
    double v;
    if (!parseFiniteDouble(field, v))
        throw InputError(file, line, std::string("'") + field + "' is not a number (" + what + ")");
    return v;
}

}  // namespace

bool looksLikeTextGrid(const std::string& text) {
    return text.find("ooTextFile") != std::string::npos && text.find("TextGrid") != std::string::npos;
}

std::vector<TextGridTier> parseTextGridTiers(const std::string& text, const std::string& name) {
    std::vector<TextGridTier> tiers;
    std::vector<std::pair<double, int>> declared;  // per tier: the count it announces and its line
    std::istringstream in(text);
    std::string raw;
    TextGridItem current;
    for (int line = 1; std::getline(in, raw); ++line) {
        const std::string l(trim(raw));
        if (l.rfind("item [", 0) == 0 && l.find("]:") != std::string::npos) {
            tiers.push_back({});
            declared.push_back({-1, 0});
        } else if (tiers.empty())
            continue;
        else if (l.rfind("class =", 0) == 0)
            tiers.back().tier_class = value(l);
        else if (l.rfind("name =", 0) == 0)
            tiers.back().name = value(l);
        else if (l.rfind("intervals: size =", 0) == 0 || l.rfind("points: size =", 0) == 0)
            declared.back() = {number(value(l), name, line, "count"), line};
        else if (l.rfind("intervals [", 0) == 0 || l.rfind("points [", 0) == 0) {
            current = TextGridItem{};
            current.line = line;
        } else if (l.rfind("xmin =", 0) == 0 && current.line)
            current.xmin_s = number(value(l), name, line, "xmin");
        else if (l.rfind("xmax =", 0) == 0 && current.line)
            current.xmax_s = number(value(l), name, line, "xmax");
        else if (l.rfind("number =", 0) == 0 && current.line)
            current.xmin_s = current.xmax_s = number(value(l), name, line, "time");
        else if ((l.rfind("text =", 0) == 0 || l.rfind("mark =", 0) == 0) && current.line) {
            current.text = value(l);
            current.line = line;
            tiers.back().items.push_back(current);
            current = TextGridItem{};
        }
    }
    for (size_t t = 0; t < tiers.size(); ++t)  // fewer items than announced: a truncated file
        if (declared[t].first >= 0 && declared[t].first != static_cast<double>(tiers[t].items.size())) {
            char count[32];
            std::snprintf(count, sizeof count, "%.15g", declared[t].first);
            throw InputError(name, declared[t].second,
                             "the tier announces " + std::string(count) + " items, the file holds " +
                                 std::to_string(tiers[t].items.size()));
        }
    return tiers;
}

TextGridTier readIntervalTier(const std::string& path, const std::string& tier) {
    const std::string text = readTextFile(path);
    if (!looksLikeTextGrid(text))
        throw InputError(path, 1, "not a Praat TextGrid (no `File type = \"ooTextFile\"` header)");
    const std::vector<TextGridTier> tiers = parseTextGridTiers(text, path);
    const TextGridTier* chosen = nullptr;
    std::string names;
    for (const TextGridTier& t : tiers) {
        if (!t.isInterval()) continue;
        names += (names.empty() ? "'" : ", '") + t.name + "'";
        if (!chosen && (tier.empty() || t.name == tier)) chosen = &t;
    }
    if (!chosen && tier.empty())
        throw InputError(path, 0, "the TextGrid has no interval tier (in Praat's long text format)");
    if (!chosen)
        throw InputError(path, 0,
                         "no interval tier '" + tier + "' (interval tiers: " + (names.empty() ? "none" : names) + ")");
    for (size_t i = 0; i < chosen->items.size(); ++i) {
        const TextGridItem& it = chosen->items[i];
        if (!(it.xmax_s > it.xmin_s)) throw InputError(path, it.line, "an interval must end after it starts");
        if (i > 0 && it.xmin_s < chosen->items[i - 1].xmax_s - 1e-9)
            throw InputError(path, it.line, "overlaps the previous interval");
    }
    return *chosen;
}

std::string labelAt(const TextGridTier& tier, double t_s) {
    for (size_t i = 0; i < tier.items.size(); ++i) {
        const TextGridItem& it = tier.items[i];
        if (t_s >= it.xmin_s && (t_s < it.xmax_s || (i + 1 == tier.items.size() && t_s == it.xmax_s))) return it.text;
    }
    return "";
}

}  // namespace glossa::scores
