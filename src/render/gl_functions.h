#pragma once
// The OpenGL 3.3 core entry points the renderer uses, loaded at run time through the
// context's own getProcAddress (OSMesaGetProcAddress, eglGetProcAddress,
// glfwGetProcAddress). Nothing links against libGL, so the same code runs on OSMesa, EGL
// and a GLFW window, and no GL symbol is resolved from the wrong library.
//
// glcorearb.h gives the types and the PFNGL...PROC pointer typedefs; without
// GL_GLEXT_PROTOTYPES it declares no functions, so every call goes through this table.

#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace overcoat {

// X(type, name): one line per entry point, called as gl.name(...) for "gl" #name.
#define OVERCOAT_GL_FUNCTIONS(X)                                     \
  X(PFNGLGETSTRINGPROC, GetString)                                   \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                               \
  X(PFNGLGETFLOATVPROC, GetFloatv)                                   \
  X(PFNGLGETERRORPROC, GetError)                                     \
  X(PFNGLENABLEPROC, Enable)                                         \
  X(PFNGLDISABLEPROC, Disable)                                       \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                   \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                   \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                   \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                   \
  X(PFNGLCOLORMASKPROC, ColorMask)                                   \
  X(PFNGLCULLFACEPROC, CullFace)                                     \
  X(PFNGLVIEWPORTPROC, Viewport)                                     \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                 \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                 \
  X(PFNGLCLEARPROC, Clear)                                           \
  X(PFNGLFINISHPROC, Finish)                                         \
  X(PFNGLFLUSHPROC, Flush)                                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                               \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                 \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                 \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                           \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                 \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                                 \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                           \
  X(PFNGLMAPBUFFERRANGEPROC, MapBufferRange)                         \
  X(PFNGLUNMAPBUFFERPROC, UnmapBuffer)                               \
  X(PFNGLLINEWIDTHPROC, LineWidth)                                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                       \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)       \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)               \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)             \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)               \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                 \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)               \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                             \
  X(PFNGLCREATESHADERPROC, CreateShader)                             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                             \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                             \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                           \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                               \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                           \
  X(PFNGLATTACHSHADERPROC, AttachShader)                             \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                               \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                             \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                 \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                   \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                   \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                   \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                   \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                 \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                   \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                     \
  X(PFNGLGENTEXTURESPROC, GenTextures)                               \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                         \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                               \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                           \
  X(PFNGLTEXIMAGE3DPROC, TexImage3D)                                 \
  X(PFNGLTEXSUBIMAGE3DPROC, TexSubImage3D)                           \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                           \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                         \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                 \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                       \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                     \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)               \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                     \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)               \
  X(PFNGLGENQUERIESPROC, GenQueries)                                 \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                           \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                                 \
  X(PFNGLENDQUERYPROC, EndQuery)                                     \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

// A generic function pointer as every getProcAddress returns it.
using GlProc = void (*)();
using GlProcLoader = std::function<GlProc(const char* name)>;

struct GlFunctions {
#define OVERCOAT_GL_DECLARE(type, name) type name = nullptr;
  OVERCOAT_GL_FUNCTIONS(OVERCOAT_GL_DECLARE)
#undef OVERCOAT_GL_DECLARE
};

// Resolves every entry point of the table through `load` for the current context.
// Throws GlError naming the first entry point the context does not provide.
GlFunctions loadGlFunctions(const GlProcLoader& load);

// True for Mesa's software rasterisers (llvmpipe, softpipe, swrast), from GL_RENDERER.
bool isSoftwareRenderer(const GlFunctions& gl);

// Throws GlError ("where: GL error 0x0502 ...") if the context has recorded an error.
void checkGlError(const GlFunctions& gl, const std::string& where);

}  // namespace overcoat
