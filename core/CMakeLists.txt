# kneering_core: the physics. Depends on Eigen only (no Qt, no VTK); a test
# (tests/core/test_layering) fails if that changes.
set(KNEE_SOURCES
  src/errors.cpp
  src/units.cpp
  src/params.cpp
  src/names.cpp
  src/knee_kinematics.cpp
  src/model3_fits.cpp
  src/condyle_geometry.cpp
  src/quadrature.cpp
  src/knee_dynamics.cpp
)
set(ROD_SOURCES
  src/shooting_options.cpp
  src/section.cpp
  src/section_stress.cpp
  src/rod_geometry.cpp
  src/rod_formulations.cpp
  src/rod_problem.cpp
  src/rod_solver.cpp
  src/ring.cpp
)
set(STUDY_SOURCES
  src/figure_data.cpp
  src/study.cpp
  src/study_knee_figures.cpp
  src/study_ring_figures.cpp
  src/study_fig10.cpp
  src/sensor.cpp
)

add_library(kneering_core STATIC ${KNEE_SOURCES} ${ROD_SOURCES} ${STUDY_SOURCES})
add_library(kneering::core ALIAS kneering_core)
target_include_directories(kneering_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kneering_core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(kneering_core PUBLIC cxx_std_20)
kneering_warnings(kneering_core)
kneering_sanitize(kneering_core)
