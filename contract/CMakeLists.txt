# avs_contract: the results contract (docs/results.md) as code, with no solver dependency: the
# record types and their file columns (series.csv, sections.csv, axis.csv, profiles.csv), the
# quantity keys and units, the case status, the CSV format (write and read), atomic writes and
# XML/HTML escaping. The engine's writers, the study and the reports all use it; it links
# nothing but the standard library.
file(GLOB RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(avs_contract ${RESULTS_SOURCES})
target_include_directories(avs_contract PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
