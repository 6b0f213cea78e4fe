// Praat's short text TextGrid: after the two header lines, the values of the long format in
// the same order without their labels — xmin, xmax, <exists>, the tier count, then per tier
// its class, name, xmin, xmax, item count and items (xmin xmax "text" or time "mark").
#include <cctype>
#include <cmath>

#include "TextGridTiers.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::scores {
namespace {

struct Token {
    std::string text;
    bool quoted = false;
    int line = 0;
};

// Words and quoted strings ("" inside a string is one quote), each with its line.
std::vector<Token> tokenize(const std::string& text, const std::string& name) {
    std::vector<Token> out;
    int line = 1;
    for (size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            ++i;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        Token t;
        t.line = line;
        if (c == '"') {
            t.quoted = true;
            for (++i;; ++i) {
                if (i >= text.size()) throw InputError(name, t.line, "unterminated string");
                if (text[i] == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                    t.text += '"';
                    ++i;
                    continue;
                }
                if (text[i] == '"') {
                    ++i;
                    break;
                }
                if (text[i] == '\n') ++line;
                t.text += text[i];
            }
        } else {
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) t.text += text[i++];
        }
        out.push_back(std::move(t));
    }
    return out;
}

class Reader {
public:
    Reader(std::vector<Token> tokens, const std::string& name) : tokens_(std::move(tokens)), name_(name) {}

    const Token& next(const char* what) {
        if (pos_ >= tokens_.size())
            throw InputError(name_, tokens_.empty() ? 0 : tokens_.back().line,
                             std::string("the file ends before ") + what);
        return tokens_[pos_++];
    }
    std::string string(const char* what) {
        const Token& t = next(what);
        if (!t.quoted) throw InputError(name_, t.line, std::string("expected a quoted string (") + what + ")");
        return t.text;
    }
    double number(const char* what) {
        const Token& t = next(what);
        double v;
        if (t.quoted || !parseFiniteDouble(t.text, v))
            throw InputError(name_, t.line, "'" + t.text + "' is not a number (" + what + ")");
        return v;
    }
    long count(const char* what) {
        const int line = pos_ < tokens_.size() ? tokens_[pos_].line : 0;
        const double v = number(what);
        // Each item takes at least two values: a count beyond that is a corrupt file, not a reason to allocate.
        if (v < 0 || v > static_cast<double>(tokens_.size() - pos_) / 2 ||
            v != std::floor(v))  // range first: no cast of 1e93
            throw InputError(name_, line, std::string("bad ") + what);
        return static_cast<long>(v);
    }
    int line() const { return pos_ < tokens_.size() ? tokens_[pos_].line : 0; }

private:
    std::vector<Token> tokens_;
    const std::string& name_;
    size_t pos_ = 0;
};

}  // namespace

bool isShortTextGrid(const std::string& text) {
    for (size_t pos = 0; (pos = text.find("xmin", pos)) != std::string::npos; pos += 4) {
        const size_t eq = text.find_first_not_of(" \t", pos + 4);
        if (eq != std::string::npos && text[eq] == '=') return false;
    }
    return true;
}

std::vector<TextGridTier> readShortTextGridTiers(const std::string& text, const std::string& name) {
    std::vector<Token> tokens = tokenize(text, name);
    // Header: File type = "ooTextFile" / Object class = "TextGrid" — eight words and strings.
    size_t start = 0;
    while (start < tokens.size() && !(tokens[start].quoted && tokens[start].text.rfind("TextGrid", 0) == 0)) ++start;
    if (start == tokens.size()) throw InputError(name, 1, "no `Object class = \"TextGrid\"` header");
    Reader in(std::vector<Token>(tokens.begin() + static_cast<long>(start) + 1, tokens.end()), name);
    in.number("xmin");
    in.number("xmax");
    if (in.next("<exists>").text != "<exists>") throw InputError(name, in.line(), "expected <exists>");
    std::vector<TextGridTier> tiers(static_cast<size_t>(in.count("tier count")));
    for (TextGridTier& tier : tiers) {
        const int class_line = in.line();
        tier.tier_class = in.string("tier class");
        const bool points = tier.tier_class == "TextTier";
        if (!points && tier.tier_class != "IntervalTier")
            throw InputError(name, class_line, "unknown tier class '" + tier.tier_class + "'");
        tier.name = in.string("tier name");
        in.number("tier xmin");
        in.number("tier xmax");
        tier.items.resize(static_cast<size_t>(in.count(points ? "point count" : "interval count")));
        for (TextGridItem& it : tier.items) {
            it.xmin_s = in.number(points ? "point time" : "interval xmin");
            it.xmax_s = points ? it.xmin_s : in.number("interval xmax");
            it.line = in.line();
            it.text = in.string(points ? "point mark" : "interval text");
        }
    }
    return tiers;
}

}  // namespace glossa::scores
