#include "glossa/jobs/CommandLine.h"

#include <CLI/CLI.hpp>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>

namespace glossa::jobs {

namespace {

// The row's check as a CLI11 validator: the same function validate() runs, CLI11's description.
CLI::Validator validatorOf(const Check& c, bool integer) {
    return CLI::Validator(
        [c, integer](std::string& text) -> std::string {
            if (c.kind == Check::Kind::choice || c.kind == Check::Kind::form) return textProblem(c, text);
            double value = std::numeric_limits<double>::quiet_NaN();
            if (integer) {
                long long i = 0;
                if (CLI::detail::lexical_cast(text, i)) value = static_cast<double>(i);
            } else {
                double d = 0;
                if (CLI::detail::lexical_cast(text, d)) value = d;
            }
            return numberProblem(c, value, text, integer);
        },
        checkDescription(c, integer));
}

template <class R>
CLI::Option* addRow(CLI::App* sub, const Option<R>& o, const OptionInfo& info, R& r) {
    const std::string help = info.unit.empty() ? info.help : info.help + ", " + info.unit;
    return std::visit(detail::Overloaded{
                          [&](bool R::*m) { return sub->add_flag(o.names, r.*m, help); },
                          [&](std::vector<std::string> R::*m) {
                              return sub->add_option(o.names, r.*m, help)->expected(o.min_values, o.max_values);
                          },
                          [&](std::optional<double> R::*m) {
                              return sub->add_option_function<double>(
                                  o.names, [&r, m](const double& v) { r.*m = v; }, help);
                          },
                          [&](std::optional<int> R::*m) {
                              return sub->add_option_function<int>(
                                  o.names, [&r, m](const int& v) { r.*m = v; }, help);
                          },
                          [&](biomech::ContactSurface R::*m) {
                              return sub
                                  ->add_option_function<std::string>(
                                      o.names, [&r, m](const std::string& v) { r.*m = contactSurfaceOf(v); }, help)
                                  ->default_str(info.default_text);
                          },
                          [&](auto m) { return sub->add_option(o.names, r.*m, help)->capture_default_str(); },
                      },
                      o.field);
}

// The job's subcommand on `app`, every row an option bound to its field of `r`.
template <class R>
CLI::App* addJob(CLI::App& app, const Job<R>& job, R& r) {
    CLI::App* sub = app.add_subcommand(job.name, job.summary);
    const R defaults{};
    std::map<std::string, CLI::Option*> by_name;
    for (const Option<R>& o : job.options) {
        const OptionInfo info = describe(o, defaults);
        CLI::Option* opt = addRow(sub, o, info, r);
        if (o.check.kind != Check::Kind::none) opt->check(validatorOf(o.check, info.integer));
        if (o.flags & kRequired) opt->required();
        by_name[info.name()] = opt;
    }
    for (const Option<R>& o : job.options)
        if (*o.needs) by_name.at(describe(o, defaults).name())->needs(by_name.at(o.needs));
    sub->footer(job.footer);
    return sub;
}

constexpr size_t kJobs = std::variant_size_v<Request>;

template <size_t... I>
std::array<Request, kJobs> everyRequest(std::index_sequence<I...>) {
    return {Request(std::in_place_index<I>)...};
}

// The program's command line: every job's subcommand, bound to `requests` (one per job).
struct App {
    CLI::App app{"glossa: articulatory speech synthesis (tongue FEM → area function → sound)"};
    std::array<Request, kJobs> requests = everyRequest(std::make_index_sequence<kJobs>());
    std::array<CLI::App*, kJobs> subs{};
    App() {
        app.require_subcommand(1);
        app.set_version_flag("--version", "glossa " GLOSSA_VERSION);  // project(VERSION) in CMakeLists.txt
        for (size_t i = 0; i < kJobs; ++i)
            subs[i] = std::visit([&](auto& r) { return addJob(app, jobOf(&r), r); }, requests[i]);
    }
    // CLI11 takes a vector of arguments last first.
    void parse(const std::vector<std::string>& args) {
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        app.parse(reversed);
    }
    std::optional<Request> parsed() const {
        for (size_t i = 0; i < kJobs; ++i)
            if (subs[i]->parsed()) return requests[i];
        return std::nullopt;
    }
};

}  // namespace

ParsedCommandLine parseCommandLine(const std::string& program, const std::vector<std::string>& args, std::ostream& out,
                                   std::ostream& err) {
    App a;
    a.app.name(program);
    ParsedCommandLine p;
    try {
        a.parse(args);
    } catch (const CLI::Success& e) {  // --help, --version
        p.exit_code = a.app.exit(e, out, err);
        return p;
    } catch (const CLI::ParseError& e) {
        a.app.exit(e, out, err);
        p.exit_code = 2;
        return p;
    }
    p.request = a.parsed();
    if (!p.request) p.exit_code = 2;
    return p;
}

std::string commandLineProblem(const std::vector<std::string>& args) {
    App a;
    try {
        a.parse(args);
    } catch (const CLI::CallForHelp&) { return "--help is not a job"; } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return "";
}

}  // namespace glossa::jobs
