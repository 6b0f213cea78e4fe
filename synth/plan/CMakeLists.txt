# glossa_plan: the planning fits — phoneme targets from the forward pipeline's own model (a
# vowel's from its formants, a velar stop's from its held closure or from V–stop–V utterances;
# NLopt's BOBYQA).
add_library(glossa_plan Formants_to_Targets.cpp Closure_to_Targets.cpp Utterances_to_StopTarget.cpp)
target_include_directories(glossa_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_plan PUBLIC glossa_synth PRIVATE glossa_warnings NLopt::nlopt)
