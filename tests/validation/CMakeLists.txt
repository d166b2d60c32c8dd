# The validation tier: the engine run on small systems against physics
# statements with their sources (test_physics.cpp).
tapsim_add_test(validation_physics test_physics.cpp LIBS tapsim_physics tapsim_analysis tapsim_fit LABELS validation)
# The committed paper-scale table against physics statements (test_paper_table.cpp):
# it simulates nothing, so it is in the pipeline tier.
tapsim_add_test(pipeline_paper_table test_paper_table.cpp LIBS nlohmann_json::nlohmann_json LABELS pipeline)
target_compile_definitions(pipeline_paper_table PRIVATE TAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
