#include "glossa/jobs/Batch.h"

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
#include "glossa/AtomicFile.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/jobs/CommandLine.h"

namespace glossa::jobs {

namespace {

// "I/N" with 1 ≤ I ≤ N, or {0, 0}.
std::pair<int, int> parseShard(const std::string& s) {
    int i = 0, n = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || i < 1 || i > n)
        return {0, 0};
    return {i, n};
}

std::string shardProblem(const std::string& s) {
    return parseShard(s).first ? std::string() : "expected I/N with 1 <= I <= N";
}

}  // namespace

const Job<BatchRequest>& batchJob() {
    using R = BatchRequest;
    static const Job<R> job{
        "batch",
        "Run many glossa jobs from a JSON-lines file, in parallel, resumable, sharded",
        "The first key names the command and holds its arguments; other keys are options (\"o\" = -o, \"rate\" = "
        "--rate,\n"
        "true = a flag, an array = several values; \"stdout\": FILE keeps the command's standard output). Each job "
        "runs\n"
        "in the job file's folder. One status line per job, then a summary. Exit 0 when every job succeeded, 1 when "
        "some\n"
        "failed, 2 on a bad job file (JOBS:LINE: problem; nothing is run). Outputs are byte-identical whatever --jobs\n"
        "or --shard.",
        {
            {.names = "JOBS",
             .field = &R::jobs_file,
             .help = "one JSON object per line: {\"render\": \"kak.score\", \"rate\": 2, \"o\": \"out/kak2.wav\"}",
             .flags = kRequired,
             .python = "job_file"},
            {.names = "-j,--jobs", .field = &R::jobs, .help = "jobs run at once", .check = inRange(1, 1024)},
            {.names = "--shard",
             .field = &R::shard,
             .help = "run only shard I of N: the jobs k (0-based) with k mod N = I - 1",
             .check = ofForm(shardProblem, "I/N")},
            {.names = "--resume",
             .field = &R::resume,
             .help = "skip the jobs whose outputs are complete (marked in JOBS.done/)"},
            {.names = "--dry-run",
             .field = &R::dry_run,
             .help = "check the job file and print each job of the shard, its command and the files it writes; run "
                     "nothing"},
        }};
    return job;
}

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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
Running start(const BatchJob& job, size_t index, const std::string& program, const fs::path& dir) {
    prepareOutputs(job, dir);
    Running r{index, -1, ::memfd_create("glossa-batch-stderr", MFD_CLOEXEC), nullptr, Clock::now()};
    if (r.stderr_fd < 0) throw std::runtime_error("batch: cannot capture a job's messages");
    int out_fd = -1;
    if (!job.stdout_file.empty()) {
        r.stdout_file = std::make_unique<AtomicFile>((dir / job.stdout_file).string());
        out_fd = ::open(r.stdout_file->temporaryPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (out_fd < 0) throw std::runtime_error(job.stdout_file + ": cannot write");
    }
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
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
        ::execv(program.c_str(), argv.data());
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
    Batch(std::vector<BatchJob> jobs, const BatchRequest& r, fs::path dir, Reporter& report)
        : jobs_(std::move(jobs)),
          r_(r),
          dir_(std::move(dir)),
          state_(fs::absolute(r.jobs_file).string() + ".done", dir_.string()),
          report_(report) {}
    ~Batch();  // stops the jobs still running (the call was interrupted)

    BatchOutcome run(const std::vector<size_t>& mine);

private:
    void finish(Running& r, int status);
    void status(const BatchJob& job, const char* what, const std::string& detail);
    pid_t waitForOne(int& status);

    std::vector<BatchJob> jobs_;
    const BatchRequest& r_;
    fs::path dir_;
    BatchState state_;
    Reporter& report_;
    std::map<pid_t, Running> running_;
    BatchOutcome out_;
    size_t done_ = 0;
};

Batch::~Batch() {
    for (auto& [pid, r] : running_) {
        ::kill(pid, SIGTERM);
        int ignored = 0;
        ::waitpid(pid, &ignored, 0);
        ::close(r.stderr_fd);
    }
}

void Batch::status(const BatchJob& job, const char* what, const std::string& detail) {
    ++done_;
    char head[64];
    std::snprintf(head, sizeof head, "%-7s %zu/%zu line %d: ", what, done_, out_.jobs, job.line);
    report_.print(head + job.summary + detail + "\n");
}

void Batch::finish(Running& r, int status_code) {
    const BatchJob& job = jobs_[r.job];
    const int rc = WIFEXITED(status_code) ? WEXITSTATUS(status_code) : 128 + WTERMSIG(status_code);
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
        ++out_.ok;
        status(job, "ok", seconds);
        return;
    }
    out_.failed_lines.push_back(job.line);
    status(job, "FAILED",
           std::string(seconds) + ": exit " + std::to_string(rc) + ": " + (problem.empty() ? message : problem));
}

// The next running job to end. Only the batch's own children are waited for (in a Python
// process others may run), polled every 10 ms; progress is told every 0.1 s (Ctrl-C in Python).
pid_t Batch::waitForOne(int& status_code) {
    for (int tick = 0;; ++tick) {
        for (const auto& [pid, r] : running_)
            if (::waitpid(pid, &status_code, WNOHANG) == pid) return pid;
        if (tick % 10 == 0)
            report_.progress("jobs", out_.jobs ? static_cast<double>(done_) / out_.jobs : 1.0,
                             std::to_string(running_.size()) + " running");
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

BatchOutcome Batch::run(const std::vector<size_t>& mine) {
    out_.jobs = mine.size();
    for (size_t next = 0; next < mine.size() || !running_.empty();) {
        if (next < mine.size() && running_.size() < static_cast<size_t>(r_.jobs)) {
            const BatchJob& job = jobs_[mine[next]];
            if (r_.resume && state_.complete(job)) {
                ++out_.skipped;
                status(job, "skipped", " (complete)");
            } else {
                state_.forget(job);
                Running started = start(job, mine[next], r_.program, dir_);
                running_.emplace(started.pid, std::move(started));
            }
            ++next;
            continue;
        }
        int status_code = 0;
        const pid_t pid = waitForOne(status_code);
        finish(running_.at(pid), status_code);
        running_.erase(pid);
    }
    std::string lines;
    for (int l : out_.failed_lines) lines += (lines.empty() ? " (line " : ", ") + std::to_string(l);
    if (!lines.empty()) lines += ")";
    char summary[128];
    std::snprintf(summary, sizeof summary, "batch: %zu jobs: %zu ok, %zu skipped, %zu failed", out_.jobs, out_.ok,
                  out_.skipped, out_.failed_lines.size());
    report_.print(summary + lines + "\n");
    return out_;
}

// --dry-run: each job, its command and the files it writes.
BatchOutcome dryRun(const std::vector<BatchJob>& jobs, const std::vector<size_t>& mine, Reporter& report) {
    BatchOutcome out;
    out.jobs = mine.size();
    for (size_t k : mine) {
        const BatchJob& job = jobs[k];
        std::string line = "line " + std::to_string(job.line) + ": glossa";
        for (const std::string& a : job.argv) line += " " + a;
        line += " →";
        for (const std::string& o : job.outputs) line += " " + o;
        report.print(line + "\n");
    }
    return out;
}

}  // namespace

BatchOutcome batch(const BatchRequest& r, Reporter& report) {
    validate(batchJob(), r);
    const auto [shard, shards] = parseShard(r.shard);
    std::vector<BatchJob> jobs = parseBatchJobs(readTextFile(r.jobs_file), r.jobs_file, commandLineProblem);
    std::vector<size_t> mine;
    for (size_t k = 0; k < jobs.size(); ++k)
        if (static_cast<int>(k % static_cast<size_t>(shards)) == shard - 1) mine.push_back(k);
    if (r.dry_run) return dryRun(jobs, mine, report);
    fs::path dir = fs::absolute(r.jobs_file).parent_path();
    Batch b(std::move(jobs), r, std::move(dir), report);
    return b.run(mine);
}

}  // namespace glossa::jobs
