#include "BatchJobs.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "glossa/InputError.h"
#include "glossa/jobs/Options.h"

namespace glossa::jobs {

namespace {

using Json = nlohmann::ordered_json;

// Column of a byte offset within its line (1-based), for JSON syntax errors.
int columnOf(const std::string& line, size_t byte) { return static_cast<int>(std::min(byte, line.size() + 1)); }

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column 5: " prefix.
std::string jsonProblem(const std::string& what) {
    const size_t colon = what.find(": "), bracket = what.find("] ");
    if (colon != std::string::npos) return what.substr(colon + 2);
    return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// One option value as command-line text; numbers keep their JSON spelling.
std::string argumentText(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

void addValues(const Json& v, const std::string& key, std::vector<std::string>& argv, const std::string& name,
               int line) {
    const auto scalar = [](const Json& x) { return x.is_string() || x.is_number(); };
    if (scalar(v)) {
        argv.push_back(argumentText(v));
        return;
    }
    if (v.is_array()) {
        for (const Json& x : v) {
            if (!scalar(x)) throw InputError(name, line, "\"" + key + "\": an array of strings or numbers expected");
            argv.push_back(argumentText(x));
        }
        return;
    }
    throw InputError(name, line, "\"" + key + "\": a string, number, boolean or array expected");
}

// The command's output option of this key (-o and --output are one), or nullptr.
const OptionInfo* outputOption(const JobInfo* info, const std::string& key) {
    if (!info) return nullptr;
    for (const OptionInfo& o : info->options) {
        const std::vector<std::string> keys = o.keys();
        if ((o.flags & kOutput) && std::find(keys.begin(), keys.end(), key) != keys.end()) return &o;
    }
    return nullptr;
}

BatchJob parseJob(const std::string& text, const std::string& name, int line, const ArgumentCheck& check) {
    Json j;
    try {
        j = Json::parse(text);
    } catch (const Json::parse_error& e) {
        throw InputError(name, line, columnOf(text, e.byte),
                         std::string("not valid JSON (") + jsonProblem(e.what()) + ")");
    } catch (const Json::exception& e) {  // a number beyond double ("1e999")
        throw InputError(name, line, std::string("not valid JSON (") + jsonProblem(e.what()) + ")");
    }
    if (!j.is_object() || j.empty())
        throw InputError(name, line, "a job is a JSON object {\"COMMAND\": ARGUMENTS, \"option\": value, …}");
    BatchJob job;
    job.line = line;
    job.canonical = j.dump();
    const std::string command = j.begin().key();
    if (command == "batch") throw InputError(name, line, "a job cannot be a batch");
    if (command.empty() || command[0] == '-') throw InputError(name, line, "the first key must name a command");
    job.argv.push_back(command);
    if (!j.begin().value().is_null()) addValues(j.begin().value(), command, job.argv, name, line);
    job.summary = command + (job.argv.size() > 1 ? " " + job.argv[1] : "");  // the first argument names the job best
    const JobInfo* info = findJob(command);  // an unknown command is refused by the check below
    std::vector<const OptionInfo*> named;    // the output options the job gives
    for (auto it = std::next(j.begin()); it != j.end(); ++it) {
        const std::string& key = it.key();
        if (key == "stdout") {
            if (!it.value().is_string() || it.value().get<std::string>().empty())
                throw InputError(name, line, "\"stdout\" must be a file name");
            job.stdout_file = it.value().get<std::string>();
            job.outputs.push_back(job.stdout_file);
            continue;
        }
        if (key.empty() || key[0] == '-')
            throw InputError(name, line, "option keys are written without dashes: \"" + key + "\"");
        const std::string flag = (key.size() == 1 ? "-" : "--") + key;
        if (it.value().is_boolean()) {
            if (it.value().get<bool>()) job.argv.push_back(flag);
            continue;
        }
        job.argv.push_back(flag);
        addValues(it.value(), key, job.argv, name, line);
        if (const OptionInfo* o = outputOption(info, key)) {
            job.outputs.push_back(argumentText(it.value()));
            named.push_back(o);
        }
    }
    if (info)  // an output option not given writes its default, if it has one (render's out.wav)
        for (const OptionInfo& o : info->options)
            if ((o.flags & kOutput) && !o.default_text.empty() &&
                std::find(named.begin(), named.end(), &o) == named.end())
                job.outputs.push_back(o.default_text);
    if (const std::string problem = check(job.argv); !problem.empty())
        throw InputError(name, line, command + ": " + problem);
    return job;
}

}  // namespace

std::vector<BatchJob> parseBatchJobs(const std::string& text, const std::string& name, const ArgumentCheck& check) {
    if (text.find('\0') != std::string::npos) throw InputError(name, 1, "not a text file (contains NUL bytes)");
    std::vector<BatchJob> jobs;
    std::map<std::string, int> writer;  // output file → line of the job writing it
    size_t start = 0;
    for (int line = 1; start < text.size(); ++line) {
        const size_t end = std::min(text.find('\n', start), text.size());
        const std::string l = text.substr(start, end - start);
        start = end + 1;
        if (l.find_first_not_of(" \t\r") == std::string::npos) continue;
        jobs.push_back(parseJob(l, name, line, check));
        for (const std::string& out : jobs.back().outputs) {
            const auto [it, fresh] = writer.emplace(std::filesystem::path(out).lexically_normal().string(), line);
            if (!fresh)
                throw InputError(name, line,
                                 "writes " + out + ", as the job of line " + std::to_string(it->second) + " does");
        }
    }
    if (jobs.empty()) throw InputError(name, 0, "no jobs");
    return jobs;
}

}  // namespace glossa::jobs
