# glossa_scores: phoneme score → λ-command ramps (issue 5). So far: the score reader.
add_library(glossa_scores Score_io.cpp)
target_include_directories(glossa_scores PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_scores PUBLIC glossa_core PRIVATE glossa_warnings)
