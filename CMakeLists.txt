cmake_minimum_required(VERSION 3.18)
project(liggghts-clay LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -fno-math-errno lets sqrt compile to one instruction (no errno branch)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -fno-math-errno")

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)
# The tests and postprocess/ need Debian's numpy, scipy, matplotlib and VTK
# (python3-paraview's) modules, which Debian installs for its own interpreter:
# scripts/build.sh passes -DPython3_EXECUTABLE=/usr/bin/python3, since another
# python3 found first on PATH (pyenv, conda) does not see them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, scipy, matplotlib, vtk"
                RESULT_VARIABLE clay_py_ok OUTPUT_QUIET ERROR_VARIABLE clay_py_err)
if(NOT clay_py_ok EQUAL 0)
  message(FATAL_ERROR "Python3_EXECUTABLE=${Python3_EXECUTABLE} cannot import numpy, scipy, "
    "matplotlib and vtk (${clay_py_err}). Run scripts/install-deps.sh and configure with "
    "-DPython3_EXECUTABLE=/usr/bin/python3 (Debian's interpreter, which sees Debian's packages).")
endif()
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts REQUIRED)
find_library(LIGGGHTS_LIBRARY liggghts REQUIRED)

include(cmake/GenerateStyleHeaders.cmake)
clay_generate_style_headers(${CMAKE_BINARY_DIR}/generated ${LIGGGHTS_INCLUDE_DIR}
                            ${CMAKE_SOURCE_DIR}/src/liggghts)

# Our own code warns at -Wall -Wextra; LIGGGHTS' headers are system headers.
set(CLAY_WARNINGS -Wall -Wextra)

# --- the pure law: header-only, no LIGGGHTS include
add_library(clay_law INTERFACE)
target_include_directories(clay_law INTERFACE src/law)

# --- soil-property regressions (Table 2) and the soil-state mapping
add_library(clay_soil STATIC src/soil/soil_regressions.cpp src/soil/soil_mapping.cpp
                             src/soil/soil_coefficients_file.cpp src/soil/soil_report.cpp)
target_include_directories(clay_soil PUBLIC src/soil)
target_compile_options(clay_soil PRIVATE ${CLAY_WARNINGS})
add_executable(clay-soil src/soil/clay_soil_main.cpp)
target_link_libraries(clay-soil PRIVATE clay_soil)
target_compile_options(clay-soil PRIVATE ${CLAY_WARNINGS})

# --- the LIGGGHTS adapter and the liggghts-clay executable
add_library(clay_liggghts OBJECT src/liggghts/clay_register.cpp)
target_include_directories(clay_liggghts PUBLIC src/liggghts ${CMAKE_BINARY_DIR}/generated)
target_include_directories(clay_liggghts SYSTEM PUBLIC ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(clay_liggghts PUBLIC clay_law MPI::MPI_CXX)
target_compile_options(clay_liggghts PRIVATE ${CLAY_WARNINGS})
add_executable(liggghts-clay src/liggghts/main.cpp $<TARGET_OBJECTS:clay_liggghts>)
target_link_libraries(liggghts-clay PRIVATE clay_liggghts ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
target_compile_options(liggghts-clay PRIVATE ${CLAY_WARNINGS})

# --- the law along a prescribed overlap history (tests, docs figure)
add_executable(clay-law-replay src/tools/clay_law_replay.cpp)
target_link_libraries(clay-law-replay PRIVATE clay_law)
target_compile_options(clay-law-replay PRIVATE ${CLAY_WARNINGS})

enable_testing()
add_subdirectory(tests)
