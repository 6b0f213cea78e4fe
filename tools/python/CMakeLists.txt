# The Python module `glossa`: the jobs (tools/jobs) with numpy arrays in and out (docs/python.md).
# Built into this folder alone, which tools/scripts/install-python.sh names in a .pth file.
pybind11_add_module(glossa_python MODULE NO_EXTRAS Python_module.cpp Python_jobs.cpp Python_acoustics.cpp
  Python_sound.cpp Python_render.cpp Python_model.cpp Python_fit.cpp)
set_target_properties(glossa_python PROPERTIES OUTPUT_NAME glossa CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/module)
target_link_libraries(glossa_python PRIVATE glossa_jobs glossa_warnings)
target_link_options(glossa_python PRIVATE -Wl,--exclude-libs,ALL)
# glossa.batch runs each job as this build's program.
target_compile_definitions(glossa_python PRIVATE GLOSSA_VERSION="${PROJECT_VERSION}" GLOSSA_PROGRAM="$<TARGET_FILE:glossa>")
