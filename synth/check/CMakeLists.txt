# glossa_check: acoustic regression tests of rendered scores (TOML suites; `glossa check`).
add_library(glossa_check CheckSuite.cpp)
target_include_directories(glossa_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_check PUBLIC glossa_synth PRIVATE glossa_warnings tomlplusplus::tomlplusplus)
