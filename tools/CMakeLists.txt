add_executable(glossa glossa.cpp cmd_transfer.cpp cmd_tube.cpp cmd_formants.cpp)
target_link_libraries(glossa PRIVATE glossa_acoustics CLI11::CLI11 glossa_warnings)
