# avs_reports: the HTML report of a study, rendered off-screen with OpenCV from the study's output
# files only (docs/results.md is the contract, docs/reports.md the description). Links no solver
# code: it reads VTU/VTP/PVD/CSV/JSON files.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs freetype)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(avs_reports ${REPORTS_SOURCES})
target_include_directories(avs_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(avs_reports SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(avs_reports PUBLIC avs_contract avs_indices opencv_core opencv_imgproc opencv_imgcodecs opencv_freetype
                      nlohmann_json::nlohmann_json)
