#include "BatchState.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "glossa/AtomicFile.h"

namespace glossa::jobs {

namespace fs = std::filesystem;

std::string fnv1a64Hex(const std::string& bytes) {
    uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

namespace {

// The whole file, or false when it cannot be read.
bool slurp(const fs::path& p, std::string& out) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
}

}  // namespace

BatchState::BatchState(std::string folder, std::string job_dir)
    : folder_(std::move(folder)), job_dir_(std::move(job_dir)) {}

std::string BatchState::markerPath(const BatchJob& job) const {
    return (fs::path(folder_) / (fnv1a64Hex(job.canonical) + ".done")).string();
}

bool BatchState::complete(const BatchJob& job) const {
    std::string text;
    if (!slurp(markerPath(job), text)) return false;
    const auto marker = nlohmann::json::parse(text, nullptr, false);
    if (marker.is_discarded() || !marker.is_object() || marker.value("job", "") != job.canonical) return false;
    const auto outputs = marker.value("outputs", nlohmann::json::array());
    if (!outputs.is_array() || outputs.size() != job.outputs.size()) return false;
    for (size_t i = 0; i < outputs.size(); ++i) {
        std::string bytes;
        if (!outputs[i].is_object() || outputs[i].value("file", "") != job.outputs[i]) return false;
        if (!slurp(fs::path(job_dir_) / job.outputs[i], bytes)) return false;
        if (outputs[i].value("bytes", -1.0) != static_cast<double>(bytes.size()) ||
            outputs[i].value("fnv1a64", "") != fnv1a64Hex(bytes))
            return false;
    }
    return true;
}

void BatchState::markComplete(const BatchJob& job) const {
    nlohmann::json marker = {{"job", job.canonical}, {"line", job.line}, {"outputs", nlohmann::json::array()}};
    for (const std::string& out : job.outputs) {
        std::string bytes;
        if (!slurp(fs::path(job_dir_) / out, bytes)) throw std::runtime_error(out + ": output missing after the job");
        marker["outputs"].push_back({{"file", out}, {"bytes", bytes.size()}, {"fnv1a64", fnv1a64Hex(bytes)}});
    }
    fs::create_directories(folder_);
    writeTextFileAtomically(markerPath(job), marker.dump() + "\n");
}

void BatchState::forget(const BatchJob& job) const {
    std::error_code ignored;
    fs::remove(markerPath(job), ignored);
}

}  // namespace glossa::jobs
