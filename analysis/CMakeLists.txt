add_library(bedload_analysis STATIC fit.cpp laws.cpp summaries.cpp analyze.cpp check.cpp convergence.cpp score.cpp ensemble.cpp markdown_html.cpp regress.cpp longterm.cpp)
target_include_directories(bedload_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedload_analysis PUBLIC bedload_io GSL::gsl nlohmann_json::nlohmann_json)

add_executable(bedload-fit bedload_fit.cpp)
target_include_directories(bedload-fit PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bedload-fit PRIVATE bedload_analysis bedload_engine)
add_dependencies(bedload-fit bedload_version)

add_executable(bedload-check bedload_check.cpp)
target_link_libraries(bedload-check PRIVATE bedload_analysis)

add_executable(bedload-baseline bedload_baseline.cpp)
target_link_libraries(bedload-baseline PRIVATE bedload_io nlohmann_json::nlohmann_json)

add_executable(bedload-score bedload_score.cpp)
target_link_libraries(bedload-score PRIVATE bedload_analysis)

add_executable(bedload-ensemble bedload_ensemble.cpp)
target_link_libraries(bedload-ensemble PRIVATE bedload_analysis)

add_executable(bedload-html bedload_html.cpp)
target_link_libraries(bedload-html PRIVATE bedload_analysis)
