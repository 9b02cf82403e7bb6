# libFuzzer harnesses: the scene reader (YAML with includes and --set lines), the PNG reader of
# `compare` and the series.csv reader of `plot`. Built with -DSAWTOOTH_FUZZ=ON by clang only (run by
# tests/fuzz/run_fuzzers.sh). Each harness links just the sources of its reader, compiled with the
# fuzzer's coverage instrumentation, AddressSanitizer and UBSan; yaml-cpp and libpng are the system's.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SAWTOOTH_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

file(GLOB FUZZ_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/scene_*.cpp)
add_library(fuzz_scene_reader STATIC ${FUZZ_SCENE_SOURCES} ${CMAKE_SOURCE_DIR}/app/units.cpp
            ${CMAKE_SOURCE_DIR}/sim/scene.cpp)
target_include_directories(fuzz_scene_reader PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fuzz_scene_reader PUBLIC yaml-cpp Eigen3::Eigen)
target_compile_definitions(fuzz_scene_reader PUBLIC SAWTOOTH_VERSION="${PROJECT_VERSION}")

pkg_check_modules(FUZZ_PNG REQUIRED IMPORTED_TARGET libpng)
add_library(fuzz_png_reader STATIC ${CMAKE_SOURCE_DIR}/render/png_io.cpp)
target_include_directories(fuzz_png_reader PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fuzz_png_reader PUBLIC PkgConfig::FUZZ_PNG)

add_library(fuzz_series_reader STATIC ${CMAKE_SOURCE_DIR}/render/series_table.cpp)
target_include_directories(fuzz_series_reader PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fuzz_series_reader PUBLIC Eigen3::Eigen)

foreach(lib fuzz_scene_reader fuzz_png_reader fuzz_series_reader)
  target_compile_options(${lib} PRIVATE ${FUZZ_FLAGS})
endforeach()

foreach(name scene_reader png_reader series_reader)
  add_executable(fuzz_${name}_main fuzz_${name}.cpp)
  set_target_properties(fuzz_${name}_main PROPERTIES OUTPUT_NAME fuzz_${name})
  target_compile_options(fuzz_${name}_main PRIVATE ${FUZZ_FLAGS})
  target_link_options(fuzz_${name}_main PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name}_main PRIVATE fuzz_${name})
endforeach()
