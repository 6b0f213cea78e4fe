# glossa's tests: unit and physics tests (GoogleTest), command-line contract tests (shell),
# and benchmarks (Google Benchmark; not run by ctest). Praat-based tests need praat on PATH.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(glossa_test_support STATIC support/TestSupport.cpp)
target_include_directories(glossa_test_support PUBLIC support)
target_link_libraries(glossa_test_support PUBLIC glossa_acoustics PRIVATE glossa_warnings)
target_compile_definitions(glossa_test_support PRIVATE
  GLOSSA_SHARED_DIR="${GLOSSA_SHARED_DIR}" GLOSSA_PROGRAM="$<TARGET_FILE:glossa>"
  GLOSSA_TEST_SUPPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/support")

add_executable(test_acoustics
  acoustics/test_area_function_io.cpp
  acoustics/test_transfer_function.cpp
  acoustics/test_waveguide.cpp
  acoustics/test_sources.cpp
  acoustics/test_praat_agreement.cpp
  acoustics/test_formant_tracking.cpp
  acoustics/test_midsagittal.cpp
  acoustics/test_sound_parts.cpp
  acoustics/test_spectrogram.cpp
  acoustics/test_nasal_transfer.cpp
  acoustics/test_nasal_waveguide.cpp
  acoustics/test_nasal_murmur.cpp
)
target_link_libraries(test_acoustics PRIVATE glossa_test_support glossa_acoustics GTest::gtest_main glossa_warnings)
target_compile_definitions(test_acoustics PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_acoustics DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(test_core core/test_core.cpp)
target_link_libraries(test_core PRIVATE glossa_core GTest::gtest_main glossa_warnings)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

add_executable(test_biomech biomech/test_fem.cpp biomech/test_tongue_model.cpp biomech/test_tongue_simulation.cpp
  biomech/test_tongue_dynamics.cpp biomech/test_movements.cpp biomech/test_wall_contact.cpp)
target_link_libraries(test_biomech PRIVATE glossa_biomech GTest::gtest_main glossa_warnings)
gtest_discover_tests(test_biomech DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(test_scores scores/test_score.cpp scores/test_articulation.cpp
  scores/test_textgrid.cpp)
target_sources(test_scores PRIVATE scores/test_textgrid_short.cpp scores/test_score_fuzzed.cpp)
target_link_libraries(test_scores PRIVATE glossa_scores GTest::gtest_main glossa_warnings)
gtest_discover_tests(test_scores DISCOVERY_TIMEOUT 60)

add_executable(test_synth synth/test_physiology.cpp synth/test_speech.cpp synth/test_speech_praat.cpp synth/test_vowels_praat.cpp synth/test_rate_praat.cpp synth/test_fit.cpp synth/test_vocal_tract.cpp synth/test_integrator_accuracy.cpp synth/test_input_paths.cpp synth/test_stops.cpp synth/SpeechChecks.cpp)
target_include_directories(test_synth PRIVATE synth)
target_link_libraries(test_synth PRIVATE glossa_plan glossa_check glossa_test_support GTest::gtest_main glossa_warnings)
target_compile_definitions(test_synth PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_synth DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The shipped tongue model is exactly what the conversion program makes from the reference data.
add_test(NAME tongue_model_is_reproducible
         COMMAND bash -c "python3 '${CMAKE_SOURCE_DIR}/biomech/data/make_tongue_model.py' '${GLOSSA_SHARED_DIR}/reference' \"$TMPDIR/tongue2d.$$.json\" >/dev/null && cmp \"$TMPDIR/tongue2d.$$.json\" '${CMAKE_SOURCE_DIR}/biomech/data/tongue2d.json'; rc=$?; rm -f \"$TMPDIR/tongue2d.$$.json\"; exit $rc")
set_tests_properties(tongue_model_is_reproducible PROPERTIES ENVIRONMENT "TMPDIR=/tmp")

# The shipped targets are reproducible from the commands they record: two of the fitted vowels
# (one with its lips fitted, /i/ with them kept) are refitted and must give their entries again.
add_test(NAME targets_are_reproducible
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/scripts/refit.sh --check --only i,9 ${CMAKE_SOURCE_DIR}/scores/data/targets.toml)
set_tests_properties(targets_are_reproducible PROPERTIES ENVIRONMENT "GLOSSA=$<TARGET_FILE:glossa>")

# The folders are the architecture: every include allowed by docs/architecture.md's table, and no
# command-line string in the library (tests/jobs/test_layers.py).
add_test(NAME folders_and_command_lines COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs/test_layers.py ${CMAKE_SOURCE_DIR})

# glossa's own acoustic regression suite, run by `glossa check`.
add_test(NAME regression_suite COMMAND glossa check ${CMAKE_CURRENT_SOURCE_DIR}/regression/suite.toml)

add_test(NAME cli_contracts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:glossa>
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cli)

# Bad input of every reader (tests/malformed/cases.tsv), `glossa batch`, and the cluster recipes.
add_test(NAME malformed_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run.sh $<TARGET_FILE:glossa>)
add_test(NAME batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_batch.sh $<TARGET_FILE:glossa>)
add_test(NAME cluster_recipes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cluster.sh $<TARGET_FILE:glossa>)
set_tests_properties(malformed_inputs batch cluster_recipes PROPERTIES TIMEOUT 600)

# Figures (SVG, PNG) and the HTML viewer in headless Chromium.
add_test(NAME figures_and_viewer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_figures.sh $<TARGET_FILE:glossa> ${CMAKE_SOURCE_DIR})
set_tests_properties(figures_and_viewer PROPERTIES TIMEOUT 300)

# `cmake --install` to a fresh prefix: the installed glossa finds its data and renders anywhere.
add_test(NAME install_renders_from_any_directory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})

if(GLOSSA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_acoustics bench/bench_acoustics.cpp)
  target_link_libraries(bench_acoustics PRIVATE glossa_acoustics benchmark::benchmark glossa_warnings)
  add_executable(bench_biomech bench/bench_biomech.cpp)
  target_link_libraries(bench_biomech PRIVATE glossa_biomech benchmark::benchmark glossa_warnings)
  add_executable(bench_synth bench/bench_synth.cpp)
  target_link_libraries(bench_synth PRIVATE glossa_synth benchmark::benchmark glossa_warnings)
  target_compile_definitions(bench_synth PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Calibration probes: programs that print measurements for the docs (not run by ctest).
if(GLOSSA_BUILD_BENCHMARKS)
  add_executable(probe_closure probes/probe_closure.cpp)
  target_link_libraries(probe_closure PRIVATE glossa_synth glossa_warnings)
  add_executable(probe_tolerance probes/probe_tolerance.cpp)
  target_link_libraries(probe_tolerance PRIVATE glossa_synth glossa_warnings)
  target_compile_definitions(probe_tolerance PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(probe_nasal_places probes/probe_nasal_places.cpp)
  target_link_libraries(probe_nasal_places PRIVATE glossa_synth glossa_warnings)
  add_executable(probe_plan_stop probes/probe_plan_stop.cpp)
  target_link_libraries(probe_plan_stop PRIVATE glossa_plan glossa_warnings)
  add_executable(probe_stops probes/probe_stops.cpp)
  target_link_libraries(probe_stops PRIVATE glossa_synth glossa_warnings)
  target_compile_definitions(probe_stops PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(probe_surface probes/probe_surface.cpp)
  target_link_libraries(probe_surface PRIVATE glossa_synth glossa_warnings)
  target_compile_definitions(probe_surface PRIVATE GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# The Python module (tools/python) against the program, with Debian's /usr/bin/python3; and the
# Python example, which renders /kak/ and plots its formant track into a PNG.
if(GLOSSA_PYTHON)
  set(python_env "PYTHONPATH=$<TARGET_FILE_DIR:glossa_python>" "GLOSSA_PROGRAM=$<TARGET_FILE:glossa>")
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_python.py)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
  # One definition per job: the program, Python and batch made from each job's table agree on its
  # options, checks, messages, outputs and bytes (tests/jobs/test_jobs.py).
  add_test(NAME jobs_front_ends COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/jobs/test_jobs.py)
  set_tests_properties(jobs_front_ends PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900)
  add_test(NAME python_example_kak
           COMMAND bash -c "cd \"$1\" && rm -f kak.png && ${Python_EXECUTABLE} \"$0\" kak.png >kak.out && cat kak.out && grep -qE '^F1 of /a/: [0-9]+ Hz exact, [0-9]+ Hz from the sound$' kak.out && head -c 8 kak.png | od -c | grep -q 'P   N   G'"
                   ${CMAKE_SOURCE_DIR}/tools/examples/kak.py ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_example_kak PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 300)
endif()
