# Each harness is built twice: as a libFuzzer binary when SEAT_FUZZ is on
# (clang), and always as a regression driver that replays fuzz/corpus/<name>/
# under ctest without libFuzzer.
# The command-line tool's readers (apps/seat) have C++ harnesses, built with
# the reader's own sources; they need nlohmann-json, as the tool does.
file(STRINGS harnesses.txt SEAT_FUZZERS REGEX "^fuzz_")
find_package(nlohmann_json 3 QUIET)
set(fuzz_fixture_SOURCES ../apps/seat/fixture_reader.cpp ../apps/seat/bounded_lines.cpp)
set(fuzz_bvh_SOURCES ../apps/seat/bvh.cpp ../apps/seat/bvh_role_maps.cpp
                     ../apps/seat/bounded_lines.cpp)
foreach(name IN LISTS SEAT_FUZZERS)
  set(_harness ${name}.c)
  set(_deps "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    if(NOT nlohmann_json_FOUND)
      continue()
    endif()
    set(_harness ${name}.cpp ${${name}_SOURCES})
    set(_deps nlohmann_json::nlohmann_json)
  endif()
  add_executable(${name}_replay ${_harness} regression_driver.c)
  target_link_libraries(${name}_replay PRIVATE seat_static Ceres::ceres ${_deps})
  target_compile_options(${name}_replay PRIVATE -Wall -Wextra -Werror)
  seat_c_program(${name}_replay)
  add_test(NAME ${name}_corpus
           COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(SEAT_FUZZ)
    add_executable(${name} ${_harness})
    target_link_libraries(${name} PRIVATE seat_static Ceres::ceres ${_deps})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    seat_c_program(${name})
  endif()
endforeach()
