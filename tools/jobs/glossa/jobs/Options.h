// The option tables of glossa's jobs. Each job has one request type (its options as typed fields,
// their initialisers the defaults) and one table: a row per option with its name, unit, check
// (range or choices), help, and whether it names a file the job writes. Every front end is made
// from the table — the program's command line (CLI11), the Python module's keyword arguments,
// `glossa batch`'s keys and the outputs it prepares and checks, the command a fit records as its
// entry's `source` — and every value is checked here, once (validate), with the program's words.
// Adding an option to a job is one field and one row (docs/architecture.md, "Jobs").
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "glossa/biomech/WallContact.h"

namespace glossa::jobs {

// A check of an option's value: within [lo, hi], > 0, ≥ 0, one of the choices, or a text's form.
struct Check {
    enum class Kind { none, range, positive, non_negative, choice, form };
    Kind kind = Kind::none;
    double lo = 0, hi = 0;
    std::vector<std::string> choices;
    std::string (*form)(const std::string&) = nullptr;  // Kind::form: "" or what is wrong with the text
    std::string form_name;                              // … as --help shows it ("I/N")
};
inline Check inRange(double lo, double hi) { return {Check::Kind::range, lo, hi, {}, nullptr, {}}; }
inline Check positive() { return {Check::Kind::positive, 0, 0, {}, nullptr, {}}; }
inline Check nonNegative() { return {Check::Kind::non_negative, 0, 0, {}, nullptr, {}}; }
inline Check oneOf(std::vector<std::string> choices) {
    return {Check::Kind::choice, 0, 0, std::move(choices), nullptr, {}};
}
inline Check ofForm(std::string (*form)(const std::string&), std::string name) {
    return {Check::Kind::form, 0, 0, {}, form, std::move(name)};
}

// "" or what is wrong with a number given as `text` (NaN: not a number), or with a text — in the
// words the program has always printed (CLI11's).
std::string numberProblem(const Check& c, double value, const std::string& text, bool integer);
std::string textProblem(const Check& c, const std::string& value);
// The check as --help shows it: "FLOAT in [0.1 - 10]", "POSITIVE", "{nodes,curve}"; "" for none.
std::string checkDescription(const Check& c, bool integer);

// A request refused before any work: an option out of range, not one of its choices, or given
// without the option it needs. what() is the program's line, "--rate: Value 20 not in range …".
class OptionError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

enum OptionFlag : unsigned {
    kOutput = 1u << 0,          // names a file the job writes
    kRequired = 1u << 1,        // the program needs it (every positional; tube's and plot's -o)
    kProgramOnly = 1u << 2,     // how the program shows its work (--progress): no Python argument
    kNegated = 1u << 3,         // a flag --no-X, which Python spells X=True
    kRecorded = 1u << 4,        // part of the command a fit records in its entry's source
    kAlwaysRecorded = 1u << 5,  // … even at its default
    kShippedData = 1u << 6,     // a data file glossa ships by default (the model, the targets): Python's None
};

// Where a row's value lives in the request.
template <class R>
using Field =
    std::variant<double R::*, int R::*, uint64_t R::*, bool R::*, std::string R::*, std::vector<std::string> R::*,
                 std::optional<double> R::*, std::optional<int> R::*, biomech::ContactSurface R::*>;

template <class R>
struct Option {
    const char* names;  // as CLI11 spells them: "-o,--output", "--rate"; a positional: "SCORE"
    Field<R> field;
    const char* help;
    const char* unit = "";  // of the value (SI or the files' units): shown after the help
    Check check = {};
    unsigned flags = 0;
    const char* python = "";             // the Python keyword, when not the long name with '_' for '-'
    const char* needs = "";              // the option it goes with ("--textgrid")
    int min_values = 1, max_values = 1;  // of a list
};

template <class R>
struct Job {
    const char* name;  // the subcommand
    const char* summary;
    const char* footer;
    std::vector<Option<R>> options;
};

// The value kinds, as the front ends convert them.
enum class Kind { flag, real, integer, text, list, choice };

// A row without its request type: what batch, Python and the tests read.
struct OptionInfo {
    std::string names, help, unit, python, needs;
    Kind kind = Kind::text;
    Check check;
    unsigned flags = 0;
    int min_values = 1, max_values = 1;
    bool integer = false;
    bool optional = false;     // no default: absent unless given (fit's --F1)
    std::string default_text;  // the default as --help shows it ("" for none)
    double default_number = 0;
    bool default_flag = false;

    bool positional() const { return names[0] != '-'; }
    std::string name() const;               // "--output" of "-o,--output", "SCORE" of a positional
    std::vector<std::string> keys() const;  // batch's keys: "o", "output"
    std::string pythonName() const;
};

struct JobInfo {
    std::string name, summary, footer;
    std::vector<OptionInfo> options;
    const OptionInfo* find(const std::string& name) const;  // by name(), or nullptr
};

// Every job in the program's order (transfer, tube, formants, model, simulate, render, check,
// fit, analyze, plot, batch).
const std::vector<JobInfo>& allJobs();
const JobInfo* findJob(const std::string& name);  // nullptr if none

// A number as a command line writes it: the shortest text that reads back to the same double.
std::string numberText(double v);
std::string contactSurfaceName(biomech::ContactSurface s);
std::vector<std::string> contactSurfaceNames();
biomech::ContactSurface contactSurfaceOf(const std::string& name);  // throws std::invalid_argument

namespace detail {
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;
OptionInfo describe(const std::string& names, const char* help, const char* unit, const Check& check, unsigned flags,
                    const char* python, const char* needs, int min_values, int max_values);
void failWith(const OptionInfo& o, const std::string& problem);       // throws OptionError "--name: problem"
std::string countProblem(int min_values, int max_values, int given);  // a list of the wrong length
}  // namespace detail

// The row as an OptionInfo, its default read from `defaults` (a default-made request).
template <class R>
OptionInfo describe(const Option<R>& o, const R& defaults = R{}) {
    OptionInfo info =
        detail::describe(o.names, o.help, o.unit, o.check, o.flags, o.python, o.needs, o.min_values, o.max_values);
    std::visit(detail::Overloaded{
                   [&](bool R::*m) {
                       info.kind = Kind::flag;
                       info.default_flag = defaults.*m;
                   },
                   [&](double R::*m) {
                       info.kind = Kind::real;
                       info.default_number = defaults.*m;
                       info.default_text = numberText(defaults.*m);
                   },
                   [&](int R::*m) {
                       info.kind = Kind::integer;
                       info.integer = true;
                       info.default_number = defaults.*m;
                       info.default_text = std::to_string(defaults.*m);
                   },
                   [&](uint64_t R::*m) {
                       info.kind = Kind::integer;
                       info.integer = true;
                       info.default_number = static_cast<double>(defaults.*m);
                       info.default_text = std::to_string(defaults.*m);
                   },
                   [&](std::string R::*m) {
                       info.kind = o.check.kind == Check::Kind::choice ? Kind::choice : Kind::text;
                       info.default_text = defaults.*m;
                   },
                   [&](std::vector<std::string> R::*) { info.kind = Kind::list; },
                   [&](std::optional<double> R::*) {
                       info.kind = Kind::real;
                       info.optional = true;
                   },
                   [&](std::optional<int> R::*) {
                       info.kind = Kind::integer;
                       info.integer = true;
                       info.optional = true;
                   },
                   [&](biomech::ContactSurface R::*m) {
                       info.kind = Kind::choice;
                       info.default_text = contactSurfaceName(defaults.*m);
                   },
               },
               o.field);
    return info;
}

template <class R>
JobInfo describe(const Job<R>& job) {
    const R defaults{};
    JobInfo info{job.name, job.summary, job.footer, {}};
    for (const Option<R>& o : job.options) info.options.push_back(describe(o, defaults));
    return info;
}

// Whether the row's value in `r` differs from its value in `defaults`.
template <class R>
bool isGiven(const Option<R>& o, const R& r, const R& defaults) {
    return std::visit([&](auto m) { return !(r.*m == defaults.*m); }, o.field);
}

// The row's value in `r` as a command line writes it ("" for an absent optional).
template <class R>
std::string valueText(const Option<R>& o, const R& r) {
    return std::visit(detail::Overloaded{
                          [&](bool R::*m) { return std::string(r.*m ? "true" : "false"); },
                          [&](double R::*m) { return numberText(r.*m); },
                          [&](int R::*m) { return std::to_string(r.*m); },
                          [&](uint64_t R::*m) { return std::to_string(r.*m); },
                          [&](std::string R::*m) { return r.*m; },
                          [&](std::vector<std::string> R::*m) {
                              std::string s;
                              for (const auto& v : r.*m) s += (s.empty() ? "" : " ") + v;
                              return s;
                          },
                          [&](std::optional<double> R::*m) { return (r.*m) ? numberText(*(r.*m)) : std::string(); },
                          [&](std::optional<int> R::*m) { return (r.*m) ? std::to_string(*(r.*m)) : std::string(); },
                          [&](biomech::ContactSurface R::*m) { return contactSurfaceName(r.*m); },
                      },
                      o.field);
}

// Checks every value of `r` against its row (ranges, choices, a list's length, what an option
// needs): throws OptionError with the program's line. Every job's run() begins with it.
template <class R>
void validate(const Job<R>& job, const R& r) {
    const R defaults{};
    for (const Option<R>& o : job.options) {
        const OptionInfo info = describe(o, defaults);
        const auto number = [&](double v, const std::string& text) {
            if (auto p = numberProblem(o.check, v, text, info.integer); !p.empty()) detail::failWith(info, p);
        };
        std::visit(detail::Overloaded{
                       [&](double R::*m) { number(r.*m, numberText(r.*m)); },
                       [&](int R::*m) { number(r.*m, std::to_string(r.*m)); },
                       [&](std::optional<double> R::*m) {
                           if (r.*m) number(*(r.*m), numberText(*(r.*m)));
                       },
                       [&](std::optional<int> R::*m) {
                           if (r.*m) number(*(r.*m), std::to_string(*(r.*m)));
                       },
                       [&](std::string R::*m) {
                           if (auto p = textProblem(o.check, r.*m); !p.empty()) detail::failWith(info, p);
                       },
                       [&](std::vector<std::string> R::*m) {
                           const auto n = static_cast<int>((r.*m).size());
                           if (n != 0 && (n < o.min_values || n > o.max_values))
                               detail::failWith(info, detail::countProblem(o.min_values, o.max_values, n));
                       },
                       [&](auto) {},
                   },
                   o.field);
        if (*o.needs && isGiven(o, r, defaults))
            for (const Option<R>& other : job.options)
                if (describe(other, defaults).name() == o.needs && !isGiven(other, r, defaults))
                    throw OptionError(info.name() + " requires " + o.needs);
    }
}

// The job's command line for `r`: "glossa JOB" and every recorded row (kRecorded) that `include`
// keeps, at its value — positionals as given, flags when set, options when given or
// kAlwaysRecorded. What a fit writes as its entry's source.
template <class R, class Include>
std::string commandLine(const Job<R>& job, const R& r, Include include) {
    const R defaults{};
    std::vector<std::string> words = {"glossa", job.name};
    for (const Option<R>& o : job.options) {
        if (!(o.flags & kRecorded) || !include(o)) continue;
        const OptionInfo info = describe(o, defaults);
        if (info.positional()) {
            words.push_back(valueText(o, r));
        } else if (info.kind == Kind::flag) {
            if (isGiven(o, r, defaults)) words.push_back(info.name());
        } else if (isGiven(o, r, defaults) || (o.flags & kAlwaysRecorded)) {
            words.push_back(info.name());
            words.push_back(valueText(o, r));
        }
    }
    std::string out;
    for (const std::string& w : words) out.append(out.empty() ? "" : " ").append(w);
    return out;
}

}  // namespace glossa::jobs
