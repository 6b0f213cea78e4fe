# glossa_synth: the forward pipeline joining scores/, biomech/ and acoustics/ — the only
# library that sees all three (docs/architecture.md) — with what a rendered utterance's stops
# did (Speech_to_StopClosures). Its two rooms build on it: the planning fits (plan/,
# glossa_plan) and the acoustic regression harness (check/, glossa_check).
add_library(glossa_synth VocalTract.cpp Score_to_Speech.cpp Speech_to_StopClosures.cpp)
target_include_directories(glossa_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_synth PUBLIC glossa_scores glossa_biomech glossa_acoustics PRIVATE glossa_warnings)
add_subdirectory(plan)
add_subdirectory(check)
