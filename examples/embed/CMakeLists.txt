# Embedding hyperbubble in another C project (e.g. sub-grid bubbles in a CFD code).
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/path/to/install
#   cmake --build build-embed && ./build-embed/embed examples/rayleigh_collapse_neo_hookean.toml
cmake_minimum_required(VERSION 3.20)
project(hyperbubble_embed C CXX)
find_package(hyperbubble 0.1 REQUIRED)
add_executable(embed embed.c)
target_link_libraries(embed PRIVATE hyperbubble::hyperbubble)
set_target_properties(embed PROPERTIES LINKER_LANGUAGE CXX)
