#include "glossa/jobs/Options.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace glossa::jobs {

namespace {

// CLI11 writes a range's ends with std::to_string (six decimals), PositiveNumber's as the smallest
// and largest double, NonNegativeNumber's as 0 and the largest.
std::string rangeEnd(double v, bool integer) {
    return integer ? std::to_string(static_cast<long long>(v)) : std::to_string(v);
}

std::string streamed(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

}  // namespace

std::string numberProblem(const Check& c, double v, const std::string& text, bool integer) {
    double lo = c.lo, hi = c.hi;
    switch (c.kind) {
        case Check::Kind::none:
        case Check::Kind::choice:
        case Check::Kind::form:
            return "";
        case Check::Kind::range:
            break;
        case Check::Kind::positive:
            lo = std::numeric_limits<double>::min();
            hi = std::numeric_limits<double>::max();
            break;
        case Check::Kind::non_negative:
            lo = 0;
            hi = std::numeric_limits<double>::max();
            break;
    }
    if (v >= lo && v <= hi) return "";
    const bool whole = integer && c.kind == Check::Kind::range;
    return "Value " + text + " not in range " + rangeEnd(lo, whole) + " to " + rangeEnd(hi, whole);
}

std::string textProblem(const Check& c, const std::string& value) {
    if (c.kind == Check::Kind::form) return c.form(value);
    if (c.kind != Check::Kind::choice) return "";
    for (const auto& choice : c.choices)
        if (value == choice) return "";
    return value + " not in " + checkDescription(c, false);
}

std::string checkDescription(const Check& c, bool integer) {
    switch (c.kind) {
        case Check::Kind::none:
            return "";
        case Check::Kind::range:
            return std::string(integer ? "INT" : "FLOAT") + " in [" + streamed(c.lo) + " - " + streamed(c.hi) + "]";
        case Check::Kind::positive:
            return "POSITIVE";
        case Check::Kind::non_negative:
            return "NONNEGATIVE";
        case Check::Kind::form:
            return c.form_name;
        case Check::Kind::choice: {
            std::string s = "{";
            for (size_t i = 0; i < c.choices.size(); ++i) s += (i ? "," : "") + c.choices[i];
            return s + "}";
        }
    }
    return "";
}

std::string numberText(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::vector<std::string> contactSurfaceNames() { return {"nodes", "curve"}; }

std::string contactSurfaceName(biomech::ContactSurface s) {
    return s == biomech::ContactSurface::curve ? "curve" : "nodes";
}

biomech::ContactSurface contactSurfaceOf(const std::string& name) {
    if (name == "nodes") return biomech::ContactSurface::nodes;
    if (name == "curve") return biomech::ContactSurface::curve;
    throw std::invalid_argument("unknown contact surface '" + name + "'");
}

std::string OptionInfo::name() const {
    if (positional()) return names;
    const size_t last = names.rfind(',');
    return last == std::string::npos ? names : names.substr(last + 1);
}

std::vector<std::string> OptionInfo::keys() const {
    std::vector<std::string> out;
    if (positional()) return out;
    std::stringstream ss(names);
    for (std::string n; std::getline(ss, n, ',');) out.push_back(n.substr(n.find_first_not_of('-')));
    return out;
}

std::string OptionInfo::pythonName() const {
    if (!python.empty()) return python;
    std::string n = positional() ? names : name().substr(2);
    for (char& ch : n) {
        if (ch == '-') ch = '_';
        if (positional()) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    return n;
}

const OptionInfo* JobInfo::find(const std::string& option) const {
    for (const OptionInfo& o : options)
        if (o.name() == option) return &o;
    return nullptr;
}

const JobInfo* findJob(const std::string& name) {
    for (const JobInfo& j : allJobs())
        if (j.name == name) return &j;
    return nullptr;
}

namespace detail {

OptionInfo describe(const std::string& names, const char* help, const char* unit, const Check& check, unsigned flags,
                    const char* python, const char* needs, int min_values, int max_values) {
    OptionInfo o;
    o.names = names;
    o.help = help;
    o.unit = unit;
    o.check = check;
    o.flags = flags;
    o.python = python;
    o.needs = needs;
    o.min_values = min_values;
    o.max_values = max_values;
    return o;
}

void failWith(const OptionInfo& o, const std::string& problem) { throw OptionError(o.name() + ": " + problem); }

std::string countProblem(int min_values, int max_values, int given) {
    const std::string expected = min_values == max_values
                                     ? std::to_string(min_values)
                                     : std::to_string(min_values) + " to " + std::to_string(max_values);
    return "takes " + expected + " values, not " + std::to_string(given);
}

}  // namespace detail

}  // namespace glossa::jobs
