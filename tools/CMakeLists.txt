add_executable(glossa glossa.cpp cmd_transfer.cpp cmd_tube.cpp cmd_formants.cpp cmd_model.cpp cmd_simulate.cpp
  cmd_render.cpp cmd_check.cpp cmd_fit.cpp cmd_analyze.cpp
  Progress.cpp cmd_batch.cpp BatchJobs.cpp BatchState.cpp
  cmd_plot.cpp SvgPlot.cpp PngImage.cpp Figure_tract.cpp Figure_model.cpp Figure_signals.cpp Viewer_html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h)
target_link_libraries(glossa PRIVATE glossa_plan glossa_check CLI11::CLI11 PNG::PNG glossa_warnings)
# The HTML viewer's page and script (tools/viewer/), compiled into the program.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/viewer -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS viewer/viewer.html viewer/viewer.js viewer/embed.cmake)
target_include_directories(glossa PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(glossa PRIVATE GLOSSA_VERSION="${PROJECT_VERSION}")
# Installed as PREFIX/bin/glossa; it finds its data in PREFIX/share/glossa (core/glossa/DataFiles.h).
install(TARGETS glossa RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scores/examples/ DESTINATION share/glossa/examples)
