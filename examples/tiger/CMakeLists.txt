# A new POMDP planned with hublab's POMCPOW (main.cpp: the whole model).
#
#   installed hublab:   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hublab's install prefix>
#   hublab's sources:   cmake -S . -B build -DHUBLAB_SOURCE_DIR=<hublab checkout>
cmake_minimum_required(VERSION 3.20)
project(tiger LANGUAGES CXX)

set(HUBLAB_SOURCE_DIR "" CACHE PATH "Build hublab from this source folder instead of finding an installed one")
if(HUBLAB_SOURCE_DIR)
  add_subdirectory(${HUBLAB_SOURCE_DIR} hublab)
else()
  find_package(hublab 0.1 REQUIRED)
endif()

add_executable(tiger main.cpp)
target_link_libraries(tiger PRIVATE hublab::core)
