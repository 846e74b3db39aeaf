cmake_minimum_required(VERSION 3.25)
project(smart VERSION 0.1.0 LANGUAGES C CXX)

# SMART: active stereo vision with a stereo saliency map (see README.md, docs/DESIGN.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SMART_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMART_BUILD_TESTS "Build the GoogleTest suites and smart_bench" ON)
option(SMART_BUILD_BENCH "Build the Google Benchmark binary smart_bench" ON)

if(SMART_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# -Wno-restrict: GCC 12 false positives inside std::string (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-restrict)

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Only the modules used: linking opencv_superres/videostab breaks MuJoCo's GL loading (PLATFORM-NOTES).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio saliency)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(Threads REQUIRED)
find_package(glfw3 3.3 REQUIRED)

# Position-independent code everywhere: the stages' static libraries link into the Python module
# (src/python) as well as into smart.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(SMART_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(src)
add_subdirectory(controllers)
add_subdirectory(src/config)  # every parameter from one file (after the stages it configures)
add_subdirectory(src/viewer)  # the picture of the loop (window and recordings)
add_subdirectory(src/eval)
add_subdirectory(hw)  # the real head: protocol, firmware, simavr bench, serial backend
add_subdirectory(src/backends)  # the one place a head backend is made (sim or serial)
add_subdirectory(src/cli)  # last: the smart binary links every stage
if(NOT SMART_SANITIZE)
  add_subdirectory(src/python)  # the Python module smart over the same stages
endif()

if(SMART_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
