cmake_minimum_required(VERSION 3.18)
project(spall VERSION 0.1.0 DESCRIPTION "Rolling-element bearing dynamics and vibration analysis" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPALL_WERROR "Treat warnings as errors (CI sets this)" OFF)
option(SPALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPALL_MPI "Build the MPI sweep driver (needs Open MPI)" OFF)
option(SPALL_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SPALL_BUILD_TESTS "Build the test suite" ON)

include(GNUInstallDirs)

# ---- dependencies: every one is required; a missing one stops configure with the apt package to install
find_package(PkgConfig REQUIRED)
set(SPALL_PC_DEPS "")
macro(spall_require_pc var module debpkg)
  pkg_check_modules(${var} IMPORTED_TARGET ${module})
  if(NOT ${var}_FOUND)
    message(FATAL_ERROR "spall needs ${module} (Debian package ${debpkg}). Run scripts/install-deps.sh, or: apt-get install ${debpkg}")
  endif()
  string(APPEND SPALL_PC_DEPS " ${module}")
endmacro()
spall_require_pc(FFTW3 fftw3 libfftw3-dev)
spall_require_pc(GSL gsl libgsl-dev)
spall_require_pc(MATIO matio libmatio-dev)
# long records are written as MAT 7.3 straight through HDF5 (src/io/writer.c); the serial
# library, the one matio links
spall_require_pc(HDF5 hdf5-serial libhdf5-dev)
spall_require_pc(ZLIB zlib zlib1g-dev)  # the .mat pre-check inflates compressed variables
spall_require_pc(SNDFILE sndfile libsndfile1-dev)
spall_require_pc(INIH inih libinih-dev)
spall_require_pc(CJSON libcjson libcjson-dev)
spall_require_pc(PLPLOT plplot "libplplot-dev plplot-driver-cairo")

find_package(OpenMP COMPONENTS C)
if(NOT OpenMP_C_FOUND)
  message(FATAL_ERROR "spall needs OpenMP for C (gcc provides it; with clang install libomp-dev)")
endif()

if(SPALL_MPI)
  find_package(MPI COMPONENTS C)
  if(NOT MPI_C_FOUND)
    message(FATAL_ERROR "SPALL_MPI=ON needs Open MPI: apt-get install libopenmpi-dev openmpi-bin")
  endif()
endif()

# ---- warnings and floating-point policy
set(SPALL_WARN -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wno-unused-parameter)
if(SPALL_WERROR)
  list(APPEND SPALL_WARN -Werror)
endif()
# Floating-point contraction is off so results are bit-for-bit the same whatever the
# compiler decides to fuse (see docs/architecture.md, "Reproducibility").
set(SPALL_FP -ffp-contract=off -fno-math-errno)
set(SPALL_SAN_FLAGS "")
if(SPALL_SANITIZE)
  set(SPALL_SAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
endif()
if(SPALL_FUZZ)
  # libFuzzer (clang only): the library is instrumented for coverage and ASan+UBSan; the
  # fuzz/fuzz_*.c targets add libFuzzer's main (see docs/parts/reliability.md).
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPALL_FUZZ=ON needs clang: CC=clang cmake -S . -B build-fuzz -DSPALL_FUZZ=ON")
  endif()
  set(SPALL_SAN_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
endif()

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/spall/version.h @ONLY)

# ---- the library: every .c under src/ except the CLI
file(GLOB_RECURSE SPALL_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
list(FILTER SPALL_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
list(FILTER SPALL_LIB_SOURCES EXCLUDE REGEX "/src/mpi/")
file(GLOB_RECURSE SPALL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.c)
# the report page's scripts and styles (vendored uPlot + src/report/viewer.*), as C arrays
set(SPALL_REPORT_ASSET_FILES ${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js
  ${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/uPlot.min.css ${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/LICENSE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/report/viewer.js
  ${CMAKE_CURRENT_SOURCE_DIR}/src/report/viewer.css)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.c
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.c
    -DNAMES=spall_asset_uplot_js,spall_asset_uplot_css,spall_asset_uplot_licence,spall_asset_viewer_js,spall_asset_viewer_css
    -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js,${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/uPlot.min.css,${CMAKE_CURRENT_SOURCE_DIR}/third_party/uplot/LICENSE,${CMAKE_CURRENT_SOURCE_DIR}/src/report/viewer.js,${CMAKE_CURRENT_SOURCE_DIR}/src/report/viewer.css
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${SPALL_REPORT_ASSET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the report page's scripts and styles")
list(APPEND SPALL_LIB_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.c)

set(SPALL_DEP_TARGETS PkgConfig::FFTW3 PkgConfig::GSL PkgConfig::MATIO PkgConfig::HDF5 PkgConfig::ZLIB PkgConfig::SNDFILE
    PkgConfig::INIH PkgConfig::CJSON PkgConfig::PLPLOT OpenMP::OpenMP_C m)

add_library(spall_obj OBJECT ${SPALL_LIB_SOURCES})
set_target_properties(spall_obj PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(spall_obj PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(spall_obj PRIVATE ${SPALL_WARN} ${SPALL_FP} ${SPALL_SAN_FLAGS})
target_compile_definitions(spall_obj PRIVATE SPALL_BUILDING_SHARED _XOPEN_SOURCE=700 _DEFAULT_SOURCE)
target_link_libraries(spall_obj PUBLIC ${SPALL_DEP_TARGETS})

add_library(spall_static STATIC $<TARGET_OBJECTS:spall_obj>)
add_library(spall_shared SHARED $<TARGET_OBJECTS:spall_obj>)
foreach(t spall_static spall_shared)
  set_target_properties(${t} PROPERTIES OUTPUT_NAME spall)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PUBLIC ${SPALL_DEP_TARGETS})
  target_link_options(${t} PUBLIC ${SPALL_SAN_FLAGS})
endforeach()
set_target_properties(spall_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# exported as spall::spall (the shared library), spall::spall_static and spall::cli
set_target_properties(spall_shared PROPERTIES EXPORT_NAME spall)
add_library(spall::spall ALIAS spall_shared)

# ---- the command-line tool
add_executable(spall ${SPALL_CLI_SOURCES})
target_include_directories(spall PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(spall PRIVATE ${SPALL_WARN} ${SPALL_FP} ${SPALL_SAN_FLAGS})
target_compile_definitions(spall PRIVATE _XOPEN_SOURCE=700 _DEFAULT_SOURCE)
target_link_libraries(spall PRIVATE spall_static)
set_target_properties(spall PROPERTIES EXPORT_NAME cli)
add_executable(spall::cli ALIAS spall)
# the same commands as a shared library, libspall-cli (include/spall/cli.h): what the Python
# package (python/) and the MEX interface (matlab/) call
set(SPALL_CLI_LIB_SOURCES ${SPALL_CLI_SOURCES})
list(FILTER SPALL_CLI_LIB_SOURCES EXCLUDE REGEX "/src/cli/tool\\.c$")
add_library(spall_cli SHARED ${SPALL_CLI_LIB_SOURCES})
set_target_properties(spall_cli PROPERTIES OUTPUT_NAME spall-cli EXPORT_NAME cli_library
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} C_VISIBILITY_PRESET hidden)
target_include_directories(spall_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(spall_cli PRIVATE ${SPALL_WARN} ${SPALL_FP} ${SPALL_SAN_FLAGS})
target_compile_definitions(spall_cli PRIVATE _XOPEN_SOURCE=700 _DEFAULT_SOURCE)
target_link_libraries(spall_cli PRIVATE spall_static)
# the man page and the bash completion, from the same option lists and help texts
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/spall.1 ${CMAKE_CURRENT_BINARY_DIR}/spall.bash-completion
  COMMAND sh -c "\"$1\" --man > spall.1 && \"$1\" --bash-completion > spall.bash-completion" sh $<TARGET_FILE:spall>
  DEPENDS spall WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} VERBATIM)
add_custom_target(spall_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/spall.1 ${CMAKE_CURRENT_BINARY_DIR}/spall.bash-completion)
# every reproduced result of validation/claims.toml, the slow set included (not in ctest;
# run before a release): `cmake --build build --target validate`
add_custom_target(validate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/validate.sh --all --spall $<TARGET_FILE:spall>
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS spall USES_TERMINAL)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spall.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spall.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME spall)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- the MPI sweep driver (src/mpi/, only with -DSPALL_MPI=ON)
if(SPALL_MPI)
  add_executable(spall-sweep-mpi ${CMAKE_CURRENT_SOURCE_DIR}/src/mpi/sweep_mpi.c)
  target_include_directories(spall-sweep-mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(spall-sweep-mpi PRIVATE ${SPALL_WARN} ${SPALL_FP} ${SPALL_SAN_FLAGS})
  target_compile_definitions(spall-sweep-mpi PRIVATE _XOPEN_SOURCE=700 _DEFAULT_SOURCE)
  target_link_libraries(spall-sweep-mpi PRIVATE spall_static MPI::MPI_C)
  install(TARGETS spall-sweep-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---- the benchmark suite (bench/CMakeLists.txt; run with --target bench, not in ctest)
add_subdirectory(bench)

# ---- install: library, headers, pkg-config file, CMake package config
install(TARGETS spall spall_static spall_shared spall_cli EXPORT spallTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/spall DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/spall/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spall)
# the .pc file is relocatable: prefix is found from the file's own location
file(RELATIVE_PATH SPALL_PC_REL "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
# a sanitized library needs the sanitizer runtime in whatever links it
set(SPALL_PC_SAN_LIBS "")
if(SPALL_SANITIZE)
  set(SPALL_PC_SAN_LIBS " -fsanitize=address,undefined")
endif()
configure_file(cmake/spall.pc.in ${CMAKE_CURRENT_BINARY_DIR}/spall.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spall.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
include(CMakePackageConfigHelpers)
install(EXPORT spallTargets NAMESPACE spall:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spall)
configure_package_config_file(cmake/spallConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/spallConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spall)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/spallConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spallConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/spallConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spall)

# ---- tests: every tests/test_*.c is one executable and one CTest test
if(SPALL_BUILD_TESTS)
  enable_testing()
  # Per-test time-outs (s) that fit each test, so that a hung test fails in minutes, not
  # after 10: unloaded, every test but those listed runs in under 3 s, the listed ones in
  # under 30 s; the limits leave room for a shared, loaded 2-core machine (measured: up to
  # 10x slower) and the sanitizer build (SPALL_SANITIZE, x4).
  set(SPALL_TEST_TIMEOUT 120)
  set(SPALL_TEST_TIMEOUT_SLOW 360)
  set(SPALL_SLOW_TESTS test_diagnosis_evidence cli_validate_fast cli_healthy_examples cli_report_browser test_crb_envelope test_crb test_railway_sim test_railway_flat test_housing_impulses
      test_housing_diagnosis test_ballbearing test_ballbearing_defect test_diagnosis_cwru test_report_chromium
      cli_bad_inputs cli_plot_report cli_signals cli_examples cli_guard cli_analyze_cwru cli_housing_simulate
      cli_sweep_mpi cli_sweep_resume_kill cli_install_consumer cli_analysis_chain cli_size_match)
  set(SPALL_TEST_TIMEOUT_SCALE 1)
  if(SPALL_SANITIZE)
    set(SPALL_TEST_TIMEOUT_SCALE 4)
  endif()
  # every test: exit 77 = skipped (tests/check.h CHECK_SKIP_EXIT, the shell tests' skips)
  function(spall_test_properties name)
    set(t ${SPALL_TEST_TIMEOUT})
    if(name IN_LIST SPALL_SLOW_TESTS)
      set(t ${SPALL_TEST_TIMEOUT_SLOW})
    endif()
    math(EXPR t "${t} * ${SPALL_TEST_TIMEOUT_SCALE}")
    set_tests_properties(${name} PROPERTIES TIMEOUT ${t} SKIP_RETURN_CODE 77)
  endfunction()
  file(GLOB SPALL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.c)
  foreach(src ${SPALL_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_options(${name} PRIVATE ${SPALL_WARN} ${SPALL_FP} ${SPALL_SAN_FLAGS})
    target_compile_definitions(${name} PRIVATE _XOPEN_SOURCE=700 _DEFAULT_SOURCE
      SPALL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      SPALL_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
      SPALL_EXE="$<TARGET_FILE:spall>")
    target_link_libraries(${name} PRIVATE spall_static)
    add_dependencies(${name} spall)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    spall_test_properties(${name})
    # a part that may be skipped as a whole (measured data, a browser) is its own ctest entry,
    # so that the summary says "Skipped" for it and not "Passed" for the test that holds it:
    # a line "/* ctest part: NAME */" in the source adds ${name}_NAME, run as "${name} --part
    # NAME"; the plain run leaves such parts out (tests/check.h, check_part)
    file(STRINGS ${src} parts REGEX "^/\\* ctest part: [a-z0-9_]+ \\*/$")
    foreach(line ${parts})
      string(REGEX REPLACE "^/\\* ctest part: ([a-z0-9_]+) \\*/$" "\\1" part "${line}")
      add_test(NAME ${name}_${part} COMMAND ${name} --part ${part}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      spall_test_properties(${name}_${part})
    endforeach()
  endforeach()
  # shell-level tests of the CLI: tests/cli/*.sh, run with the built spall on PATH
  file(GLOB SPALL_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli/*.sh)
  foreach(sh ${SPALL_CLI_TESTS})
    get_filename_component(name ${sh} NAME_WE)
    add_test(NAME cli_${name} COMMAND bash ${sh} $<TARGET_FILE:spall> ${CMAKE_CURRENT_SOURCE_DIR}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    spall_test_properties(cli_${name})
  endforeach()
  if(TEST cli_report_browser)
    set_tests_properties(cli_report_browser PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  # needs python3-jsonschema (scripts/install-deps.sh); 77 = SKIP when it is missing
  set_tests_properties(cli_json_schema PROPERTIES SKIP_RETURN_CODE 77)
  # the Python package (python/) against the CLI; not in sanitizer builds (an instrumented
  # libspall-cli cannot be loaded into an uninstrumented python3)
  if(NOT SPALL_SAN_FLAGS)
    add_test(NAME python_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/python/run_pytest.sh
      $<TARGET_FILE:spall> $<TARGET_FILE:spall_cli> ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python_package PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
    # the MEX interface (matlab/), built with Octave's mkoctfile --mex and run in Octave
    add_test(NAME octave_mex COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/octave/run_octave.sh
      $<TARGET_FILE:spall> ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(octave_mex PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()

# ---- libFuzzer targets: every fuzz/fuzz_*.c (SPALL_FUZZ=ON, clang); seed corpora in fuzz/corpus/<target>/
if(SPALL_FUZZ)
  file(GLOB SPALL_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.c)
  foreach(src ${SPALL_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${SPALL_WARN} ${SPALL_FP} -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE spall_static)
  endforeach()
endif()
