# glossa_jobs: one request type, option table and run function per job (docs/architecture.md,
# "Jobs"); the command line (CLI11) and batch's job file are made from the tables.
add_library(glossa_jobs Options.cpp Jobs.cpp CommandLine.cpp Transfer.cpp Tube.cpp Formants.cpp Model.cpp Simulate.cpp
  Render.cpp Check.cpp Fit.cpp Analyze.cpp Plot.cpp Batch.cpp BatchJobs.cpp BatchState.cpp)
target_include_directories(glossa_jobs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_jobs PUBLIC glossa_plan glossa_check PRIVATE glossa_figures CLI11::CLI11
  nlohmann_json::nlohmann_json glossa_warnings)
target_compile_definitions(glossa_jobs PRIVATE GLOSSA_VERSION="${PROJECT_VERSION}")
