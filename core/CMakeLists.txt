# kneering_core: the physics. Depends on Eigen only (no Qt, no VTK); a test
# (tests/core/common/test_layering.cpp) fails if that changes. Sources are grouped by
# subject; the public headers under include/kneering/ mirror the groups.
set(COMMON_SOURCES
  src/common/errors.cpp
  src/common/outcome.cpp
  src/common/units.cpp
  src/common/params.cpp
  src/common/names.cpp
  src/common/quantities.cpp
  src/common/text_file.cpp
)
set(KNEE_SOURCES
  src/knee/knee_kinematics.cpp
  src/knee/model3_fits.cpp
  src/knee/condyle_geometry.cpp
  src/knee/knee_pose.cpp
  src/knee/quadrature.cpp
  src/knee/knee_dynamics.cpp
)
set(ROD_SOURCES
  src/rod/shooting_options.cpp
  src/rod/section.cpp
  src/rod/simd.cpp
  src/rod/section_stress.cpp
  src/rod/rod_geometry.cpp
  src/rod/rod_formulations.cpp
  src/rod/rod_problem.cpp
  src/rod/rod_problem_json.cpp
  src/rod/rod_solver.cpp
  src/rod/shooting_normalization.cpp
)
set(RING_SOURCES
  src/ring/ring.cpp
)
set(SENSOR_SOURCES
  src/sensor/sensor.cpp
  src/sensor/xe_csv.cpp
)
set(STUDY_SOURCES
  src/studies/figure_data.cpp
  src/studies/study.cpp
  src/studies/study_knee_figures.cpp
  src/studies/study_ring_figures.cpp
  src/studies/study_fig10.cpp
)
set(DESIGN_SOURCES   # design review: strengths, fatigue, verdicts, design space
  src/design/fatigue.cpp
  src/design/assess_angles.cpp
  src/design/assessment.cpp
  src/design/design_space.cpp
  src/design/safety_color.cpp
  src/design/contour.cpp
  src/design/tolerance.cpp
  src/design/sign_off.cpp
  src/design/design_space_population.cpp
  src/design/design_space_progressive.cpp
)
set(FEA_SOURCES      # the 3D check: mesh, CalculiX deck, result readers, cache (docs/FEA.md)
  src/fea/fea_mesh.cpp
  src/fea/fea_deck.cpp
  src/fea/fea_results.cpp
  src/fea/fea_run.cpp
  src/fea/fea_vtu.cpp
  src/fea/ring_fea.cpp
  src/fea/fea_cache.cpp
  src/fea/fea_failure.cpp
  src/fea/fea_partial.cpp
)
set(KNEEDATA_SOURCES # a knee from data: tables, condyle profiles, OpenSim models (MODEL.md §10)
  src/kneedata/knee_data.cpp
  src/kneedata/numeric_csv.cpp
  src/kneedata/contact_table.cpp
  src/kneedata/ellipse_fit.cpp
  src/kneedata/osim_functions.cpp
  src/kneedata/osim_function_types.cpp
  src/kneedata/osim_model.cpp
  src/kneedata/osim_knee.cpp
  src/kneedata/knee_files.cpp
  src/kneedata/knee_plots.cpp
)
set(BODY_SOURCES     # the wearer: subjects and populations (MODEL.md §9)
  src/body/subject.cpp
  src/body/population_csv.cpp
)
set(MOTION_SOURCES   # recorded motion: readers, filters, time series
  src/motion/motion_table.cpp
  src/motion/motion_file.cpp
  src/motion/butterworth.cpp
  src/motion/rates.cpp
  src/motion/gait.cpp
  src/motion/gait_figures.cpp
  src/motion/sensor_series.cpp
)

add_library(kneering_core STATIC ${COMMON_SOURCES} ${KNEE_SOURCES} ${ROD_SOURCES}
                                 ${RING_SOURCES} ${SENSOR_SOURCES} ${STUDY_SOURCES}
                                 ${DESIGN_SOURCES} ${MOTION_SOURCES} ${FEA_SOURCES} ${BODY_SOURCES}
                                 ${KNEEDATA_SOURCES})
add_library(kneering::core ALIAS kneering_core)
target_include_directories(kneering_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(pugixml REQUIRED)  # Debian libpugixml-dev: the OpenSim model reader
find_package(OpenSSL REQUIRED)  # Debian libssl-dev: SHA-256 of knee data files
target_link_libraries(kneering_core PUBLIC Eigen3::Eigen Threads::Threads
                                    PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml OpenSSL::Crypto)
target_compile_features(kneering_core PUBLIC cxx_std_20)
kneering_warnings(kneering_core)
kneering_sanitize(kneering_core)
