# glossa_acoustics: area function → transfer function, formants, Kelly–Lochbaum sound;
# LPC formant tracking of recordings. Never includes biomech/ (see docs/architecture.md).
add_library(glossa_acoustics
  AreaFunction.cpp
  AreaFunction_io.cpp
  TractAcoustics.cpp
  AreaFunction_to_TransferFunction.cpp
  AreaFunction_to_Formants.cpp
)
target_include_directories(glossa_acoustics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_acoustics PUBLIC glossa_core PRIVATE glossa_warnings)
