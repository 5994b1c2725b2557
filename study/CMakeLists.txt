# avs_study: the command-line driver `study`.
find_package(CLI11 REQUIRED)
add_executable(study main.cpp)
target_link_libraries(study PRIVATE avs_engine CLI11::CLI11)
target_compile_definitions(study PRIVATE AVS_VERSION="${PROJECT_VERSION}")
