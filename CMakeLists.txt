cmake_minimum_required(VERSION 3.22)
project(aortic_valve_study VERSION 0.1.0 LANGUAGES CXX)

# Clinical-index validation harness for aortic valve stenosis.
# One folder = one component = one target; dependencies run one way:
#   contract <- nothing (the results contract: records, columns, CSV, atomic files, status)
#   engine <- contract, Eigen, SuiteSparse, Gmsh     indices <- nothing
#   reports <- contract, indices, OpenCV, json  study <- engine, indices, reports, json
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AVS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AVS_BUILD_TESTS "Build the test suite" ON)
option(AVS_BUILD_BENCH "Build the benchmarks" ON)
option(AVS_FUZZ "Build the protocol reader's libFuzzer target fuzz/ (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(AVS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SuiteSparseUMFPACK REQUIRED)
find_package(Gmsh REQUIRED)  # engine/bodyfitted/: the slit mesh of the body-fitted reference

add_subdirectory(contract)
add_subdirectory(engine)
add_subdirectory(indices)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reports/CMakeLists.txt)
  add_subdirectory(reports)
endif()
add_subdirectory(study)

if(AVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AVS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AVS_FUZZ)
  add_subdirectory(fuzz)
endif()
