# The benchmarks and sweeps: a library of measurements that print their tables (the `hardpack bench`
# commands parse their options and call it), on the subsystem libraries only.
file(GLOB HARDPACK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_*.cpp)
add_library(hardpack_bench STATIC ${HARDPACK_BENCH_SOURCES})
target_include_directories(hardpack_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hardpack_bench PUBLIC hardpack_protocols hardpack_voronoi hardpack_enumeration hardpack_interop)
# As the engine's protocol files (lib/CMakeLists.txt): the engine benchmark times the same code.
set_source_files_properties(engine_benchmark.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# Radical Voronoi against Voro++ (Debian voro++-dev), a separate program: ./bench_voronoi [N] [radius_ratio]
# [repeats]. It computes the Voro++ cells with the Voronoi tests' helpers (tests/test_voronoi_*.hpp).
find_library(VOROPP_LIBRARY voro++)
if(VOROPP_LIBRARY)
  add_executable(bench_voronoi bench_voronoi.cpp)
  target_include_directories(bench_voronoi PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(bench_voronoi PRIVATE hardpack_voronoi ${VOROPP_LIBRARY})
  target_compile_definitions(bench_voronoi PRIVATE HARDPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
