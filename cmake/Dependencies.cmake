# Third-party libraries, all from Debian packages (see README.md).
#
# Under Emscripten, /usr/include must never reach em++ as an include path (it would
# pull the host's C library headers), so the header-only libraries that live
# there (nlohmann/json, Catch2) are copied into the build tree and included from
# that copy in every build, native and wasm alike. Eigen lives in its own
# /usr/include/eigen3 folder and is found normally.
set(HUBLAB_VENDOR_DIR "${PROJECT_BINARY_DIR}/_vendor")

find_package(Eigen3 3.3 REQUIRED CONFIG NO_CMAKE_FIND_ROOT_PATH)

# nlohmann/json: natively the package's CMake target (so that an installed
# hublab finds it the same way); under Emscripten the copied header.
if(EMSCRIPTEN)
  find_path(HUBLAB_NLOHMANN_ROOT nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(COPY "${HUBLAB_NLOHMANN_ROOT}/nlohmann" DESTINATION "${HUBLAB_VENDOR_DIR}/include")
else()
  find_package(nlohmann_json 3.10 REQUIRED CONFIG)
endif()

if(HUBLAB_BUILD_TESTS)
  # Only Catch.cmake (catch_discover_tests) is taken from the package; the header is copied.
  find_package(Catch2 2 REQUIRED CONFIG NO_CMAKE_FIND_ROOT_PATH)
  find_path(HUBLAB_CATCH2_ROOT catch2/catch.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(COPY "${HUBLAB_CATCH2_ROOT}/catch2/catch.hpp" DESTINATION "${HUBLAB_VENDOR_DIR}/include/catch2")
  include(Catch)
endif()

add_library(hublab_vendor INTERFACE)
target_include_directories(hublab_vendor SYSTEM INTERFACE "${HUBLAB_VENDOR_DIR}/include")

if(NOT EMSCRIPTEN AND HUBLAB_BUILD_TOOLS)
  find_package(CLI11 REQUIRED CONFIG)
  find_package(Threads REQUIRED)
  find_package(benchmark CONFIG)
endif()
