# PCL (and through it VTK) is seen only by the translation unit that reads meshes, so the rest of
# the engine compiles without its heavy headers and include paths.
mesh_io_lib = static_library('blockplan_mesh_io',
  'mesh/mesh_io.cpp', 'mesh/ply_read.cpp', 'mesh/stl_read.cpp', 'mesh/obj_read.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, pcl_dep],
  pic : true)

# The visualizer (and VTK's rendering) likewise, for the one file that draws pictures.
render_lib = static_library('blockplan_render',
  'render/render.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, octomap_dep, pcl_visualization_dep],
  pic : true)

# OpenCASCADE likewise, for the one file that reads STEP.
step_lib = static_library('blockplan_step',
  'assembly/step_read.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, occt_dep],
  pic : true)

# CGAL likewise stays inside the one file that triangulates polygons with holes.
prism_lib = static_library('blockplan_prism',
  'mesh/prism.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, cgal_dep],
  pic : true)

# tinygltf's implementation (TINYGLTF_IMPLEMENTATION) alone in its translation unit, also in unity builds.
gltf_lib = static_library('blockplan_tinygltf',
  'gltf/tinygltf.cpp',
  include_directories : inc,
  dependencies : [json_dep],
  pic : true)

# Embree (contacts, the exact engine's rays and sweeps, the voxel engine's rays on meshes) and CGAL (the exact LP/QP solver that
# classifies cones, the convex hulls of stability) are seen only by the files that use them.
# Compiled file by file even in unity builds: as one unit GCC optimises the contact search worse,
# and planning the 1,000-part module grid took 12.3 s instead of 8.4 s.
exact_geometry_lib = static_library('blockplan_exact_geometry',
  'contact/contact.cpp', 'contact/sliding_walls.cpp', 'contact/freedom.cpp', 'contact/freedom_memo.cpp', 'contact/repeated_pairs.cpp', 'contact/freedom_exact.cpp', 'contact/cone_shape.cpp',
  'contact/hull_nearest.cpp', 'geometry/exact_engine.cpp', 'geometry/exact_sweep.cpp', 'geometry/convex_facets.cpp', 'geometry/facet_prism.cpp', 'geometry/mesh_rays.cpp', 'geometry/box_index.cpp',
  'removal/stability.cpp', 'assembly/interference.cpp',
  override_options : ['unity=off'],
  include_directories : inc,
  dependencies : [eigen_dep, cgal_dep, embree_dep, openmp_dep],
  pic : true)

engine_sources = files(
  'assembly/assembly.cpp',
  'assembly/file_write.cpp',
  'assembly/names.cpp',
  'assembly/text.cpp',
  'assembly/assembly_load.cpp',
  'assembly/assembly_write.cpp',
  'assembly/box_sweep.cpp',
  'assembly/overlap.cpp',
  'assembly/rigid_groups.cpp',
  'assembly/step_isolated.cpp',
  'blocking/blocking.cpp',
  'check/feature_edges.cpp',
  'check/footprint.cpp',
  'check/penetration_sweep.cpp',
  'check/sampled_sweep.cpp',
  'geometry/axis_runs.cpp', 'geometry/geometry_engine.cpp', 'geometry/voxel_engine.cpp',
  'geometry/confirmed_engine.cpp',
  'geometry/remembering_engine.cpp',
  'geometry/sweep_memo.cpp',
  'removal/removal.cpp',
  'removal/axis_rest.cpp',
  'cases/case.cpp',
  'cases/fixtures.cpp',
  'cases/generate.cpp',
  'cases/tiling.cpp',
  'cases/random_assembly.cpp',
  'cases/products.cpp',
  'decompose/baselines.cpp',
  'decompose/blocking_groups.cpp',
  'decompose/decompose.cpp',
  'decompose/growth.cpp',
  'decompose/layer.cpp',
  'decompose/fallback_stages.cpp',
  'decompose/layer_options.cpp',
  'decompose/makespan_exhaustive.cpp',
  'decompose/makespan_search.cpp',
  'decompose/removal_cache.cpp',
  'decompose/stuck_cores.cpp',
  'decompose/node_digs.cpp',
  'decompose/nuclei.cpp',
  'decompose/part_set.cpp',
  'decompose/pipeline.cpp',
  'decompose/plan.cpp',
  'decompose/schedule.cpp',
  'decompose/study.cpp',
  'decompose/report.cpp',
  'decompose/plan_text.cpp',
  'decompose/verify.cpp',
  'decompose/subassembly_splits.cpp',
  'render/plan_pictures.cpp',
  'render/plan_motion.cpp',
  'gltf/gltf_export.cpp',
  'error.cpp',
  'mesh/mesh.cpp',
  'mesh/mesh_repair.cpp',
  'mesh/boundary_repair.cpp',
  'mesh/primitives.cpp',
  'voxel/column_raster.cpp',
  'voxel/label_grid.cpp',
  'voxel/label_octree.cpp',
  'voxel/octree_build.cpp',
  'voxel/voxelize.cpp',
)

engine_deps = [octomap_dep, eigen_dep, openmp_dep, json_dep]

blockplan_lib = static_library('blockplan',
  engine_sources,
  include_directories : inc,
  dependencies : engine_deps,
  link_whole : [mesh_io_lib, step_lib, prism_lib, exact_geometry_lib, render_lib, gltf_lib],
  pic : true)

# What apps and tests build against: our headers, Eigen (it appears in the public API), OpenMP for
# thread control. OctoMap's, PCL's, Embree's and OpenCASCADE's libraries are linked but their
# headers are not exposed (tests/test_format.cpp fails when a public header includes one).
blockplan_dep = declare_dependency(
  include_directories : inc,
  link_with : blockplan_lib,
  dependencies : [eigen_dep, openmp_dep, octomap_dep.partial_dependency(links : true),
                  pcl_visualization_dep.partial_dependency(links : true),
                  embree_dep.partial_dependency(links : true), occt_dep.partial_dependency(links : true)])
