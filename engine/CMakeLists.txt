# avs_engine: mesh, P1/P1 fluid solver, embedded surface, structure, coupling, the run entry point
# and its file writers. Knows nothing of JSON, HTML or clinical units; the file formats come from
# avs_contract (the results contract).
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(avs_engine ${ENGINE_SOURCES})
target_include_directories(avs_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avs_engine PUBLIC Eigen3::Eigen avs_contract PRIVATE SuiteSparse::UMFPACK Gmsh::Gmsh)
