# The command line: options and printing; everything it runs is in the libraries.
add_executable(kolsky main.cpp)
target_link_libraries(kolsky PRIVATE kolsky_loadings kolsky_studies CLI11::CLI11)
# The program sits at build/kolsky.
set_target_properties(kolsky PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
