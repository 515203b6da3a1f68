# whole-file writes, shared by the engine and the analysis tools
add_library(bedload_io STATIC atomic_file.cpp)
target_include_directories(bedload_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(bedload_engine STATIC
  params.cpp manifest.cpp fluid.cpp scene.cpp neighbors.cpp step.cpp integrate.cpp solid_fraction.cpp momentum_balance.cpp
  body_forces.cpp contacts.cpp observables.cpp run.cpp checkpoint.cpp
  output_h5.cpp output_xdmf.cpp input_h5.cpp study.cpp series_text.cpp bench_scene.cpp)
target_include_directories(bedload_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bedload_engine PUBLIC bedload_io nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_include_directories(bedload_engine PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(bedload_engine PUBLIC ${HDF5_DEFINITIONS})
add_dependencies(bedload_engine bedload_version)

add_executable(bedload main.cpp)
target_link_libraries(bedload PRIVATE bedload_engine)
add_dependencies(bedload bedload_version)
