# glossa_acoustics: area function → transfer function, formants, Kelly–Lochbaum sound;
# LPC formant tracking of recordings. Never includes biomech/ (see docs/architecture.md).

# The shipped nasal tract, built into the library (no data file to find at run time).
set(GLOSSA_NASAL_TRACT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/data/nasal_tract_dang1994.csv)
file(READ ${GLOSSA_NASAL_TRACT_FILE} GLOSSA_NASAL_TRACT_CSV)
configure_file(NasalTract_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/NasalTract_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GLOSSA_NASAL_TRACT_FILE})

add_library(glossa_acoustics
  AreaFunction.cpp
  AreaFunction_io.cpp
  TractAcoustics.cpp
  NasalTract.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/NasalTract_data.cpp
  AreaFunction_to_TransferFunction.cpp
  AreaFunction_to_Formants.cpp
  KellyLochbaumTract.cpp
  LFSource.cpp
  Resampler.cpp
  Waveform_io.cpp
  GlottalSource.cpp
  Frication.cpp
  ReleaseBurst.cpp
  AreaFunctionSequence_to_Sound.cpp
  LPC.cpp
  Sound_to_Formant.cpp
  FormantTrack_io.cpp
  MidSagittal_to_AreaFunction.cpp
  Sound_to_Spectrogram.cpp
)
target_include_directories(glossa_acoustics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_acoustics PUBLIC glossa_core PRIVATE glossa_warnings PkgConfig::SNDFILE)
# Plain complex arithmetic (no C99 Annex G inf/NaN recovery in every multiply, which costs a
# library call each): the chain-matrix products are the hot loop of the transfer function.
# A g++ option; clang++ (before 18) has no equivalent flag and keeps the library call.
target_compile_options(glossa_acoustics PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fcx-limited-range>)
