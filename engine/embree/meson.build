# embree: Embree scenes of our meshes and the ray queries the stages share (headers only).
embree_internals = declare_dependency(include_directories : include_directories('.'), dependencies : embree_dep)
