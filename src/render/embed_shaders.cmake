# cmake -DSHADER_DIR=... -DOUTPUT=... -DSHADERS=a.vert,a.frag -P embed_shaders.cmake
# Writes a header holding every shader's text as a raw string literal, so the binary
# carries its shaders and needs no source tree at run time.
set(body "#pragma once\n// Generated from shaders/ by src/render/embed_shaders.cmake; do not edit.\n\nnamespace overcoat {\n\nstruct EmbeddedShader {\n  const char* name;\n  const char* text;\n};\n\ninline constexpr EmbeddedShader kEmbeddedShaders[] = {\n")
string(REPLACE "," ";" SHADERS "${SHADERS}")
foreach(shader IN LISTS SHADERS)
  file(READ "${SHADER_DIR}/${shader}" text)
  string(APPEND body "    {\"${shader}\", R\"glsl(${text})glsl\"},\n")
endforeach()
string(APPEND body "};\n\n}  // namespace overcoat\n")
# Only touch the file when it changes, so unchanged shaders rebuild nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
  if(old STREQUAL body)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${body}")
