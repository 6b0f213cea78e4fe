#include "glossa/jobs/Jobs.h"

namespace glossa::jobs {

namespace {

template <size_t... I>
std::vector<JobInfo> describeAll(std::index_sequence<I...>) {
    return {describe(jobOf(static_cast<const std::variant_alternative_t<I, Request>*>(nullptr)))...};
}

}  // namespace

const std::vector<JobInfo>& allJobs() {
    static const std::vector<JobInfo> jobs = describeAll(std::make_index_sequence<std::variant_size_v<Request>>());
    return jobs;
}

}  // namespace glossa::jobs
