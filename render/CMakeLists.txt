find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(Threads REQUIRED)
# OSMesa: its headers at build time; the library is dlopen()ed at run time
# (render/osmesa_context.cpp), never linked, so a GUI's GL stays apart.
pkg_check_modules(OSMESA REQUIRED osmesa)
find_path(GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)

add_library(swivel_render
  image.cpp
  scene.cpp
  overlay_data.cpp
  scene_builder.cpp
  screen_rect.cpp
  embree_renderer.cpp
  gl_api.cpp
  gl_renderer.cpp
  osmesa_context.cpp
)
target_include_directories(swivel_render PUBLIC ${CMAKE_SOURCE_DIR} ${GLCOREARB_INCLUDE_DIR} PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(swivel_render PUBLIC swivel_meshes PRIVATE embree PkgConfig::PNG Threads::Threads ${CMAKE_DL_LIBS})
