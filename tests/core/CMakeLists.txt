# Core tests: physics only, no Qt/VTK; these also run under ASan + UBSan.
kneering_add_gtest(test_layering SOURCES test_layering.cpp LIBS kneering::core LABELS core)
kneering_add_gtest(test_params SOURCES test_params.cpp LIBS kneering::core LABELS core)
kneering_add_gtest(test_knee_kinematics SOURCES test_knee_kinematics.cpp LIBS kneering::core LABELS core)
kneering_add_gtest(test_knee_dynamics SOURCES test_knee_dynamics.cpp LIBS kneering::core LABELS core)
kneering_add_gtest(test_study SOURCES test_study.cpp LIBS kneering::core LABELS core)
kneering_add_gtest(test_sensor SOURCES test_sensor.cpp LIBS kneering::core LABELS core)
