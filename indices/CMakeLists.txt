# avs_indices: the clinical indices of SPEC §4 / INDICES-REFERENCE A0–A8 as pure functions on plain
# arrays (profiles and waveforms). Standard library only: it links nothing and knows no solver.
file(GLOB INDICES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(avs_indices ${INDICES_SOURCES})
target_include_directories(avs_indices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
