# A control-system project that embeds icetank: builds against an installed icetank package.
cmake_minimum_required(VERSION 3.18)
project(icetank_embed_dp LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(icetank REQUIRED)
add_executable(embed_dp main.cpp)
target_link_libraries(embed_dp PRIVATE icetank::icetank)
