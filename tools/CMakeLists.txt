file(GLOB HARDPACK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hardpack/*.cpp)
add_executable(hardpack-cli ${HARDPACK_CLI_SOURCES})
set_target_properties(hardpack-cli PROPERTIES OUTPUT_NAME hardpack RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(hardpack-cli PRIVATE hardpack hardpack_bench)
# The source tree's scripts, the last place the CLI looks for them (an absolute path: __FILE__ is not,
# under compiler launchers or -ffile-prefix-map).
target_compile_definitions(hardpack-cli PRIVATE HARDPACK_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(MPI_CXX_FOUND)
  target_link_libraries(hardpack-cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(hardpack-cli PRIVATE HARDPACK_MPI)
endif()
