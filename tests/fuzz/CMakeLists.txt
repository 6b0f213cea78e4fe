# libFuzzer targets, one per reader (GLOSSA_FUZZ=ON, clang++ only; tools/scripts/fuzz.sh runs them).
# Every glossa library in this build is instrumented (fuzzer-no-link, ASan, UBSan, see the top
# CMakeLists); the targets link libFuzzer's main.
set(GLOSSA_FUZZ_TARGETS score areas csv targets model suite audio jobs formants)
foreach(name ${GLOSSA_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE glossa_warnings)
endforeach()
target_link_libraries(fuzz_score PRIVATE glossa_scores)
target_link_libraries(fuzz_areas PRIVATE glossa_acoustics)
target_link_libraries(fuzz_csv PRIVATE glossa_core glossa_biomech)
target_link_libraries(fuzz_targets PRIVATE glossa_scores)
target_link_libraries(fuzz_model PRIVATE glossa_biomech)
target_link_libraries(fuzz_suite PRIVATE glossa_check)
target_link_libraries(fuzz_audio PRIVATE glossa_acoustics)
target_link_libraries(fuzz_formants PRIVATE glossa_acoustics)
target_link_libraries(fuzz_jobs PRIVATE glossa_jobs)

