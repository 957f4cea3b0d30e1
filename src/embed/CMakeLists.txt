# Stroke embedding (issue 4): the energy of paper eqs. 1-4, L-BFGS over ray
# depths (LBFGS++), initialisation, refinement, the tools. embed -> field, cache (DESIGN.md §7).

add_library(overcoat_embed STATIC
  embed_tool.cpp level_jitter.cpp stroke_energy.cpp depth_optimizer.cpp initial_depth.cpp
  stroke_refinement.cpp embedded_stroke.cpp stroke_embedder.cpp sculpt_tool.cpp
  cached_embedding.cpp patched_cache_field.cpp)
# The cache is part of the field layer (DESIGN.md §7); its OpenVDB stays behind its .cpp files.
target_link_libraries(overcoat_embed PUBLIC overcoat_field overcoat_cache)
