# One library per subsystem folder, linked along the architecture's dependencies. A folder with only
# headers (templates) becomes an interface library.
function(hardpack_subsystem name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(hardpack_${name} STATIC ${sources})
    target_link_libraries(hardpack_${name} PUBLIC ${ARG_DEPENDS})
  else()
    add_library(hardpack_${name} INTERFACE)
    target_link_libraries(hardpack_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()

add_library(hardpack_base INTERFACE)
target_include_directories(hardpack_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hardpack_base INTERFACE
  Boost::boost Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(hardpack_base INTERFACE HARDPACK_VERSION="${PROJECT_VERSION}")

hardpack_subsystem(core DEPENDS hardpack_base)
# The git revision, rewritten at every build but changed only with the revision (core/build_revision.hpp).
set(HARDPACK_REVISION_SOURCE ${CMAKE_BINARY_DIR}/generated/build_revision.cpp)
add_custom_target(hardpack_revision_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${HARDPACK_REVISION_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_build_revision.cmake
  BYPRODUCTS ${HARDPACK_REVISION_SOURCE})
add_library(hardpack_revision STATIC ${HARDPACK_REVISION_SOURCE})
add_dependencies(hardpack_revision hardpack_revision_file)
target_link_libraries(hardpack_revision PUBLIC hardpack_base)
target_link_libraries(hardpack_core PUBLIC hardpack_revision)
hardpack_subsystem(scene DEPENDS hardpack_core)
hardpack_subsystem(io DEPENDS hardpack_scene)
# Particle shapes: their pair rules (contact scale, overlap, surface gap) and the dispatch on a ParticleShape.
hardpack_subsystem(shapes DEPENDS hardpack_core)
hardpack_subsystem(analysis DEPENDS hardpack_core hardpack_shapes)
hardpack_subsystem(edmd DEPENDS hardpack_scene)
hardpack_subsystem(interop DEPENDS hardpack_io hardpack_analysis)
# CGAL's headers are heavy: only the voronoi folder includes them.
find_package(CGAL REQUIRED)
hardpack_subsystem(voronoi DEPENDS hardpack_analysis CGAL::CGAL)
# COIN-OR CLP (Debian coinor-libclp-dev) solves the jamming certificate's linear programs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev) factorises its contact networks, through Eigen.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
hardpack_subsystem(certify DEPENDS hardpack_analysis PkgConfig::CLP ${CHOLMOD_LIBRARY})
target_include_directories(hardpack_certify PUBLIC ${CHOLMOD_INCLUDE_DIR})
# Exact jamming by sequential linear programming, on the certificate's LP pieces.
hardpack_subsystem(jamming DEPENDS hardpack_certify)
hardpack_subsystem(ls DEPENDS hardpack_edmd hardpack_analysis hardpack_io hardpack_jamming)
hardpack_subsystem(mc DEPENDS hardpack_scene hardpack_shapes hardpack_analysis hardpack_jamming)
# Soft spheres: energy minimisation, jamming onset and compression above it, on the analyses' pair search.
hardpack_subsystem(soft DEPENDS hardpack_analysis)
# The one entry point from a scene to a packing (protocols/make_packing.hpp), with the packing
# document and the checkpoint file; and the forces a packing document gives (its imported
# contact_forces, its overlaps, or its certificate's).
hardpack_subsystem(protocols DEPENDS hardpack_ls hardpack_mc hardpack_soft hardpack_io hardpack_certify hardpack_interop)
hardpack_subsystem(enumeration DEPENDS hardpack_protocols)
# The files that instantiate the event-driven engine (lib/edmd) compile its square roots without the
# errno path (sqrt of a negative number is never taken there): the same results, 1-2 % faster
# (docs/engine.md). bench/CMakeLists.txt does the same for the engine benchmark.
set(HARDPACK_ENGINE_SOURCES ls/ls_protocol.cpp protocols/deposition_run.cpp)
set_source_files_properties(${HARDPACK_ENGINE_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# Everything, for the CLI.
add_library(hardpack INTERFACE)
target_link_libraries(hardpack INTERFACE hardpack_protocols hardpack_voronoi hardpack_enumeration hardpack_interop)
