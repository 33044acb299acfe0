find_package(ZLIB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)  # --model: rigged glTF/FBX/DAE bodies (the apps only, never libseat)
find_package(TinyGLTF REQUIRED)  # --glb (Debian's libtinygltf-dev: a shared library)
add_executable(seat_cli main.cpp cmd_body.cpp cmd_poses.cpp cmd_bench.cpp fixture_reader.cpp body_io.cpp
               render_png.cpp cmd_pose_check.cpp bvh.cpp bvh_role_maps.cpp retarget.cpp
               body_source.cpp pressure_map.cpp cmd_pressure.cpp assimp_reader.cpp gltf_writer.cpp
               four_views.cpp bench_info.cpp seat_run.cpp seat_files.cpp cmd_generate.cpp
               cmd_bench_generate.cpp body_set.cpp progress_bar.cpp bench_optimize_report.cpp
               cmd_bench_optimize.cpp atomic_file.cpp colour_scale.cpp glb_writer.cpp
               seat_surface.cpp seat_glb.cpp seat_stl.cpp subdivided_body.cpp cmd_bench_cancel.cpp
               bounded_lines.cpp option_checks.cpp stability.cpp cmd_bench_stability.cpp
               cmd_bench_generic.cpp)
set_target_properties(seat_cli PROPERTIES OUTPUT_NAME seat)
target_link_libraries(seat_cli PRIVATE seat nlohmann_json::nlohmann_json CLI11::CLI11 ZLIB::ZLIB
                      Eigen3::Eigen assimp::assimp TinyGLTF::TinyGLTF)
target_compile_options(seat_cli PRIVATE -Wall -Wextra -Werror)
# the bench commands print it beside their timings
target_compile_definitions(seat_cli PRIVATE SEAT_APP_BUILD_TYPE="$<CONFIG>")
install(TARGETS seat_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SEAT_BUILD_TESTS)
  add_test(NAME cli COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:seat_cli>)
  set_tests_properties(cli PROPERTIES LABELS script)
  # npm and Chromium (docs/viewer.md): skipped (77) where they are missing;
  # .ci/run installs them and runs these with SEAT_REQUIRE_NPM=1 (ctest -L npm).
  foreach(name files viewer)
    add_test(NAME ${name} COMMAND sh ${PROJECT_SOURCE_DIR}/tests/npm_test.sh ${name} $<TARGET_FILE:seat_cli>)
    set_tests_properties(${name} PROPERTIES LABELS npm SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
