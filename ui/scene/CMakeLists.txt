# kneering_scene (owned by the rendering work): the VTK scene of the ring on
# the knee and the VTK charts of FigureData. VTK only, no Qt; the public
# headers include no VTK header (docs/RENDERING.md).
add_library(kneering_scene STATIC
  src/names.cpp
  src/vtk_helpers.cpp
  src/color_field.cpp
  src/ring_actors.cpp
  src/knee_actors.cpp
  src/overlay.cpp
  src/scene.cpp
  src/chart_panel.cpp
  src/field_plot.cpp
  src/charts.cpp
  src/label_placement.cpp
  src/scene_labels.cpp
  src/unicode_text.cpp
  src/knee_drawing.cpp
  src/knee_view.cpp
  src/cairo_device.cpp
  src/vector_export.cpp
  src/image_style.cpp
)
add_library(kneering::scene ALIAS kneering_scene)
target_include_directories(kneering_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# cairo (libcairo2-dev) writes the vector figures (PDF, SVG): docs/LIBRARIES.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(kneering_scene PUBLIC kneering::core kneering::state ${VTK_LIBRARIES} PRIVATE PkgConfig::CAIRO)
kneering_warnings(kneering_scene)
vtk_module_autoinit(TARGETS kneering_scene MODULES ${VTK_LIBRARIES})
