# gltf: a plan's motion as a GLB file. tinygltf's implementation (TINYGLTF_IMPLEMENTATION) alone in
# its translation unit, also in unity builds.
tinygltf_lib = static_library('blockplan_tinygltf',
  'tinygltf.cpp',
  include_directories : inc,
  dependencies : [json_dep],
  pic : true)
gltf_lib = static_library('blockplan_gltf',
  'gltf_export.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, json_dep],
  link_whole : tinygltf_lib,
  pic : true)
# what the tests may include of this one (tinygltf.hpp, to read files back)
gltf_internals = declare_dependency(include_directories : include_directories('.'), dependencies : json_dep)
