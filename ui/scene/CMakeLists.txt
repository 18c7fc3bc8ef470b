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
  src/charts.cpp
)
add_library(kneering::scene ALIAS kneering_scene)
target_include_directories(kneering_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kneering_scene PUBLIC kneering::core ${VTK_LIBRARIES})
kneering_warnings(kneering_scene)
vtk_module_autoinit(TARGETS kneering_scene MODULES ${VTK_LIBRARIES})
