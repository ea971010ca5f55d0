# A project outside Ringside that uses its installed runtime (tests/install/CMakeLists.txt builds it
# against a scratch install prefix).
cmake_minimum_required(VERSION 3.25)
project(ringside_consumer LANGUAGES CXX)
find_package(Ringside 0.1 CONFIG REQUIRED)
add_executable(ringside_consumer main.cpp)
target_compile_features(ringside_consumer PRIVATE cxx_std_20)
target_link_libraries(ringside_consumer PRIVATE Ringside::assets Ringside::sim)
