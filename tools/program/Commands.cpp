#include "Commands.h"

#include <cstdio>
#include <filesystem>

#include "Progress.h"

namespace glossa::tools {

namespace {

// A job's reporter in the program: progress on stderr (Progress.h), the job's text on stdout,
// its messages on stderr (the progress line cleared first).
class Terminal : public jobs::Reporter {
public:
    explicit Terminal(const char* command, double interval_s = kDefaultProgressInterval_s)
        : progress_(command, interval_s) {}
    void progress(const char* stage, double fraction, const std::string& detail) override {
        progress_.update(stage, fraction, detail);
    }
    void print(const std::string& text) override {
        progress_.clear();
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
    }
    void message(const std::string& line) override {
        progress_.clear();
        std::fprintf(stderr, "%s\n", line.c_str());
    }

private:
    Progress progress_;
};

int runJob(const jobs::TransferRequest& r) {
    Terminal t("transfer");
    t.print(jobs::transfer(r).csv);
    return kOk;
}
int runJob(const jobs::TubeRequest& r) {
    Terminal t("tube");
    jobs::tube(r, t);
    return kOk;
}
int runJob(const jobs::FormantsRequest& r) {
    Terminal t("formants");
    jobs::formants(r, t);
    return kOk;
}
int runJob(const jobs::ModelRequest& r) {
    Terminal t("model");
    jobs::model(r, t);
    return kOk;
}
int runJob(const jobs::SimulateRequest& r) {
    Terminal t("simulate");
    jobs::simulate(r, t);
    return kOk;
}
int runJob(const jobs::RenderRequest& r) {
    Terminal t("render", r.progress_s);
    jobs::render(r, t);
    return kOk;
}
int runJob(const jobs::CheckRequest& r) {
    Terminal t("check");
    return jobs::check(r, t).failed ? kCheckFailed : kOk;
}
int runJob(const jobs::FitRequest& r) {
    Terminal t("fit");
    const jobs::FitResult res = jobs::fit(r, t);
    return r.closure && !res.closed ? kSimulationFailed : kOk;
}
int runJob(const jobs::AnalyzeRequest& r) {
    Terminal t("analyze");
    jobs::analyze(r, t);
    return kOk;
}
int runJob(const jobs::PlotRequest& r) {
    jobs::plot(r);
    return kOk;
}
int runJob(jobs::BatchRequest r) {
    Terminal t("batch");
    r.program = std::filesystem::read_symlink("/proc/self/exe").string();  // each job runs this program
    return jobs::batch(r, t).failed_lines.empty() ? kOk : kCheckFailed;
}

}  // namespace

int run(const jobs::Request& request) {
    return std::visit([](const auto& r) { return runJob(r); }, request);
}

}  // namespace glossa::tools
