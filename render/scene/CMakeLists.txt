# Scene (mesh instances, materials, camera, lights), the scene builder
# (robot at q + overlays), images and PNG I/O: what every backend shares.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
add_library(swivel_render_scene image.cpp scene.cpp overlay_data.cpp overlay_assembly.cpp scene_builder.cpp screen_rect.cpp
  environment_overlay.cpp)
target_link_libraries(swivel_render_scene PUBLIC swivel_meshes swivel_studies swivel_collision PRIVATE PkgConfig::PNG)
swivel_export(swivel_render_scene render_scene)
