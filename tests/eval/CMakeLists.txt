lins_add_gtest(eval_test SOURCES eval_test.cpp eval_cli_test.cpp LIBS lins_eval)
target_compile_definitions(eval_test PRIVATE LINS_EVAL_EXE="$<TARGET_FILE:lins-eval>")
add_dependencies(eval_test lins-eval)
