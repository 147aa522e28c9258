# A program that uses hublab as a library: define a HUB in code, run ATS for
# some steps, print what the agent believes.
#
#   installed hublab:   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hublab's install prefix>
#   hublab's sources:   cmake -S . -B build -DHUBLAB_SOURCE_DIR=<hublab checkout>
#                       (add_subdirectory; FetchContent works the same way)
cmake_minimum_required(VERSION 3.20)
project(define_a_hub LANGUAGES CXX)

set(HUBLAB_SOURCE_DIR "" CACHE PATH "Build hublab from this source folder instead of finding an installed one")
if(HUBLAB_SOURCE_DIR)
  add_subdirectory(${HUBLAB_SOURCE_DIR} hublab)
else()
  find_package(hublab 0.1 REQUIRED)
endif()

add_executable(define_a_hub main.cpp)
target_link_libraries(define_a_hub PRIVATE hublab::core)
