# glossa_acoustics: area function → transfer function, formants, Kelly–Lochbaum sound;
# LPC formant tracking of recordings. Never includes biomech/ (see docs/architecture.md).
add_library(glossa_acoustics
  AreaFunction.cpp
  AreaFunction_io.cpp
  TractAcoustics.cpp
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
