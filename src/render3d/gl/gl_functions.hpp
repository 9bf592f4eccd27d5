// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The OpenGL entry points the module uses, fetched through OSMesaGetProcAddress so they
// always bind to libOSMesa, whatever else (a libGL) the host process has loaded.
#define GL_GLEXT_PROTOTYPES 1  // declares every prototype; used only for decltype
#include <GL/osmesa.h>
#include <GL/glext.h>

namespace quartic::render3d::gl {

// clang-format off: one entry point a line
#define QR3D_GL_FUNCTIONS(X)          \
    X(GetError)                       \
    X(GetString)                      \
    X(Scissor)                        \
    X(GetIntegerv)                    \
    X(Viewport)                       \
    X(ClearColor)                     \
    X(ClearDepth)                     \
    X(Clear)                          \
    X(Enable)                         \
    X(Disable)                        \
    X(DepthMask)                      \
    X(DepthFunc)                      \
    X(BlendFunc)                      \
    X(CullFace)                       \
    X(FrontFace)                      \
    X(PixelStorei)                    \
    X(ReadPixels)                     \
    X(Finish)                         \
    X(GenFramebuffers)                \
    X(DeleteFramebuffers)             \
    X(BindFramebuffer)                \
    X(FramebufferRenderbuffer)        \
    X(CheckFramebufferStatus)         \
    X(BlitFramebuffer)                \
    X(GenRenderbuffers)               \
    X(DeleteRenderbuffers)            \
    X(BindRenderbuffer)               \
    X(RenderbufferStorageMultisample) \
    X(GenTextures)                    \
    X(DeleteTextures)                 \
    X(BindTexture)                    \
    X(TexImage2D)                     \
    X(TexImage2DMultisample)          \
    X(TexParameteri)                  \
    X(GetTexLevelParameteriv)         \
    X(FramebufferTexture2D)           \
    X(CreateShader)                   \
    X(ShaderSource)                   \
    X(CompileShader)                  \
    X(GetShaderiv)                    \
    X(GetShaderInfoLog)               \
    X(DeleteShader)                   \
    X(CreateProgram)                  \
    X(AttachShader)                   \
    X(LinkProgram)                    \
    X(GetProgramiv)                   \
    X(GetProgramInfoLog)              \
    X(UseProgram)                     \
    X(DeleteProgram)                  \
    X(GetUniformLocation)             \
    X(Uniform1i)                      \
    X(Uniform1f)                      \
    X(Uniform2i)                      \
    X(Uniform3fv)                     \
    X(Uniform4fv)                     \
    X(UniformMatrix3fv)               \
    X(UniformMatrix4fv)               \
    X(GenVertexArrays)                \
    X(BindVertexArray)                \
    X(DeleteVertexArrays)             \
    X(GenBuffers)                     \
    X(BindBuffer)                     \
    X(BufferData)                     \
    X(BufferSubData)                  \
    X(DeleteBuffers)                  \
    X(VertexAttribPointer)            \
    X(EnableVertexAttribArray)        \
    X(DrawArrays)                     \
    X(DrawElementsBaseVertex)
// clang-format on

// gl.Clear(...) calls glClear of libOSMesa.
struct Functions {
#define QR3D_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    QR3D_GL_FUNCTIONS(QR3D_GL_MEMBER)
#undef QR3D_GL_MEMBER
};

// Needs a current context; throws std::runtime_error naming a missing function.
Functions load_functions();

}  // namespace quartic::render3d::gl
