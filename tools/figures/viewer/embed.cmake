# Writes ViewerAssets.h: the viewer's page and script as C++ raw string literals, so that the
# installed program carries them (run at build time whenever viewer.html or viewer.js changes).
file(READ ${SRC}/viewer.html HTML)
file(READ ${SRC}/viewer.js JS)
file(WRITE ${OUT}.tmp "// Generated from tools/figures/viewer/ by tools/figures/viewer/embed.cmake; do not edit.\n#pragma once\n"
  "namespace glossa::tools {\ninline constexpr const char* kViewerHtml = R\"glossa_viewer(${HTML})glossa_viewer\";\n"
  "inline constexpr const char* kViewerJs = R\"glossa_viewer(${JS})glossa_viewer\";\n}  // namespace glossa::tools\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
