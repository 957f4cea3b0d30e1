overcoat_add_test(test_paint
  SOURCES input_script_test.cpp painting_test.cpp paint_cli_test.cpp document_test.cpp atomic_save_test.cpp document_cli_test.cpp stroke_seed_test.cpp sculpt_carry_test.cpp
  LIBS overcoat_paint LABEL paint)
# The CLI test runs the built `overcoat`.
add_dependencies(test_paint overcoat)
