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

# The kernels (kernel_dispatch.hpp): the whole engine built again for AVX2 and
# AVX-512, beside the launcher, which loads the widest this CPU runs.
if(BEDLOAD_KERNELS)
  foreach(kernel arch IN ZIP_LISTS BEDLOAD_KERNEL_NAMES BEDLOAD_KERNEL_ARCHS)
    add_library(bedload_kernel_${kernel} MODULE ${BEDLOAD_ENGINE_SOURCES} main.cpp atomic_file.cpp)
    target_compile_definitions(bedload_kernel_${kernel} PRIVATE BEDLOAD_KERNEL_LIBRARY ${HDF5_DEFINITIONS})
    target_compile_options(bedload_kernel_${kernel} PRIVATE -march=${arch})
    target_include_directories(bedload_kernel_${kernel} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                               ${CMAKE_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
    target_link_libraries(bedload_kernel_${kernel} PRIVATE nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
    add_dependencies(bedload_kernel_${kernel} bedload_version)
    add_dependencies(bedload bedload_kernel_${kernel})
  endforeach()
  target_compile_definitions(bedload PRIVATE BEDLOAD_KERNELS)
  target_link_libraries(bedload PRIVATE ${CMAKE_DL_LIBS})
endif()
