// The shipped GIPSA tongue model (biomech/data), read once per test binary.
#pragma once
#include "glossa/biomech/TongueModel.h"

namespace glossa::biomech::test {

inline const TongueModel& model() {
    static const TongueModel m = readTongueModel(defaultTongueModelPath());
    return m;
}

}  // namespace glossa::biomech::test
