# cmocka tests: each includes only seat.h (plus the test helpers) and links the
# shared library, so they exercise exactly what a host sees.
find_library(CMOCKA_LIBRARY cmocka REQUIRED)
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)

add_library(seat_test_support STATIC support/test_bodies.c support/mesh_checks.c)
target_include_directories(seat_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMOCKA_INCLUDE_DIR})
target_link_libraries(seat_test_support PUBLIC seat m Threads::Threads)
target_compile_options(seat_test_support PRIVATE -Wall -Wextra -Werror)

file(STRINGS tests.txt SEAT_TESTS REGEX "^test_")
foreach(name IN LISTS SEAT_TESTS)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE seat_test_support ${CMOCKA_LIBRARY})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -Wno-unused-parameter)
  seat_c_program(${name})
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# The exported symbols of the shared library are exactly docs/symbols.txt.
add_test(NAME symbols
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/check_symbols.sh $<TARGET_FILE:seat>
          ${PROJECT_SOURCE_DIR}/docs/symbols.txt)
set_tests_properties(symbols PROPERTIES LABELS script)

# No glog or gflags among the shared library's dynamic dependencies.
add_test(NAME dependencies
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/check_dependencies.sh $<TARGET_FILE:seat>)
set_tests_properties(dependencies PROPERTIES LABELS script)

# The folders depend on each other one way only (docs/architecture.md,
# "Layers"), and no function in src/ runs over 80 lines unless a data table.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
                             ${PROJECT_SOURCE_DIR})
add_test(NAME function_length
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(layers function_length PROPERTIES LABELS script)

# The wrappers' one source of truth reads the whole header, and its functions
# are the library's exports (bindings/abi_manifest.py); the README's wrapper
# examples are the files their tests run (docs/bindings.md).
add_test(NAME abi_manifest
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bindings/abi_manifest.py
          --library $<TARGET_FILE:seat>)
add_test(NAME readme_examples
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_readme_examples.py
          ${PROJECT_SOURCE_DIR}/README.md bindings/csharp/Example/Readme.cs
          bindings/python/examples/readme.py bindings/rust/seat/examples/readme.rs)
set_tests_properties(abi_manifest readme_examples PROPERTIES LABELS script)

# seat.h must compile cleanly in C++ hosts with strict warnings too.
add_library(seat_header_cxx OBJECT support/header_cxx.cpp)
target_include_directories(seat_header_cxx PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(seat_header_cxx PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
