// Completion markers of `glossa batch --resume`. After a job succeeded and every output of it
// was renamed into place, a marker FOLDER/<hash of the job>.done records the job and the size
// and FNV-1a hash of each output; a job is complete when its marker exists, names the same
// job, and every output still has those bytes. A job killed midway has no marker (its outputs,
// written through temporary files, are absent or the previous complete ones).
#pragma once
#include <string>

#include "BatchJobs.h"

namespace glossa::jobs {

class BatchState {
public:
    // folder: where markers live; job_dir: the folder relative paths of jobs start from.
    BatchState(std::string folder, std::string job_dir);

    bool complete(const BatchJob& job) const;
    void markComplete(const BatchJob& job) const;  // atomically
    void forget(const BatchJob& job) const;        // before a job is run again

private:
    std::string markerPath(const BatchJob& job) const;
    std::string folder_, job_dir_;
};

// FNV-1a, 64 bits, as 16 hexadecimal digits.
std::string fnv1a64Hex(const std::string& bytes);

}  // namespace glossa::jobs
