# The `glossa` program (program/): one subcommand per job (jobs/), its figures and the HTML
# viewer (figures/). Built as build/tools/glossa, where the docs and scripts call it.
add_executable(glossa program/glossa.cpp program/Progress.cpp
  jobs/Transfer.cpp jobs/Tube.cpp jobs/Formants.cpp jobs/Model.cpp jobs/Simulate.cpp jobs/Render.cpp jobs/Check.cpp
  jobs/Fit.cpp jobs/Analyze.cpp jobs/Batch.cpp jobs/BatchJobs.cpp jobs/BatchState.cpp jobs/Plot.cpp
  figures/SvgPlot.cpp figures/PngImage.cpp figures/Figure_tract.cpp figures/Figure_model.cpp figures/Figure_signals.cpp
  figures/Viewer_html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h)
target_link_libraries(glossa PRIVATE glossa_plan glossa_check CLI11::CLI11 PNG::PNG glossa_warnings)
# The HTML viewer's page and script (figures/viewer/), compiled into the program.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/figures/viewer
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h -P ${CMAKE_CURRENT_SOURCE_DIR}/figures/viewer/embed.cmake
  DEPENDS figures/viewer/viewer.html figures/viewer/viewer.js figures/viewer/embed.cmake)
target_include_directories(glossa PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/program
                           ${CMAKE_CURRENT_SOURCE_DIR}/jobs ${CMAKE_CURRENT_SOURCE_DIR}/figures)
target_compile_definitions(glossa PRIVATE GLOSSA_VERSION="${PROJECT_VERSION}")
# Installed as PREFIX/bin/glossa; it finds its data in PREFIX/share/glossa (core/glossa/DataFiles.h).
install(TARGETS glossa RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scores/examples/ DESTINATION share/glossa/examples)
