cmake_minimum_required(VERSION 3.25)
project(reebdex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# Fuzzing (scripts/fuzz): clang's libFuzzer, with every library built under AddressSanitizer and
# UndefinedBehaviorSanitizer so that the targets in fuzz/ see memory errors and UB in core and api.
option(REEBDEX_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(REEBDEX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REEBDEX_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # the models' thumbnails (core/drawing/png_bytes.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(CLI11 2.1 CONFIG REQUIRED)  # the command line of the reebdex executable
# Asset formats (glTF/GLB with Draco, 3MF, Collada, FBX), read in the reader process (reader/).
find_package(assimp 5.2 CONFIG REQUIRED)
# 3MF (core/reading), in the same reader process: Assimp 5.2 crashes on real 3MF files. Its
# pkg-config file asks for libzip, which the library does not need: found directly.
find_library(LIB3MF_LIBRARY 3MF REQUIRED)
find_path(LIB3MF_INCLUDE_DIR Model/COM/NMR_DLLInterfaces.h PATH_SUFFIXES lib3mf REQUIRED)
# Simplification of meshes over the analysis budget (core/cleaning).
find_package(meshoptimizer CONFIG REQUIRED)
# The volumetric wrap of what cleaning cannot mend (core/wrapping). Debian's FindOpenVDB.cmake
# insists on Boost.Iostreams, which only OpenVDB's file I/O needs: the library and TBB directly.
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)  # OpenVDB's half floats, used by its grids' code inline
# The Laplace-Beltrami spectrum (core/signatures/laplace_spectrum.cpp, the only file using them):
# Spectra's shift-invert Lanczos over Eigen's sparse Cholesky. Both header-only.
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(spectra 1.0 CONFIG REQUIRED)
# CSV (RFC 4180) of labels files and eval's matrix (server/csv_text.cpp): libcsv, whose Debian
# package has neither a CMake nor a pkg-config file.
find_library(LIBCSV_LIBRARY NAMES libcsv.a csv REQUIRED)  # static: nothing to install to run
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
# The reader process's system call filter (reader/reader_sandbox.cpp).
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)
# Fourier transforms (FFTW; the thread-safe planner lives in fftw3_threads): the rigid term's
# (core/signatures/panoramic_views.cpp) and the spherical harmonics' along each ring of a sphere
# (spherical_harmonic_energies.cpp). Rays: Embree 3, for the panoramic views.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_THREADS_LIBRARY fftw3_threads REQUIRED)
find_package(embree 3.13 CONFIG REQUIRED)
# SIMD with run-time dispatch (Highway): ranking's first stage (core/matching/summary_bound_kernel.cpp).
find_package(hwy CONFIG REQUIRED)

# core/: mesh in, Reeb charts and signatures out. No HTTP, no SQLite.
file(GLOB_RECURSE REEBDEX_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(reebdex_core STATIC ${REEBDEX_CORE_SOURCES})
target_include_directories(reebdex_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reebdex_core PUBLIC Threads::Threads)
if(REEBDEX_FUZZ)
  # TBB's concurrent_hash_map (inlined into OpenVDB's mesh-to-volume code) walks its buckets
  # through a sentinel pointer value (0x3) that it downcasts without dereferencing: UBSan's
  # alignment check reports it at once. Not reebdex's code, nor reachable from the input: the
  # check is off for the one file that includes OpenVDB, every other check stays on.
  set_source_files_properties(core/wrapping/volumetric_wrap.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=alignment COMPILE_DEFINITIONS
                              REEBDEX_WRAP_WITH_LIBRARY_INSTANCES)
endif()
target_include_directories(reebdex_core PRIVATE ${LIB3MF_INCLUDE_DIR})
target_link_libraries(reebdex_core PRIVATE assimp::assimp ${LIB3MF_LIBRARY} meshoptimizer::meshoptimizer
                      ${OPENVDB_LIBRARY} TBB::tbb Imath::Imath Spectra::Spectra PNG::PNG
                      embree ${FFTW3_THREADS_LIBRARY} PkgConfig::FFTW3 hwy::hwy)

# Where the daemon looks for the reader last (core/reading/reader_location.h): the build's own,
# for the test executables in build/tests/. On this one file only: the rest of core keeps its
# flags (and its ccache entries).
set_source_files_properties(core/reading/reader_location.cpp PROPERTIES COMPILE_DEFINITIONS
                            REEBDEX_BUILD_READER="$<TARGET_FILE:reebdex-reader>")

# reader/: the reebdex-reader executable, in which Assimp and lib3mf parse the asset formats, one
# fresh process per read, sandboxed (core/reading/reader_process.h, reader/reader_sandbox.h).
# Beside the reebdex executable, where the daemon looks for it.
file(GLOB REEBDEX_READER_SOURCES CONFIGURE_DEPENDS reader/*.cpp)
add_executable(reebdex-reader ${REEBDEX_READER_SOURCES})
target_link_libraries(reebdex-reader PRIVATE reebdex_core PkgConfig::SECCOMP)
# Each read starts it: only the libraries the parse calls are loaded (not OpenVDB's, TBB's, ...).
target_link_options(reebdex-reader PRIVATE -Wl,--as-needed)
set_target_properties(reebdex-reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# storage/: the SQLite index and the in-memory snapshot. No HTTP.
file(GLOB_RECURSE REEBDEX_STORAGE_SOURCES CONFIGURE_DEPENDS storage/*.cpp)
add_library(reebdex_storage STATIC ${REEBDEX_STORAGE_SOURCES})
target_link_libraries(reebdex_storage PUBLIC reebdex_core SQLite::SQLite3 ZLIB::ZLIB
                      PRIVATE nlohmann_json::nlohmann_json)  # payloads (storage/model_payload)

# catalog/: the use cases (collections, models, searches, reindexing), one call each for the
# API and the command line. No HTTP.
file(GLOB_RECURSE REEBDEX_CATALOG_SOURCES CONFIGURE_DEPENDS catalog/*.cpp)
add_library(reebdex_catalog STATIC ${REEBDEX_CATALOG_SOURCES})
target_link_libraries(reebdex_catalog PUBLIC reebdex_core reebdex_storage)

# api/: routes, JSON codecs, auth, limits. Thin: parse, call the catalog, serialise.
file(GLOB_RECURSE REEBDEX_API_SOURCES CONFIGURE_DEPENDS api/*.cpp)
# The contract the daemon serves (GET /v1/openapi.yaml, .json), made from api/openapi.yaml.
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
set(REEBDEX_OPENAPI_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/openapi_document.cpp)
add_custom_command(OUTPUT ${REEBDEX_OPENAPI_SOURCE}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
                   COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/embed-openapi
                           ${CMAKE_CURRENT_SOURCE_DIR}/api/openapi.yaml ${REEBDEX_OPENAPI_SOURCE}
                   DEPENDS api/openapi.yaml scripts/embed-openapi
                   COMMENT "Embedding api/openapi.yaml")
add_library(reebdex_api STATIC ${REEBDEX_API_SOURCES} ${REEBDEX_OPENAPI_SOURCE})
target_link_libraries(reebdex_api PUBLIC reebdex_catalog reebdex_core reebdex_storage
                      nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
# cpp-httplib's and nlohmann::json's headers were most of each api/ file's compile time: parsed
# once per target instead (as the tests do).
target_precompile_headers(reebdex_api PRIVATE <httplib.h> <nlohmann/json.hpp> <string> <vector>)

# server/'s files that read and write the commands' files (labels files and their CSV, folders of
# meshes): a library of their own, so that their tests link them without the executable.
set(REEBDEX_COMMAND_FILES_SOURCES server/csv_text.cpp server/labels_csv.cpp server/mesh_files.cpp)
add_library(reebdex_command_files STATIC ${REEBDEX_COMMAND_FILES_SOURCES})
target_link_libraries(reebdex_command_files PUBLIC reebdex_core PRIVATE ${LIBCSV_LIBRARY})
target_include_directories(reebdex_command_files PRIVATE ${LIBCSV_INCLUDE_DIR})

# server/: the `reebdex` executable (CLI subcommands).
file(GLOB_RECURSE REEBDEX_SERVER_SOURCES CONFIGURE_DEPENDS server/*.cpp)
list(TRANSFORM REEBDEX_COMMAND_FILES_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM REEBDEX_SERVER_SOURCES ${REEBDEX_COMMAND_FILES_SOURCES})
add_executable(reebdex ${REEBDEX_SERVER_SOURCES})
target_link_libraries(reebdex PRIVATE reebdex_command_files reebdex_api reebdex_catalog
                      reebdex_storage CLI11::CLI11)
add_dependencies(reebdex reebdex-reader)  # it reads the asset formats through it
# The commands are argument parsing and printing around calls into the libraries (-O3): -O1 builds
# them in about two thirds of the time, and what they time (bench, eval) is library code.
target_compile_options(reebdex PRIVATE -O1)
# CLI11 is header-only and large (11 s for a command's file without this, most of it CLI11).
target_precompile_headers(reebdex PRIVATE <CLI/CLI.hpp> <httplib.h> <nlohmann/json.hpp> <string>
                          <vector>)
# Loading that 185 MB header costs a file about 5 s: the files that use none of them skip it.
set_source_files_properties(server/main.cpp server/progress_bar.cpp PROPERTIES
                            SKIP_PRECOMPILE_HEADERS ON)

if(REEBDEX_FUZZ)
  add_subdirectory(fuzz)
endif()

option(REEBDEX_BUILD_TESTS "Build the GoogleTest suite" ON)
if(REEBDEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
