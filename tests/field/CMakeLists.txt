overcoat_add_test(test_field
  SOURCES mesh_distance_test.cpp fast_winding_number_test.cpp sculpt_test.cpp sphere_trace_test.cpp canvas_scene_test.cpp
  LIBS overcoat_field LABEL field)
