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

# test_optimize: the mesh optimisation; test_thicken: the printable solid's
# geometry, its checks compared with the seat's own triangle test pair by pair;
# test_triangulated_validity: the exact predicates and the quad test;
# test_subdivide: the weighted fitting's stencils, fit and guard;
# test_elastic_bed: the bed's friction on a tilted plane; test_penetration: a
# body under a seat's floor polygon, behind its faces.
foreach(name test_optimize test_thicken test_triangulated_validity test_subdivide
             test_elastic_bed test_penetration)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE seat_internal_support ${CMOCKA_LIBRARY})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS internal)
endforeach()

# Where a small motion of the body grows, stage by stage (docs/stability.md):
# a development tool, not a test.
add_executable(stage_stability stage_stability.cpp)
target_link_libraries(stage_stability PRIVATE seat_internal_support)
target_compile_options(stage_stability PRIVATE -Wall -Wextra -Werror)
