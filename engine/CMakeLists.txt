# The engine in floors (engine/README.md): core <- physics, setup <- run <- io <- cli.
# Includes are written from this folder: "core/params.hpp".

# whole-file writes and the HDF5 primitives, shared by the engine and the
# analysis tools (which link no other engine code)
add_library(bedload_io STATIC core/atomic_file.cpp io/h5_file.cpp)
target_include_directories(bedload_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(bedload_io PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(bedload_io PUBLIC ${HDF5_C_LIBRARIES})

# the time step: the stages and the fluid models (built again for each kernel, below)
set(BEDLOAD_STEP_SOURCES
  physics/step.cpp physics/integrate.cpp physics/body_forces.cpp physics/contacts.cpp
  physics/neighbors.cpp physics/solid_fraction.cpp physics/flow_extras.cpp
  physics/fluid_models/registry.cpp physics/fluid_models/none.cpp
  physics/fluid_models/two_region.cpp physics/fluid_models/momentum_balance.cpp)
set(BEDLOAD_ENGINE_SOURCES
  core/params.cpp core/fluid.cpp
  ${BEDLOAD_STEP_SOURCES}
  setup/manifest.cpp setup/scene.cpp setup/study.cpp setup/physics_stamp.cpp
  setup/error_budget.cpp
  run/run.cpp run/observables.cpp run/checkpoint.cpp run/reference_scenes.cpp run/bench_scene.cpp
  io/output_h5.cpp io/output_xdmf.cpp io/input_h5.cpp io/series_text.cpp)
add_library(bedload_engine STATIC ${BEDLOAD_ENGINE_SOURCES})
target_include_directories(bedload_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bedload_engine PUBLIC bedload_io nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_include_directories(bedload_engine PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(bedload_engine PUBLIC ${HDF5_DEFINITIONS})
add_dependencies(bedload_engine bedload_version)

add_executable(bedload cli/main.cpp cli/kernel_dispatch.cpp)
target_link_libraries(bedload PRIVATE bedload_engine)
add_dependencies(bedload bedload_version)

# The time step for each instruction set (objects, PIC): linked into the kernels
# below and, for AVX-512, into a second build of the physics tests (tests/CMakeLists.txt),
# so that the AVX-512 code paths run under GoogleTest and the sanitizers too
if(NOT BEDLOAD_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  foreach(kernel arch IN ZIP_LISTS BEDLOAD_KERNEL_NAMES BEDLOAD_KERNEL_ARCHS)
    if(BEDLOAD_KERNELS OR kernel STREQUAL "avx512")
      add_library(bedload_step_${kernel} OBJECT ${BEDLOAD_STEP_SOURCES})
      target_compile_options(bedload_step_${kernel} PRIVATE -march=${arch})
      set_target_properties(bedload_step_${kernel} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      target_link_libraries(bedload_step_${kernel} PUBLIC bedload_engine)  # its includes and definitions
    endif()
  endforeach()
endif()

# The kernels (cli/kernel_dispatch.hpp): the engine's time step built again
# for AVX2 and AVX-512, with the rest of the engine from the portable library,
# beside the launcher, which loads the widest this CPU runs.
if(BEDLOAD_KERNELS)
  set_target_properties(bedload_engine bedload_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(kernel arch IN ZIP_LISTS BEDLOAD_KERNEL_NAMES BEDLOAD_KERNEL_ARCHS)
    # the step's own objects come first, so the library's portable copies of them are never linked in
    add_library(bedload_kernel_${kernel} MODULE $<TARGET_OBJECTS:bedload_step_${kernel}> cli/main.cpp)
    target_compile_definitions(bedload_kernel_${kernel} PRIVATE BEDLOAD_KERNEL_LIBRARY)
    target_compile_options(bedload_kernel_${kernel} PRIVATE -march=${arch})
    target_link_libraries(bedload_kernel_${kernel} PRIVATE bedload_engine)
    add_dependencies(bedload bedload_kernel_${kernel})
  endforeach()
  target_compile_definitions(bedload PRIVATE BEDLOAD_KERNELS)
  target_link_libraries(bedload PRIVATE ${CMAKE_DL_LIBS})
endif()
