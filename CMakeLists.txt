cmake_minimum_required(VERSION 3.20)
project(colony VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -fno-math-errno lets sqrt inline (no errno branch); it changes no result. -ffp-contract=off: no a*b + c fused
# into one rounding behind the source's back (GCC's default in ISO C, not clang's), so that the force kernel's
# scalar and vector versions (sim/pair_kernel.c) give the same bits with either compiler
add_compile_options(-Wall -Wextra -fno-math-errno -ffp-contract=off)
add_compile_definitions(_GNU_SOURCE)
# the internal headers by their room: "sim/run.h", "render/render.h" (include/ holds only the public API)
include_directories(${CMAKE_SOURCE_DIR})
# The libFuzzer harnesses of tests/fuzz (scripts/fuzz.sh configures them: CC=clang, -DCOLONY_FUZZ=ON): then
# everything is built with AddressSanitizer, UBSan and the coverage the fuzzer follows
# (COLONY_FUZZ_ASAN=OFF: UBSan alone, for fast campaigns whose crashes are then replayed under AddressSanitizer)
option(COLONY_FUZZ "build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
option(COLONY_FUZZ_ASAN "with COLONY_FUZZ: AddressSanitizer too" ON)
if(COLONY_FUZZ)
  if(COLONY_FUZZ_ASAN)
    set(COLONY_SANITIZERS address,undefined)
  else()
    set(COLONY_SANITIZERS undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,${COLONY_SANITIZERS} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g -Wno-missing-field-initializers)
  add_link_options(-fsanitize=${COLONY_SANITIZERS})
endif()
# -O3 with -march=native would make results machine-specific; plain -O2 keeps one binary's bits reproducible
set(CMAKE_C_FLAGS_RELEASE "-O2")
# the libraries go into the Python module too (a shared object): position-independent, with calls between their
# own functions bound and inlined as in a program (-fno-semantic-interposition), so that the code is the same
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

find_package(OpenMP REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
# colony_* prefixes: the installed package (cmake/colonyConfig.cmake.in) defines the same names in the
# scope of a program that embeds the library, and must not overwrite its own HDF5_*, GSL_* or INIH_*
pkg_check_modules(colony_HDF5 REQUIRED IMPORTED_TARGET hdf5)
pkg_check_modules(colony_GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(colony_INIH REQUIRED IMPORTED_TARGET inih)
# the GL backends of render/context.c, each optional, at least one: EGL (Mesa's surfaceless platform) and OSMesa
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "colony's renderer needs EGL (libegl-dev, libegl-mesa0) or OSMesa (libosmesa6-dev)")
endif()
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(FT REQUIRED IMPORTED_TARGET freetype2)

# errors are shared by the simulation and the renderer
add_library(colony_err STATIC ${CMAKE_SOURCE_DIR}/sim/error.c)
target_include_directories(colony_err PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include/colony>)

# the library's rooms, each on the ones below it: api/ (the public API and the run driver) -> h5/ (the file
# format) -> scene/ (scenes, their initial state and cost) -> sim/ (the physics); tests/test_layers.sh checks it
file(GLOB COLONY_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/*.c ${CMAKE_SOURCE_DIR}/scene/*.c
     ${CMAKE_SOURCE_DIR}/h5/*.c ${CMAKE_SOURCE_DIR}/api/*.c)
list(REMOVE_ITEM COLONY_SIM_SOURCES ${CMAKE_SOURCE_DIR}/sim/error.c)
add_library(colony_sim STATIC ${COLONY_SIM_SOURCES})
# The grid path's and the subset's per-cell sums (forces.c) may be vectorised along a row (reassociated):
# measured 1.9x faster. Each cell's sum is still computed the same way whatever the thread count, so runs stay
# bit-reproducible for a build. Only this file: elsewhere isfinite() and exact rounding must keep their meaning.
# The list kernel (sim/pair_kernel.c, most of a run's time) is not reassociated: it vectorises across cells,
# each lane in the scalar's order, so its scalar, AVX2 and AVX-512 versions give the same bits.
set_source_files_properties(${CMAKE_SOURCE_DIR}/sim/forces.c PROPERTIES
  COMPILE_OPTIONS "-O3;-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
target_include_directories(colony_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include/colony>)
target_link_libraries(colony_sim PUBLIC colony_err OpenMP::OpenMP_C PkgConfig::colony_HDF5 PkgConfig::colony_GSL PkgConfig::colony_INIH m)
set_target_properties(colony_err PROPERTIES EXPORT_NAME err)
set_target_properties(colony_sim PROPERTIES EXPORT_NAME sim)

# the renderer: discs, colour maps, images, files; it knows nothing of cells (no sim/ headers but errors)
file(GLOB COLONY_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.c)
add_library(colony_render STATIC ${COLONY_RENDER_SOURCES})
target_include_directories(colony_render PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(colony_render PUBLIC colony_err PkgConfig::PNG PkgConfig::AV PkgConfig::FT m)
if(OSMESA_FOUND)
  target_compile_definitions(colony_render PRIVATE COLR_HAVE_OSMESA)
  target_link_libraries(colony_render PUBLIC PkgConfig::OSMESA)
endif()
if(EGL_FOUND)
  target_compile_definitions(colony_render PRIVATE COLR_HAVE_EGL)
  target_link_libraries(colony_render PUBLIC PkgConfig::EGL)
endif()
message(STATUS "GL backends: ${EGL_FOUND}${OSMESA_FOUND} (EGL ${EGL_VERSION}, OSMesa ${OSMESA_VERSION})")

# the pictures of frames (cells into discs, views, legends), the colony command's and the Python module's
add_library(colony_pictures STATIC app/picture.c app/decorate.c)
target_link_libraries(colony_pictures PUBLIC colony_sim colony_render)
# the commands (everything of app/ but main.c): the colony program's, and the fuzz harnesses' of its parsers
add_library(colony_app STATIC app/report.c app/run_cmd.c app/join_cmd.c app/opts.c app/render_cmd.c app/movie_cmd.c
            app/insitu.c app/panel_cmd.c app/sweep/sweep.c app/sweep/sweep_cmd.c app/sweep/sweep_mpi.c app/export_cmd.c
            app/theory_cmd.c app/analyze_cmd.c app/output.c)
target_link_libraries(colony_app PUBLIC colony_pictures colony_sim colony_render)
add_executable(colony app/main.c bench/throughput.c bench/accuracy.c bench/render.c)
target_include_directories(colony PRIVATE ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(colony PRIVATE colony_app colony_pictures colony_sim colony_render)
# MPI is optional: with it, colony sweep under mpirun/srun spreads its runs over the ranks (app/sweep/sweep_mpi.c)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_compile_definitions(colony_app PRIVATE COLONY_HAVE_MPI)
  target_link_libraries(colony_app PUBLIC MPI::MPI_C)
  message(STATUS "MPI found (${MPI_C_LIBRARY_VERSION_STRING}): colony sweep runs under mpirun")
else()
  message(STATUS "MPI not found: colony sweep runs on one machine only")
endif()

# The simulation library for programs that embed it: `cmake --install build --prefix P`, then in the
# program's CMakeLists.txt `find_package(colony REQUIRED)` and `target_link_libraries(prog colony::sim)`
# (examples/ is such a program; ctest builds it against an install).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS colony_sim colony_err EXPORT colonyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS colony RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# include/ is the public API and nothing else (colony.h, its errors, the continuum theory)
file(GLOB COLONY_PUBLIC_HEADERS ${CMAKE_SOURCE_DIR}/include/*.h)
install(FILES ${COLONY_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/colony)
install(EXPORT colonyTargets NAMESPACE colony:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colony)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/colonyConfig.cmake.in ${CMAKE_BINARY_DIR}/colonyConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colony)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/colonyConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/colonyConfig.cmake ${CMAKE_BINARY_DIR}/colonyConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colony)

# the Python module (python/): Debian's python3-dev and python3-numpy
option(COLONY_PYTHON "build the Python module colony (python3-dev, python3-numpy)" ON)
if(COLONY_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3) # Debian's, which has python3-numpy: not a pyenv or venv python3 in PATH
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    add_subdirectory(python)
    message(STATUS "Python module colony: ${Python3_EXECUTABLE} ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION}")
  else()
    message(STATUS "Python module colony not built: no Python 3 with its headers and numpy (python3-dev, python3-numpy)")
  endif()
endif()

enable_testing()
add_subdirectory(tests)

if(COLONY_FUZZ)
  foreach(t fuzz_scene fuzz_h5 fuzz_sweep fuzz_frames)
    add_executable(${t} tests/fuzz/${t}.c)
    target_link_libraries(${t} PRIVATE colony_app colony_sim)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
