cmake_minimum_required(VERSION 3.20)
project(sawtooth VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAWTOOTH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SAWTOOTH_TESTS "Build the test suite" ON)
# The solver is compiled for the building machine's CPU (AVX2/AVX-512 encodings; 5-10 % faster in
# `sawtooth bench` here). Floating-point contraction stays off (ISO C++ mode), so results are the same
# IEEE operations as a generic build. Turn off to build a binary for other machines.
option(SAWTOOTH_NATIVE "Compile the solver with -march=native" ON)
# libFuzzer harnesses of the input readers (docs/FUZZING.md), and nothing else: needs clang++.
option(SAWTOOTH_FUZZ "Build only the libFuzzer harnesses in tests/fuzz (clang)" OFF)

add_compile_options(-Wall -Wextra)
if(SAWTOOTH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Line tables (-g1) name file and line in every sanitizer report at a third of the compile time of full
  # debug information; -O1 halves the compile time of the tests and the app (-O2 stays on the solver,
  # whose loops the sanitized tests spend their time in: set on sawtooth_sim below).
  add_compile_options(-g1 -O1)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # The instrumentation keeps some `omp simd` loops scalar; clang says so for each (a remark, not a fault).
    add_compile_options(-Wno-pass-failed)
  endif()
endif()
# Release: fast but IEEE-exact (no -ffast-math), so results are reproducible bit for bit.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # Debian nlohmann-json3-dev: run.json and the other JSON files
find_package(ZLIB REQUIRED)  # the VTK trajectory's compressed arrays (vtkZLibDataCompressor)

# --- build information: the git commit and dirty flag, refreshed at every build (cmake/build_info.cmake).
set(SAWTOOTH_BUILD_INFO_DIR ${CMAKE_BINARY_DIR}/generated)
set(SAWTOOTH_BUILD_INFO_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${SAWTOOTH_BUILD_INFO_DIR}/sawtooth_build_info.h
    -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${SAWTOOTH_BUILD_INFO_ARGS})
add_custom_target(sawtooth_build_info
  COMMAND ${CMAKE_COMMAND} ${SAWTOOTH_BUILD_INFO_ARGS}
  BYPRODUCTS ${SAWTOOTH_BUILD_INFO_DIR}/sawtooth_build_info.h
  COMMENT "Recording the git commit of the source tree"
  VERBATIM)

if(SAWTOOTH_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# --- sim: the DEM solver. Eigen (and OpenMP for optional threads) only. -----------------------
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/*.cpp)
add_library(sawtooth_sim STATIC ${SIM_SOURCES})
target_include_directories(sawtooth_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sawtooth_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(sawtooth_sim PUBLIC SAWTOOTH_VERSION="${PROJECT_VERSION}")
# The solver never reads errno: without this, every std::sqrt is a call guarded by a branch, and the
# pair pass's contact loop (sim/pair_forces.cpp) cannot be vectorized. Results are unchanged (IEEE sqrt).
target_compile_options(sawtooth_sim PRIVATE -fno-math-errno)
if(SAWTOOTH_SANITIZE)
  target_compile_options(sawtooth_sim PRIVATE -O2)  # after the -O1 above, so it wins
endif()
if(SAWTOOTH_NATIVE)
  target_compile_options(sawtooth_sim PRIVATE -march=native -ffp-contract=off)
endif()

# --- render: OSMesa frames, PNG, movie encoder, plots, text. ------------------------------------
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
if(RENDER_SOURCES)
  pkg_check_modules(RENDER_DEPS REQUIRED IMPORTED_TARGET
    osmesa libpng freetype2 libavcodec libavformat libavutil libswscale plplot-c++)
  add_library(sawtooth_render STATIC ${RENDER_SOURCES})
  target_link_libraries(sawtooth_render PUBLIC sawtooth_sim PRIVATE PkgConfig::RENDER_DEPS)
  target_include_directories(sawtooth_render PRIVATE ${SAWTOOTH_BUILD_INFO_DIR})
  add_dependencies(sawtooth_render sawtooth_build_info)
endif()

# --- app: scene reader (the only yaml-cpp user), commands, main. --------------------------------
# app/ by what it does: scene/ (reader, units, resolved JSON), run/ (the run command, its loop, outputs and
# checkpoints), trajectory/ (VTK and LAMMPS writers), studies/ (sweep, figures, tradeoff), tools/ (render,
# plot, panel, compare, bench, check), cli/ (arguments and usage); main.cpp at the top.
file(GLOB APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*/*.cpp)
add_library(sawtooth_app STATIC ${APP_LIB_SOURCES})
target_link_libraries(sawtooth_app PUBLIC sawtooth_sim yaml-cpp nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
if(TARGET sawtooth_render)
  target_link_libraries(sawtooth_app PUBLIC sawtooth_render)
endif()
target_compile_definitions(sawtooth_app PUBLIC SAWTOOTH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(sawtooth_app PRIVATE ${SAWTOOTH_BUILD_INFO_DIR})
add_dependencies(sawtooth_app sawtooth_build_info)

# The flags that decide how the solver rounds, for the regression manifest (app/run/provenance.h): a
# baseline recorded under other flags is stale, not a regression.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SAWTOOTH_BUILD_TYPE_UPPER)
set(SAWTOOTH_FLAG_TEXT "${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SAWTOOTH_BUILD_TYPE_UPPER}} -fno-math-errno")
if(SAWTOOTH_NATIVE)
  string(APPEND SAWTOOTH_FLAG_TEXT " -march=native -ffp-contract=off")
endif()
if(SAWTOOTH_SANITIZE)
  string(APPEND SAWTOOTH_FLAG_TEXT " -fsanitize=address,undefined")
endif()
string(REGEX REPLACE "  +" " " SAWTOOTH_FLAG_TEXT "${SAWTOOTH_FLAG_TEXT}")
set_source_files_properties(${CMAKE_SOURCE_DIR}/app/run/provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS "SAWTOOTH_BUILD_FLAGS=\"${SAWTOOTH_FLAG_TEXT}\"")

add_executable(sawtooth app/main.cpp)
target_link_libraries(sawtooth PRIVATE sawtooth_app)

# --- tests ----------------------------------------------------------------------------------------
if(SAWTOOTH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
