# Alternate build of libseat (CMakeLists.txt is the primary one). Both read the
# source list from src/sources.txt, the tests from tests/tests.txt, the fuzz
# harnesses from fuzz/harnesses.txt and the version from include/seat.h.
project('seat', 'c', 'cpp',
  meson_version: '>= 0.60',
  default_options: ['cpp_std=c++17', 'c_std=c11', 'buildtype=release',
                    'b_ndebug=if-release'])

fs = import('fs')
cc = meson.get_compiler('c')

# ---- version, parsed from the header (the one place it is written)
version_parts = {}
foreach line : fs.read('include/seat.h').split('\n')
  foreach part : ['MAJOR', 'MINOR', 'PATCH']
    prefix = '#define SEAT_VERSION_' + part + ' '
    if line.startswith(prefix)
      version_parts += {part: line.split(prefix)[1].strip()}
    endif
  endforeach
endforeach
seat_major = version_parts['MAJOR']
seat_version = '.'.join([seat_major, version_parts['MINOR'], version_parts['PATCH']])

# Lines of a list file, without comments and blanks.
list_lines = {}
foreach list : ['src/sources.txt', 'tests/tests.txt', 'fuzz/harnesses.txt',
                'pkgconfig/private-libs.txt']
  kept = []
  foreach line : fs.read(list).split('\n')
    line = line.strip()
    if line != '' and not line.startswith('#')
      kept += line
    endif
  endforeach
  list_lines += {list: kept}
endforeach

# ---- dependencies: Debian's static Ceres (the library its CMake package
# names) and the SuiteSparse and BLAS libraries it was built with. Not glog or
# gflags, which that package would add: libseat defines the logging calls
# Ceres makes (src/core/silent_glog.cpp, docs/dependencies.md).
ceres_deps = [cc.find_library('ceres', static: true), dependency('eigen3'),
              dependency('threads')]
foreach lib : ['spqr', 'cholmod', 'cxsparse', 'amd', 'camd',
               'colamd', 'ccolamd', 'suitesparseconfig', 'lapack', 'f77blas',
               'atlas', 'blas']
  ceres_deps += cc.find_library(lib)
endforeach

# OpenSubdiv (libosd-dev ships the shared libosdCPU and headers, no usable
# CMake package) and nanoflann (header only): private dependencies.
cpp = meson.get_compiler('cpp')
osd_dep = cpp.find_library('osdCPU', has_headers: ['opensubdiv/far/patchTableFactory.h'])
if not cpp.has_header('nanoflann.hpp')
  error('nanoflann.hpp not found: install libnanoflann-dev')
endif
ceres_deps += osd_dep

inc = include_directories('include')
core_inc = include_directories('src', '.')
seat_map = files('bindings/c/seat.map')
sanitized = get_option('b_sanitize') != 'none' or get_option('fuzzing')
link_args = ['-Wl,--version-script=' + (meson.current_source_dir() / 'bindings/c/seat.map'),
             '-Wl,--exclude-libs,ALL']
if not sanitized
  link_args += '-Wl,--no-undefined'
endif
fuzz_args = get_option('fuzzing') ? ['-fsanitize=fuzzer-no-link'] : []

seat_shared = shared_library('seat', list_lines['src/sources.txt'],
  version: seat_version, soversion: seat_major,
  include_directories: [inc, core_inc],
  cpp_args: ['-DSEAT_BUILDING_SHARED'] + fuzz_args,
  override_options: ['warning_level=3', 'werror=true'],
  gnu_symbol_visibility: 'inlineshidden',
  dependencies: ceres_deps,
  link_args: link_args, link_depends: seat_map,
  install: true)
seat_static = static_library('seat',
  objects: seat_shared.extract_all_objects(recursive: true),
  dependencies: ceres_deps,
  install: true)
seat_dep = declare_dependency(link_with: seat_shared, include_directories: inc)
seat_static_dep = declare_dependency(link_with: seat_static, include_directories: inc,
                                     dependencies: ceres_deps)

# ---- install: header, seat.pc and CMake package files (same as CMake's)
install_headers('include/seat.h')
conf = configuration_data()
conf.set('SEAT_PREFIX', get_option('prefix'))
conf.set('SEAT_LIBDIR', get_option('libdir'))
conf.set('SEAT_INCLUDEDIR', get_option('includedir'))
conf.set('SEAT_VERSION', seat_version)
conf.set('SEAT_VERSION_MAJOR', seat_major)
conf.set('SEAT_PRIVATE_LIBS', list_lines['pkgconfig/private-libs.txt'][0])
configure_file(input: 'pkgconfig/seat.pc.in', output: 'seat.pc', configuration: conf,
               install_dir: get_option('libdir') / 'pkgconfig')
foreach f : ['seatConfig.cmake', 'seatConfigVersion.cmake']
  configure_file(input: 'cmake' / f + '.in', output: f, configuration: conf,
                 install_dir: get_option('libdir') / 'cmake' / 'seat')
endforeach

# ---- examples
executable('seat_minimal', 'examples/c/minimal.c', dependencies: seat_dep,
  override_options: ['c_std=c99', 'warning_level=3', 'werror=true'],
  c_args: ['-pedantic-errors'])

# ---- tests (cmocka, through seat.h only)
cmocka = dependency('cmocka')
m_dep = cc.find_library('m')
test_support = static_library('seat_test_support', 'tests/support/test_bodies.c',
  'tests/support/mesh_checks.c',
  include_directories: inc, dependencies: [m_dep])
foreach name : list_lines['tests/tests.txt']
  exe = executable(name, 'tests' / name + '.c',
    include_directories: [inc, include_directories('tests')],
    link_with: test_support, dependencies: [seat_dep, cmocka, m_dep, dependency('threads')],
    c_args: ['-Wno-unused-parameter'],
    override_options: ['warning_level=2', 'werror=true'])
  # 120 s: the slowest unit test takes 17 s natively (test_generate, every
  # shape); under .ci/run's Valgrind step (timeout multiplier 10, two tests
  # at a time) that leaves 1200 s: on a loaded 2-core machine the quick
  # test_generate passed 600 s there.
  test(name, exe, suite: 'unit', timeout: 120)
endforeach
static_library('seat_header_cxx', 'tests/support/header_cxx.cpp', include_directories: inc,
  cpp_args: ['-Wshadow', '-Wconversion'], override_options: ['warning_level=3', 'werror=true'])
test('symbols', find_program('sh'),
  args: [files('tests/check_symbols.sh'), seat_shared, files('docs/symbols.txt')],
  suite: 'scripts')
test('dependencies', find_program('sh'),
  args: [files('tests/check_dependencies.sh'), seat_shared], suite: 'scripts')
python3 = find_program('python3')
test('layers', python3, args: [files('scripts/check_layers.py'), meson.current_source_dir()],
  suite: 'scripts')
test('function_length', python3,
  args: [files('scripts/check_function_length.py'), meson.current_source_dir()], suite: 'scripts')
test('abi_manifest', python3, args: [files('bindings/abi_manifest.py'), '--library', seat_shared],
  suite: 'scripts')
test('readme_examples', python3, args: [files('scripts/check_readme_examples.py'),
  meson.current_source_dir() / 'README.md', 'bindings/csharp/Example/Readme.cs',
  'bindings/python/examples/readme.py', 'bindings/rust/seat/examples/readme.rs'], suite: 'scripts')

# The internal tests link the core's objects (tests/internal/CMakeLists.txt).
test_optimize = executable('test_optimize', 'tests/internal/test_optimize.cpp',
  'tests/internal/pose_seats.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc, include_directories('tests/internal')],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_optimize', test_optimize, suite: 'internal', timeout: 120)
test_triangulated_validity = executable('test_triangulated_validity',
  'tests/internal/test_triangulated_validity.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_triangulated_validity', test_triangulated_validity, suite: 'internal')
test_elastic_bed = executable('test_elastic_bed',
  'tests/internal/test_elastic_bed.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_elastic_bed', test_elastic_bed, suite: 'internal')
test_penetration = executable('test_penetration',
  'tests/internal/test_penetration.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_penetration', test_penetration, suite: 'internal')
test_thicken = executable('test_thicken', 'tests/internal/test_thicken.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc, include_directories('tests/internal')],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_thicken', test_thicken, suite: 'internal', timeout: 120)
test_subdivide = executable('test_subdivide', 'tests/internal/test_subdivide.cpp',
  objects: seat_shared.extract_all_objects(recursive: true),
  include_directories: [inc, core_inc, include_directories('tests/internal')],
  dependencies: ceres_deps + [cmocka],
  override_options: ['warning_level=2', 'werror=true'])
test('test_subdivide', test_subdivide, suite: 'internal', timeout: 120)

# ---- fuzz harnesses: corpus replay always, libFuzzer binaries on request.
# The command-line tool's readers have C++ harnesses built with their sources.
fuzz_app_sources = {
  'fuzz_fixture': ['apps/seat/fixture_reader.cpp', 'apps/seat/bounded_lines.cpp'],
  'fuzz_bvh': ['apps/seat/bvh.cpp', 'apps/seat/bvh_role_maps.cpp', 'apps/seat/bounded_lines.cpp'],
}
fuzz_json_dep = dependency('nlohmann_json', required: false)
foreach name : list_lines['fuzz/harnesses.txt']
  harness = ['fuzz' / name + '.c']
  harness_deps = [seat_static_dep, m_dep]
  if name in fuzz_app_sources
    if not fuzz_json_dep.found()
      continue
    endif
    harness = ['fuzz' / name + '.cpp'] + fuzz_app_sources[name]
    harness_deps += [fuzz_json_dep, dependency('eigen3')]
  endif
  replay = executable(name + '_replay', harness + ['fuzz/regression_driver.c'],
    dependencies: harness_deps, override_options: ['werror=true'])
  test(name + '_corpus', replay, args: [meson.current_source_dir() / 'fuzz/corpus' / name],
       suite: 'fuzz')
  if get_option('fuzzing')
    executable(name, harness, dependencies: harness_deps,
      c_args: ['-fsanitize=fuzzer'], cpp_args: ['-fsanitize=fuzzer'],
      link_args: ['-fsanitize=fuzzer'])
  endif
endforeach

# ---- apps/seat: the command-line tool, when its dependencies are installed
json_dep = dependency('nlohmann_json', required: false)
cli11_dep = dependency('CLI11', required: false)
zlib_dep = dependency('zlib', required: false)
assimp_dep = dependency('assimp', required: false)
tinygltf_dep = dependency('tinygltf', required: false)
if json_dep.found() and cli11_dep.found() and zlib_dep.found() and assimp_dep.found() and tinygltf_dep.found()
  seat_cli = executable('seat', 'apps/seat/main.cpp', 'apps/seat/cmd_body.cpp', 'apps/seat/cmd_poses.cpp', 'apps/seat/cmd_bench.cpp',
    'apps/seat/fixture_reader.cpp', 'apps/seat/body_io.cpp', 'apps/seat/render_png.cpp', 'apps/seat/cmd_pose_check.cpp',
    'apps/seat/bvh.cpp', 'apps/seat/bvh_role_maps.cpp', 'apps/seat/retarget.cpp', 'apps/seat/body_source.cpp', 'apps/seat/pressure_map.cpp', 'apps/seat/cmd_pressure.cpp',
    'apps/seat/assimp_reader.cpp', 'apps/seat/gltf_writer.cpp', 'apps/seat/four_views.cpp', 'apps/seat/bench_info.cpp',
    'apps/seat/seat_run.cpp', 'apps/seat/seat_files.cpp', 'apps/seat/cmd_generate.cpp', 'apps/seat/cmd_bench_generate.cpp',
    'apps/seat/body_set.cpp', 'apps/seat/progress_bar.cpp', 'apps/seat/bench_optimize_report.cpp', 'apps/seat/cmd_bench_optimize.cpp',
    'apps/seat/atomic_file.cpp', 'apps/seat/colour_scale.cpp', 'apps/seat/glb_writer.cpp', 'apps/seat/seat_surface.cpp',
    'apps/seat/seat_glb.cpp', 'apps/seat/seat_stl.cpp',
    'apps/seat/subdivided_body.cpp', 'apps/seat/cmd_bench_cancel.cpp',
    'apps/seat/bounded_lines.cpp', 'apps/seat/option_checks.cpp',
    'apps/seat/stability.cpp', 'apps/seat/cmd_bench_stability.cpp', 'apps/seat/cmd_bench_generic.cpp',
    dependencies: [seat_dep, json_dep, cli11_dep, zlib_dep, assimp_dep, tinygltf_dep, dependency('eigen3')],
    override_options: ['warning_level=2', 'werror=true'], install: true)
  test('cli', find_program('sh'), args: [files('tests/cli_test.sh'), seat_cli], suite: 'scripts')
  # npm and Chromium (docs/viewer.md): skipped (77) where they are missing.
  foreach name : ['files', 'viewer']
    test(name, find_program('sh'), args: [files('tests/npm_test.sh'), name, seat_cli],
         suite: 'npm', timeout: 300)
  endforeach
endif
