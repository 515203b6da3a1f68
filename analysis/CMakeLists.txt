# The analysis: a library of the paper's laws, the fits, the scores and the
# report (lib/), and the command-line tools over it (tools/), which link no
# engine code beyond bedload_io (whole-file writes, HDF5 arrays).
# Includes are written from this folder ("lib/laws.hpp") and from engine/ ("core/...").
add_library(bedload_analysis STATIC lib/fit.cpp lib/laws.cpp lib/summaries.cpp lib/analyze.cpp lib/check.cpp lib/first_screen.cpp lib/matched_stage.cpp lib/momentum_bound.cpp lib/seed_scatter.cpp lib/law_registry.cpp
            lib/convergence.cpp lib/time_step_bias.cpp lib/threshold_study.cpp lib/score.cpp lib/ensemble.cpp lib/markdown_html.cpp lib/regress.cpp
            lib/longterm.cpp lib/fidelity_table.cpp lib/fit_domain.cpp)
target_include_directories(bedload_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedload_analysis PUBLIC bedload_io GSL::gsl nlohmann_json::nlohmann_json)

function(bedload_tool name source)
  add_executable(${name} tools/${source})
  target_link_libraries(${name} PRIVATE bedload_analysis)
endfunction()

bedload_tool(bedload-fit bedload_fit.cpp)
target_include_directories(bedload-fit PRIVATE ${CMAKE_BINARY_DIR}/generated)  # version.hpp
add_dependencies(bedload-fit bedload_version)
bedload_tool(bedload-check bedload_check.cpp)
bedload_tool(bedload-baseline bedload_baseline.cpp)
bedload_tool(bedload-score bedload_score.cpp)
bedload_tool(bedload-ensemble bedload_ensemble.cpp)
bedload_tool(bedload-html bedload_html.cpp)
