project('blockplan', 'cpp',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=1.0.0',
  default_options : [
    'cpp_std=c++17',
    'buildtype=debugoptimized',
    'warning_level=2',
    'b_ndebug=if-release',
    # Unity builds (sources concatenated, 8 to a translation unit): every source repeats Eigen's,
    # OctoMap's, CLI11's and nlohmann's headers, and CLI11 2.1 compiles its validators in each one.
    # A clean build takes half the time. -Dunity=off builds file by file.
    'unity=on',
    'unity_size=8',
  ])

cpp = meson.get_compiler('cpp')
# OctoMap's headers print progress on stderr unless told not to (they key it on NDEBUG, which
# debugoptimized builds leave undefined so that our asserts stay on).
add_project_arguments('-DOCTOMAP_NODEBUGOUT', language : 'cpp')
# Line tables only (-g1): backtraces, perf and sanitizer reports keep file:line, and the build takes a
# third less time than with full debug information (-Ddebug_info=full, for gdb's variables).
if get_option('debug') and get_option('debug_info') == 'lines'
  add_project_arguments(cpp.get_id() == 'clang' ? '-gline-tables-only' : '-g1', language : 'cpp')
endif
# gold (GCC) or lld (clang) where they are installed: every test and app links the whole engine,
# which took BFD ld 2.7 s a binary and gold 0.8 s.
foreach ld : cpp.get_id() == 'clang' ? ['lld', 'gold'] : ['gold']
  if cpp.has_link_argument('-fuse-ld=' + ld)
    add_project_link_arguments('-fuse-ld=' + ld, language : 'cpp')
    break
  endif
endforeach

# Libraries fixed by the user, plus the well-kept ones that do a job better than our own code would
# (README, "Dependencies").
octomap_dep = dependency('octomap')
eigen_dep = dependency('eigen3')
openmp_dep = dependency('openmp')
json_dep = dependency('nlohmann_json')
cli11_dep = dependency('CLI11')
# PCL's pkg-config files lack VTK's include paths, so only the CMake route compiles vtk_lib_io.h
# (shared/PLATFORM.md). Only engine sources that read meshes see PCL.
pcl_dep = dependency('PCL', method : 'cmake', modules : ['pcl_common', 'pcl_io'])
# Pictures (engine/render/render.cpp alone): PCL's visualizer, offscreen through VTK.
pcl_visualization_dep = dependency('PCL', method : 'cmake', modules : ['pcl_common', 'pcl_io', 'pcl_visualization'])
doctest_dep = dependency('doctest', method : 'cmake')
# Header-only; triangulates polygons with holes for the generated parts (engine/mesh/prism.cpp).
cgal_dep = dependency('CGAL', method : 'cmake')
# Exact closest points (contacts) and, later, the exact engine's rays.
embree_dep = dependency('embree', method : 'cmake')

# STEP assemblies (engine/assembly/step_read.cpp alone). Debian's OCCT ships CMake files that name
# every toolkit and its sample data; finding the dozen libraries the reader links is simpler and
# faster. Its headers are system headers: they warn under -Wextra (deprecated std::iterator).
occt_libraries = []
foreach name : ['TKXDESTEP', 'TKSTEP', 'TKSTEPBase', 'TKSTEPAttr', 'TKSTEP209', 'TKXSBase', 'TKXCAF', 'TKVCAF',
                'TKLCAF', 'TKCAF', 'TKCDF', 'TKMesh', 'TKBRep', 'TKTopAlgo', 'TKGeomBase', 'TKG3d', 'TKG2d',
                'TKMath', 'TKernel']
  occt_libraries += cpp.find_library(name)
endforeach
occt_dep = declare_dependency(compile_args : ['-isystem', '/usr/include/opencascade'], dependencies : occt_libraries)

# glTF export (engine/gltf alone): Debian's header-only tinygltf, over nlohmann_json.
cpp.has_header('tiny_gltf.h', required : true)

inc = include_directories('include')

subdir('engine')
subdir('apps')
subdir('tests')
