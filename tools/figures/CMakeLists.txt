# glossa_figures: glossa's drawings, each an SVG (SvgPlot, the one SVG writer; PNG images inside
# through libpng), and the HTML viewer whose page and script (viewer/) are compiled in.
add_library(glossa_figures SvgPlot.cpp PngImage.cpp Figure_tract.cpp Figure_model.cpp Figure_signals.cpp Viewer_html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h)
target_include_directories(glossa_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(glossa_figures PUBLIC glossa_biomech glossa_acoustics glossa_scores PRIVATE PNG::PNG glossa_warnings)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/viewer -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS viewer/viewer.html viewer/viewer.js viewer/embed.cmake)
