# The Python module `glossa`: a thin pybind11 layer over the libraries (docs/architecture.md).
# Built into this folder alone, which tools/scripts/install-python.sh names in a .pth file.
pybind11_add_module(glossa_python MODULE NO_EXTRAS Python_module.cpp Python_acoustics.cpp Python_sound.cpp Python_render.cpp Python_model.cpp
  Python_fit.cpp)
set_target_properties(glossa_python PROPERTIES OUTPUT_NAME glossa CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/module)
target_link_libraries(glossa_python PRIVATE glossa_plan glossa_check glossa_warnings)
target_link_options(glossa_python PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(glossa_python PRIVATE GLOSSA_VERSION="${PROJECT_VERSION}")
