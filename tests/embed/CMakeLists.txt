overcoat_add_test(test_embed
  SOURCES camera_test.cpp stroke_energy_test.cpp stroke_embedder_test.cpp sculpt_tool_test.cpp
    cached_embedding_test.cpp depth_optimizer_test.cpp
  LIBS overcoat_embed LABEL embed)
