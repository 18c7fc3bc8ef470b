# Core tests: physics only, no Qt/VTK; these also run under ASan + UBSan.
kneering_add_gtest(test_layering SOURCES test_layering.cpp LIBS kneering::core LABELS core)
