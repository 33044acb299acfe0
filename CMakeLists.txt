# Primary build of libseat. meson.build is the alternate build; both read the
# source list from src/sources.txt and the version from include/seat.h.
cmake_minimum_required(VERSION 3.16)

file(STRINGS include/seat.h _seat_version_lines
     REGEX "^#define SEAT_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_line IN LISTS _seat_version_lines)
  string(REGEX MATCH "SEAT_VERSION_([A-Z]+) ([0-9]+)" _ "${_line}")
  set(SEAT_VERSION_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
set(SEAT_VERSION "${SEAT_VERSION_MAJOR}.${SEAT_VERSION_MINOR}.${SEAT_VERSION_PATCH}")

project(seat VERSION ${SEAT_VERSION} LANGUAGES C CXX)

option(SEAT_BUILD_TESTS "Build the cmocka tests and fuzz regression drivers" ON)
option(SEAT_BUILD_EXAMPLES "Build examples/" ON)
option(SEAT_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(SEAT_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
# Debian's Ceres names glog and gflags among its link libraries; libseat
# links neither and defines the logging calls itself, silently
# (src/core/silent_glog.cpp, docs/dependencies.md).
get_target_property(_seat_ceres_links Ceres::ceres INTERFACE_LINK_LIBRARIES)
list(REMOVE_ITEM _seat_ceres_links glog::glog gflags)
set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${_seat_ceres_links}")
# OpenSubdiv (Debian's libosd-dev): headers and the shared libosdCPU only.
# Its CMake config names static libraries the package does not ship, so it
# is found by hand; a private dependency (docs/subdivide.md, "Linking").
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/patchTableFactory.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
# nanoflann (libnanoflann-dev): header only.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

set(_seat_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer)
if(SEAT_SANITIZE)
  add_compile_options(${_seat_sanitize_flags})
  add_link_options(-fsanitize=address,undefined)
endif()
if(SEAT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# C programs that link the sanitized C++ library need the C++ half of the
# UBSan runtime, which clang's driver adds only when it links as C++.
function(seat_c_program target)
  if(SEAT_SANITIZE OR SEAT_FUZZ)
    set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
  endif()
endfunction()

file(STRINGS src/sources.txt SEAT_SOURCES)
# Re-configure when a list or the version changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  src/sources.txt include/seat.h tests/tests.txt fuzz/harnesses.txt pkgconfig/private-libs.txt)

# One set of objects, position-independent and hidden, for both libraries.
add_library(seat_objects OBJECT ${SEAT_SOURCES})
set_target_properties(seat_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(seat_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_include_directories(seat_objects SYSTEM PRIVATE ${OPENSUBDIV_INCLUDE_DIR}
                           ${NANOFLANN_INCLUDE_DIR})
target_compile_definitions(seat_objects PRIVATE SEAT_BUILDING_SHARED)
target_compile_options(seat_objects PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(seat_objects PRIVATE Ceres::ceres)

add_library(seat SHARED $<TARGET_OBJECTS:seat_objects>)
set_target_properties(seat PROPERTIES
  VERSION ${SEAT_VERSION} SOVERSION ${SEAT_VERSION_MAJOR}
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/c/seat.map)
target_include_directories(seat PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seat PRIVATE Ceres::ceres Threads::Threads ${OPENSUBDIV_CPU_LIBRARY})
target_link_options(seat PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/bindings/c/seat.map
  -Wl,--exclude-libs,ALL)
if(NOT SEAT_SANITIZE AND NOT SEAT_FUZZ)
  # Sanitizer runtimes resolve from the executable, so only plain builds can
  # insist that the library itself has no undefined symbols.
  target_link_options(seat PRIVATE -Wl,--no-undefined)
endif()

add_library(seat_static STATIC $<TARGET_OBJECTS:seat_objects>)
set_target_properties(seat_static PROPERTIES OUTPUT_NAME seat)
target_include_directories(seat_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_definitions(seat_static INTERFACE SEAT_STATIC)
target_link_libraries(seat_static PRIVATE Ceres::ceres Threads::Threads ${OPENSUBDIV_CPU_LIBRARY})

# ---- install: header, both libraries, seat.pc, CMake package files
set(SEAT_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(SEAT_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(SEAT_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
file(STRINGS pkgconfig/private-libs.txt SEAT_PRIVATE_LIBS LIMIT_COUNT 1 REGEX "^-")
configure_file(pkgconfig/seat.pc.in seat.pc @ONLY)
configure_file(cmake/seatConfig.cmake.in seatConfig.cmake @ONLY)
configure_file(cmake/seatConfigVersion.cmake.in seatConfigVersion.cmake @ONLY)

install(FILES include/seat.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS seat seat_static
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_BINARY_DIR}/seat.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES ${PROJECT_BINARY_DIR}/seatConfig.cmake
              ${PROJECT_BINARY_DIR}/seatConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seat)

if(SEAT_BUILD_EXAMPLES)
  add_subdirectory(examples/c)
endif()
if(SEAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/internal)
  add_subdirectory(fuzz)
endif()

# ---- apps/seat: the command-line tool (may use file-format libraries; the
# core never does). Built when its dependencies are installed.
option(SEAT_BUILD_APPS "Build apps/seat (needs CLI11 and nlohmann-json)" ON)
if(SEAT_BUILD_APPS)
  find_package(nlohmann_json 3 QUIET)
  find_package(CLI11 QUIET)
  if(nlohmann_json_FOUND AND CLI11_FOUND)
    add_subdirectory(apps/seat)
  else()
    message(STATUS "apps/seat skipped: install nlohmann-json3-dev and libcli11-dev")
  endif()
endif()
