# The validation tier: physics statements with their sources (test_physics.cpp).
tapsim_add_test(validation_physics test_physics.cpp LIBS tapsim_physics tapsim_io LABELS validation fast)
target_compile_definitions(validation_physics PRIVATE TAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
