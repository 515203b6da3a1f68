# whole-file writes, shared by the engine and the analysis tools
add_library(bedload_io STATIC atomic_file.cpp)
target_include_directories(bedload_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(BEDLOAD_ENGINE_SOURCES
  params.cpp manifest.cpp fluid.cpp scene.cpp neighbors.cpp step.cpp integrate.cpp solid_fraction.cpp momentum_balance.cpp
  body_forces.cpp contacts.cpp observables.cpp run.cpp checkpoint.cpp
  output_h5.cpp output_xdmf.cpp input_h5.cpp study.cpp series_text.cpp bench_scene.cpp)
add_library(bedload_engine STATIC ${BEDLOAD_ENGINE_SOURCES})
target_include_directories(bedload_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bedload_engine PUBLIC bedload_io nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_include_directories(bedload_engine PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(bedload_engine PUBLIC ${HDF5_DEFINITIONS})
add_dependencies(bedload_engine bedload_version)

add_executable(bedload main.cpp kernel_dispatch.cpp)
target_link_libraries(bedload PRIVATE bedload_engine)
add_dependencies(bedload bedload_version)

# The kernels (kernel_dispatch.hpp): the engine's time step (the stages of
# step.hpp) built again for AVX2 and AVX-512, with the rest of the engine from
# the portable library, beside the launcher, which loads the widest this CPU runs.
set(BEDLOAD_STEP_SOURCES step.cpp integrate.cpp body_forces.cpp contacts.cpp neighbors.cpp solid_fraction.cpp
                         momentum_balance.cpp)
if(BEDLOAD_KERNELS)
  set_target_properties(bedload_engine bedload_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(kernel arch IN ZIP_LISTS BEDLOAD_KERNEL_NAMES BEDLOAD_KERNEL_ARCHS)
    # the step's own objects come first, so the library's portable copies of them are never linked in
    add_library(bedload_kernel_${kernel} MODULE ${BEDLOAD_STEP_SOURCES} main.cpp)
    target_compile_definitions(bedload_kernel_${kernel} PRIVATE BEDLOAD_KERNEL_LIBRARY)
    target_compile_options(bedload_kernel_${kernel} PRIVATE -march=${arch})
    target_link_libraries(bedload_kernel_${kernel} PRIVATE bedload_engine)
    add_dependencies(bedload bedload_kernel_${kernel})
  endforeach()
  target_compile_definitions(bedload PRIVATE BEDLOAD_KERNELS)
  target_link_libraries(bedload PRIVATE ${CMAKE_DL_LIBS})
endif()
