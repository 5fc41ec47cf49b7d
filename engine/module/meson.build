# module: loading the shared modules that hold the heavy libraries (module.hpp). The modules
# themselves are built in engine/meson.build, from their stages' sources.
module_lib = static_library('blockplan_module',
  'module.cpp',
  include_directories : inc,
  cpp_args : ['-DBLOCKPLAN_BUILD_ROOT="' + meson.project_build_root() + '"',
              '-DBLOCKPLAN_BUILD_MODULE_DIR="' + meson.project_build_root() / 'engine' + '"',
              '-DBLOCKPLAN_INSTALL_MODULE_DIR="' + get_option('prefix') / get_option('libdir') / 'blockplan' + '"'],
  dependencies : dependency('dl'),
  pic : true)
# what other stages may include of this one: module.hpp (the stages whose code is in a module)
module_internals = declare_dependency(include_directories : include_directories('.'))
