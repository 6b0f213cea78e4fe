# glossa_core: what every stage shares at its file edges — input errors with FILE:LINE,
# a CSV table reader that keeps line numbers, the λ-command files, atomic (temp + rename) output
# files, and where the shipped data files are (installed or in the source tree).
add_library(glossa_core InputError.cpp CsvTable.cpp AtomicFile.cpp DataFiles.cpp MotorCommands_csv.cpp)
target_include_directories(glossa_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_core PRIVATE glossa_warnings)
# The longest computation a command undertakes by default (--max-duration).
target_sources(glossa_core PRIVATE DurationLimit.cpp)
