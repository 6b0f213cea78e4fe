// glossa batch JOBS.jsonl [--jobs N] [--shard I/N] [--resume]
// Many glossa runs from a job file (BatchJobs.h), in parallel processes: one status line per
// job on standard output, a summary, a progress bar on stderr when it is a terminal.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "BatchJobs.h"
#include "BatchState.h"
#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::tools {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BatchOptions {
    std::string jobs_file, shard = "1/1";
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool resume = false;
};

// A job's arguments as `glossa` itself would parse them: "" or CLI11's complaint.
std::string checkArguments(const std::vector<std::string>& argv) {
    CLI::App app;
    std::map<CLI::App*, Runner> runners;
    registerCommands(app, runners);
    app.require_subcommand(1);
    std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) { return "--help is not a job"; } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return "";
}

// "I/N" with 1 ≤ I ≤ N, or {0, 0}.
std::pair<int, int> parseShard(const std::string& s) {
    int i = 0, n = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || i < 1 || i > n)
        return {0, 0};
    return {i, n};
}

struct Running {
    size_t job;
    pid_t pid;
    int stderr_fd;
    std::unique_ptr<AtomicFile> stdout_file;
    Clock::time_point start;
};

// Makes the folders of a job's outputs, and removes the temporary files (OUTPUT.tmpPID) a
// killed earlier run of the same job left: only this job writes these outputs.
void prepareOutputs(const BatchJob& job, const fs::path& dir) {
    for (const std::string& out : job.outputs) {
        const fs::path path = dir / out;
        std::error_code ec;
        fs::create_directories(path.parent_path(), ec);  // a folder that cannot be made is then the job's own error
        const std::string stale = path.filename().string() + ".tmp";
        for (const auto& e : fs::directory_iterator(path.parent_path(), ec)) {
            const std::string n = e.path().filename().string();
            if (n.size() > stale.size() && n.compare(0, stale.size(), stale) == 0 &&
                n.find_first_not_of("0123456789", stale.size()) == std::string::npos)
                fs::remove(e.path(), ec);
        }
    }
}

// Starts one job as a child `glossa` in the job folder; its stderr goes to an anonymous file.
Running start(const BatchJob& job, size_t index, const std::string& self, const fs::path& dir) {
    prepareOutputs(job, dir);
    Running r{index, -1, ::memfd_create("glossa-batch-stderr", MFD_CLOEXEC), nullptr, Clock::now()};
    if (r.stderr_fd < 0) throw std::runtime_error("batch: cannot capture a job's messages");
    int out_fd = -1;
    if (!job.stdout_file.empty()) {
        r.stdout_file = std::make_unique<AtomicFile>((dir / job.stdout_file).string());
        out_fd = ::open(r.stdout_file->temporaryPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (out_fd < 0) throw std::runtime_error(job.stdout_file + ": cannot write");
    }
    std::vector<char*> argv{const_cast<char*>(self.c_str())};
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string where = dir.string();
    const pid_t batch_pid = ::getpid();
    r.pid = ::fork();
    if (r.pid == 0) {                                // the child: only async-signal-safe calls until exec
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);          // a killed batch takes its jobs with it
        if (::getppid() != batch_pid) ::_exit(125);  // … even when it died before the line above
        const int null_fd = ::open("/dev/null", O_WRONLY);
        if (::chdir(where.c_str()) != 0) ::_exit(126);
        ::dup2(out_fd >= 0 ? out_fd : null_fd, 1);
        ::dup2(r.stderr_fd, 2);
        ::execv(self.c_str(), argv.data());
        ::_exit(127);
    }
    if (out_fd >= 0) ::close(out_fd);
    if (r.pid < 0) throw std::runtime_error("batch: cannot start a job");
    return r;
}

// The last non-empty line of what a job printed on stderr.
std::string lastMessage(int fd) {
    std::string text;
    char buf[4096];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
    std::string last;
    for (size_t start = 0; start < text.size();) {
        const size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view l = trim(std::string_view(text).substr(start, end - start));
        if (!l.empty()) last = std::string(l);
        start = end + 1;
    }
    return last;
}

class Batch {
public:
    Batch(std::vector<BatchJob> jobs, const BatchOptions& opt, fs::path dir)
        : jobs_(std::move(jobs)),
          opt_(opt),
          dir_(std::move(dir)),
          state_(fs::absolute(opt.jobs_file).string() + ".done", dir_.string()),
          tty_(::isatty(2) != 0) {}

    int run(const std::vector<size_t>& mine);

private:
    void finish(Running& r, int status);
    void report(const BatchJob& job, const char* what, const std::string& detail);
    void drawBar(size_t running) const;

    std::vector<BatchJob> jobs_;
    const BatchOptions& opt_;
    fs::path dir_;
    BatchState state_;
    bool tty_;
    size_t total_ = 0, done_ = 0, ok_ = 0, skipped_ = 0;
    std::vector<int> failed_lines_;
};

void Batch::report(const BatchJob& job, const char* what, const std::string& detail) {
    ++done_;
    if (tty_) std::fprintf(stderr, "\r\033[K");
    std::printf("%-7s %zu/%zu line %d: %s%s\n", what, done_, total_, job.line, job.summary.c_str(), detail.c_str());
    std::fflush(stdout);
}

void Batch::drawBar(size_t running) const {
    if (!tty_) return;
    constexpr int kWidth = 30;
    const int full = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu, %zu running", std::string(static_cast<size_t>(full), '#').c_str(),
                 std::string(static_cast<size_t>(kWidth - full), '.').c_str(), done_, total_, running);
    std::fflush(stderr);
}

void Batch::finish(Running& r, int status) {
    const BatchJob& job = jobs_[r.job];
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const std::string message = lastMessage(r.stderr_fd);
    ::close(r.stderr_fd);
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " (%.2f s)", std::chrono::duration<double>(Clock::now() - r.start).count());
    std::string problem;
    try {
        if (rc == 0) {
            if (r.stdout_file) r.stdout_file->commit();
            state_.markComplete(job);  // after every output is in place
        }
    } catch (const std::exception& e) { problem = e.what(); }
    if (rc == 0 && problem.empty()) {
        ++ok_;
        report(job, "ok", seconds);
        return;
    }
    failed_lines_.push_back(job.line);
    report(job, "FAILED",
           std::string(seconds) + ": exit " + std::to_string(rc) + ": " + (problem.empty() ? message : problem));
}

int Batch::run(const std::vector<size_t>& mine) {
    total_ = mine.size();
    const std::string self = fs::read_symlink("/proc/self/exe").string();
    std::map<pid_t, Running> running;
    for (size_t next = 0; next < mine.size() || !running.empty();) {
        if (next < mine.size() && running.size() < static_cast<size_t>(opt_.jobs)) {
            const BatchJob& job = jobs_[mine[next]];
            if (opt_.resume && state_.complete(job)) {
                ++skipped_;
                report(job, "skipped", " (complete)");
            } else {
                state_.forget(job);
                Running r = start(job, mine[next], self, dir_);
                running.emplace(r.pid, std::move(r));
            }
            ++next;
            drawBar(running.size());
            continue;
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        finish(it->second, status);
        running.erase(it);
        drawBar(running.size());
    }
    if (tty_) std::fprintf(stderr, "\r\033[K");
    std::string lines;
    for (int l : failed_lines_) lines += (lines.empty() ? " (line " : ", ") + std::to_string(l);
    if (!lines.empty()) lines += ")";
    std::printf("batch: %zu jobs: %zu ok, %zu skipped, %zu failed%s\n", total_, ok_, skipped_, failed_lines_.size(),
                lines.c_str());
    return failed_lines_.empty() ? kOk : kCheckFailed;
}

}  // namespace

Runner addBatchCommand(CLI::App& app) {
    auto opt = std::make_shared<BatchOptions>();
    CLI::App* sub =
        app.add_subcommand("batch", "Run many glossa jobs from a JSON-lines file, in parallel, resumable, sharded");
    sub->add_option("JOBS", opt->jobs_file,
                    "one JSON object per line: {\"render\": \"kak.score\", \"rate\": 2, \"o\": \"out/kak2.wav\"}")
        ->required();
    sub->add_option("-j,--jobs", opt->jobs, "jobs run at once")->capture_default_str()->check(CLI::Range(1, 1024));
    sub->add_option("--shard", opt->shard, "run only shard I of N: the jobs k (0-based) with k mod N = I - 1")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& s) { return parseShard(s).first ? std::string() : "expected I/N with 1 <= I <= N"; },
            "I/N"));
    sub->add_flag("--resume", opt->resume, "skip the jobs whose outputs are complete (marked in JOBS.done/)");
    sub->footer(
        "The first key names the command and holds its arguments; other keys are options (\"o\" = -o, \"rate\" = "
        "--rate,\n"
        "true = a flag, an array = several values; \"stdout\": FILE keeps the command's standard output). Each job "
        "runs\n"
        "in the job file's folder. One status line per job, then a summary. Exit 0 when every job succeeded, 1 when "
        "some\n"
        "failed, 2 on a bad job file (JOBS:LINE: problem; nothing is run). Outputs are byte-identical whatever --jobs\n"
        "or --shard.");
    return [opt]() {
        const auto [shard, shards] = parseShard(opt->shard);
        std::vector<BatchJob> jobs = parseBatchJobs(readTextFile(opt->jobs_file), opt->jobs_file, checkArguments);
        std::vector<size_t> mine;
        for (size_t k = 0; k < jobs.size(); ++k)
            if (static_cast<int>(k % static_cast<size_t>(shards)) == shard - 1) mine.push_back(k);
        fs::path dir = fs::absolute(opt->jobs_file).parent_path();
        Batch batch(std::move(jobs), *opt, std::move(dir));
        return batch.run(mine);
    };
}

}  // namespace glossa::tools
