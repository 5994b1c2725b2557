# avs_study: the protocol reader, the case runner, the indices wiring, the summary and the ranking
# guard (a library, so that the tests drive it), and the command-line driver `study` (main.cpp).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM STUDY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# avs_protocol: the protocol reader alone (schema table, limits, rules, the engine's checks), so
# that the fuzz target (fuzz/) links no more than the reader and the engine.
set(PROTOCOL_SOURCES protocol.cpp protocol_config.cpp protocol_limits.cpp schema.cpp config_rules.cpp
                     config_size_rules.cpp to_engine.cpp)
list(TRANSFORM PROTOCOL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM STUDY_SOURCES ${PROTOCOL_SOURCES})
add_library(avs_protocol ${PROTOCOL_SOURCES})
target_include_directories(avs_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avs_protocol PUBLIC avs_engine avs_contract nlohmann_json::nlohmann_json)
# The code version the results are stamped with: project version + hash of the sources.
set(CODE_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/study/code_version.hpp)
add_custom_target(avs_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CODE_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/code_hash.cmake
  BYPRODUCTS ${CODE_VERSION_HEADER}
  COMMENT "Hashing the sources for the code version")
add_library(avs_study ${STUDY_SOURCES})
add_dependencies(avs_study avs_code_version)
target_include_directories(avs_study PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(avs_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avs_study PUBLIC avs_protocol avs_engine avs_indices avs_contract nlohmann_json::nlohmann_json)
if(TARGET avs_reports)
  target_link_libraries(avs_study PUBLIC avs_reports)
  target_compile_definitions(avs_study PUBLIC AVS_HAVE_REPORTS=1)
endif()
target_compile_definitions(avs_study PUBLIC AVS_VERSION="${PROJECT_VERSION}")
# Optional: the study on a cluster through MPI (study/mpi_run.hpp), when CMake finds it (Debian
# openmpi-bin + libopenmpi-dev, installed by scripts/setup.sh); -DAVS_WITH_MPI=OFF to leave it out.
option(AVS_WITH_MPI "run studies across MPI ranks (mpirun -n N study PROTOCOL)" ON)
if(AVS_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(AVS_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(avs_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(avs_study PUBLIC AVS_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  message(STATUS "study: MPI found (${MPI_CXX_LIBRARIES}): mpirun -n N study PROTOCOL")
endif()

add_executable(study main.cpp)
target_link_libraries(study PRIVATE avs_study CLI11::CLI11)
