# One executable per test file, so that one subsystem's test cannot break another's build. A file
# named test_<subsystem>_*.cpp links that subsystem's library (and what it depends on), otherwise all.
# Labels: every test is `full`; all but the slow ones below are also `quick` (ctest -L quick: about
# a minute on this project's 2-core machine). A test that takes more than ~10 s goes on this list.
set(HARDPACK_SLOW_TESTS test_certify_ls_packings test_cli_bench_accuracy test_ls_protocol test_analysis_compacity
                        test_cli_outputs test_cli_interrupt test_soft_jamming_onset test_jamming_walls)
find_package(doctest REQUIRED)
file(GLOB HARDPACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${HARDPACK_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^test_([a-z]+).*" "\\1" subsystem ${name})
  if(TARGET hardpack_${subsystem})
    set(library hardpack_${subsystem})
  else()
    set(library hardpack)
  endif()
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${library} doctest::doctest)
  target_compile_definitions(${name} PRIVATE
    HARDPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HARDPACK_CLI="$<TARGET_FILE:hardpack-cli>"
    HARDPACK_MPIEXEC="$<$<BOOL:${MPI_CXX_FOUND}>:${MPIEXEC_EXECUTABLE}>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 1500 LABELS full)
  if(NOT name IN_LIST HARDPACK_SLOW_TESTS)
    set_tests_properties(${name} PROPERTIES LABELS "quick;full")
  endif()
endforeach()

# Voro++ (Debian voro++-dev) is the independent reference for the radical Voronoi tests.
foreach(name test_voronoi_voropp test_voronoi_walls)
  if(TARGET ${name})
    find_library(VOROPP_LIBRARY voro++ REQUIRED)
    target_link_libraries(${name} PRIVATE ${VOROPP_LIBRARY})
  endif()
endforeach()

# The certificate tests certify packings made by the LS protocol, and the exact-jamming tests start from them.
foreach(name test_certify_ls_packings test_certify_rigidity test_certify_floppy_motion test_jamming_sequential_lp)
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE hardpack_ls)
  endif()
endforeach()
# The soft onset is certified, shrunk to contact, as a hard-sphere packing.
if(TARGET test_soft_jamming_onset)
  target_link_libraries(test_soft_jamming_onset PRIVATE hardpack_certify)
endif()
