# Internal tests: they link the core's objects directly (derivatives, the
# parameterisation and the solver's figures are not part of the C ABI), unlike
# tests/, which sees only seat.h.
add_library(seat_internal_support STATIC pose_seats.cpp)
target_include_directories(seat_internal_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seat_internal_support PUBLIC seat_objects Ceres::ceres Threads::Threads)
target_compile_options(seat_internal_support PRIVATE -Wall -Wextra -Werror)

add_executable(explore_optimize explore_optimize.cpp)
target_link_libraries(explore_optimize PRIVATE seat_internal_support)
add_executable(profile_optimize profile_optimize.cpp)
target_link_libraries(profile_optimize PRIVATE seat_internal_support)
add_executable(inspect_scratch inspect_scratch.cpp)
target_link_libraries(inspect_scratch PRIVATE seat_internal_support)
