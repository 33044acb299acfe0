# Internal tests: they link the core's objects directly (derivatives, the
# parameterisation and the solver's figures are not part of the C ABI), unlike
# tests/, which sees only seat.h.
add_library(seat_internal_support STATIC pose_seats.cpp)
target_include_directories(seat_internal_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seat_internal_support PUBLIC seat_objects Ceres::ceres Threads::Threads
                      ${OPENSUBDIV_CPU_LIBRARY})
target_include_directories(seat_internal_support SYSTEM PUBLIC ${OPENSUBDIV_INCLUDE_DIR})
target_compile_options(seat_internal_support PRIVATE -Wall -Wextra -Werror)

add_executable(test_optimize test_optimize.cpp)
target_include_directories(test_optimize PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_optimize PRIVATE seat_internal_support ${CMOCKA_LIBRARY})
target_compile_options(test_optimize PRIVATE -Wall -Wextra -Werror)
add_test(NAME test_optimize COMMAND test_optimize)
set_tests_properties(test_optimize PROPERTIES LABELS internal)

add_executable(test_subdivide test_subdivide.cpp)
target_include_directories(test_subdivide PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_subdivide PRIVATE seat_internal_support ${CMOCKA_LIBRARY})
target_compile_options(test_subdivide PRIVATE -Wall -Wextra -Werror)
add_test(NAME test_subdivide COMMAND test_subdivide)
set_tests_properties(test_subdivide PROPERTIES LABELS internal)
