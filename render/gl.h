/* The GL functions the renderer calls, through a table that the context's backend fills with its own
 * GetProcAddress (context.c): OSMesa and EGL (Mesa's libEGL) each bring their GL, and a binary that links
 * both must not bind the gl* names to either at link time. Every GL call in render/ goes through this. */
#ifndef COLR_GL_H
#define COLR_GL_H

#define GL_GLEXT_PROTOTYPES 1 /* the prototypes only give the table its types (__typeof__): none is linked */
#include <GL/gl.h>
#include <GL/glext.h>

#define COLR_GL_FUNCTIONS(X)                                                                       \
    X(glActiveTexture) X(glAttachShader) X(glBindBuffer) X(glBindTexture) X(glBindVertexArray)       \
    X(glBlendFunc) X(glBufferData) X(glClear) X(glClearColor) X(glCompileShader) X(glCreateProgram) \
    X(glCreateShader) X(glDeleteBuffers) X(glDeleteProgram) X(glDeleteShader) X(glDeleteTextures)   \
    X(glDeleteVertexArrays) X(glDisable) X(glDisableVertexAttribArray) X(glDrawArrays)              \
    X(glDrawArraysInstanced) X(glEnable) X(glEnableVertexAttribArray) X(glGenBuffers)               \
    X(glGenTextures) X(glGenVertexArrays) X(glGetError) X(glGetFloatv) X(glGetProgramiv)            \
    X(glGetShaderInfoLog) X(glGetShaderiv) X(glGetString) X(glGetUniformLocation) X(glLinkProgram)  \
    X(glPixelStorei) X(glReadPixels) X(glScissor) X(glShaderSource) X(glTexImage1D)                 \
    X(glTexParameteri) X(glUniform1f) X(glUniform1i) X(glUniform2f) X(glUniform3f) X(glUseProgram)  \
    X(glVertexAttribDivisor) X(glVertexAttribPointer) X(glViewport) X(glGenFramebuffers)            \
    X(glBindFramebuffer) X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus)                   \
    X(glGenRenderbuffers) X(glBindRenderbuffer) X(glRenderbufferStorage) X(glDeleteFramebuffers)    \
    X(glDeleteRenderbuffers) X(glFinish)

typedef struct colr_gl_table {
#define COLR_GL_MEMBER(name) __typeof__(&name) name;
    COLR_GL_FUNCTIONS(COLR_GL_MEMBER)
#undef COLR_GL_MEMBER
} colr_gl_table;

/* The table of the backend in use (one a process: COLONY_GL picks it). */
extern colr_gl_table colr_gl;

/* Fill colr_gl with get(name) for every function; NULL on success, else the first name it lacks. */
const char *colr_gl_load(void *(*get)(const char *name));

/* From here on gl* names mean the table's entries (but where the table is filled: context.c names them
 * colr_gl.glX, defining COLR_GL_NO_MACROS). */
#ifndef COLR_GL_NO_MACROS
#define COLR_GL_CALL(name) (colr_gl.name)
#define glActiveTexture COLR_GL_CALL(glActiveTexture)
#define glAttachShader COLR_GL_CALL(glAttachShader)
#define glBindBuffer COLR_GL_CALL(glBindBuffer)
#define glBindTexture COLR_GL_CALL(glBindTexture)
#define glBindVertexArray COLR_GL_CALL(glBindVertexArray)
#define glBlendFunc COLR_GL_CALL(glBlendFunc)
#define glBufferData COLR_GL_CALL(glBufferData)
#define glClear COLR_GL_CALL(glClear)
#define glClearColor COLR_GL_CALL(glClearColor)
#define glCompileShader COLR_GL_CALL(glCompileShader)
#define glCreateProgram COLR_GL_CALL(glCreateProgram)
#define glCreateShader COLR_GL_CALL(glCreateShader)
#define glDeleteBuffers COLR_GL_CALL(glDeleteBuffers)
#define glDeleteProgram COLR_GL_CALL(glDeleteProgram)
#define glDeleteShader COLR_GL_CALL(glDeleteShader)
#define glDeleteTextures COLR_GL_CALL(glDeleteTextures)
#define glDeleteVertexArrays COLR_GL_CALL(glDeleteVertexArrays)
#define glDisable COLR_GL_CALL(glDisable)
#define glDisableVertexAttribArray COLR_GL_CALL(glDisableVertexAttribArray)
#define glDrawArrays COLR_GL_CALL(glDrawArrays)
#define glDrawArraysInstanced COLR_GL_CALL(glDrawArraysInstanced)
#define glEnable COLR_GL_CALL(glEnable)
#define glEnableVertexAttribArray COLR_GL_CALL(glEnableVertexAttribArray)
#define glGenBuffers COLR_GL_CALL(glGenBuffers)
#define glGenTextures COLR_GL_CALL(glGenTextures)
#define glGenVertexArrays COLR_GL_CALL(glGenVertexArrays)
#define glGetError COLR_GL_CALL(glGetError)
#define glGetFloatv COLR_GL_CALL(glGetFloatv)
#define glGetProgramiv COLR_GL_CALL(glGetProgramiv)
#define glGetShaderInfoLog COLR_GL_CALL(glGetShaderInfoLog)
#define glGetShaderiv COLR_GL_CALL(glGetShaderiv)
#define glGetString COLR_GL_CALL(glGetString)
#define glGetUniformLocation COLR_GL_CALL(glGetUniformLocation)
#define glLinkProgram COLR_GL_CALL(glLinkProgram)
#define glPixelStorei COLR_GL_CALL(glPixelStorei)
#define glReadPixels COLR_GL_CALL(glReadPixels)
#define glScissor COLR_GL_CALL(glScissor)
#define glShaderSource COLR_GL_CALL(glShaderSource)
#define glTexImage1D COLR_GL_CALL(glTexImage1D)
#define glTexParameteri COLR_GL_CALL(glTexParameteri)
#define glUniform1f COLR_GL_CALL(glUniform1f)
#define glUniform1i COLR_GL_CALL(glUniform1i)
#define glUniform2f COLR_GL_CALL(glUniform2f)
#define glUniform3f COLR_GL_CALL(glUniform3f)
#define glUseProgram COLR_GL_CALL(glUseProgram)
#define glVertexAttribDivisor COLR_GL_CALL(glVertexAttribDivisor)
#define glVertexAttribPointer COLR_GL_CALL(glVertexAttribPointer)
#define glViewport COLR_GL_CALL(glViewport)
#define glGenFramebuffers COLR_GL_CALL(glGenFramebuffers)
#define glBindFramebuffer COLR_GL_CALL(glBindFramebuffer)
#define glFramebufferRenderbuffer COLR_GL_CALL(glFramebufferRenderbuffer)
#define glCheckFramebufferStatus COLR_GL_CALL(glCheckFramebufferStatus)
#define glGenRenderbuffers COLR_GL_CALL(glGenRenderbuffers)
#define glBindRenderbuffer COLR_GL_CALL(glBindRenderbuffer)
#define glRenderbufferStorage COLR_GL_CALL(glRenderbufferStorage)
#define glDeleteFramebuffers COLR_GL_CALL(glDeleteFramebuffers)
#define glDeleteRenderbuffers COLR_GL_CALL(glDeleteRenderbuffers)
#define glFinish COLR_GL_CALL(glFinish)
#endif
#endif
