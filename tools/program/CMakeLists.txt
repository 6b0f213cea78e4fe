# The `glossa` program: the jobs' command line, run with progress on stderr. Built as
# build/tools/glossa, where the docs and scripts call it.
add_executable(glossa glossa.cpp Commands.cpp Progress.cpp)
set_target_properties(glossa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
target_link_libraries(glossa PRIVATE glossa_jobs glossa_warnings)
# Installed as PREFIX/bin/glossa; it finds its data in PREFIX/share/glossa (core/glossa/DataFiles.h).
install(TARGETS glossa RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scores/examples/ DESTINATION share/glossa/examples)
