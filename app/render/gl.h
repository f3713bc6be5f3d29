#pragma once
// OpenGL 3.3 core entry points, linked through libOpenGL (GLVND), which dispatches to the
// current context whether GLX (the GLFW window) or EGL (offscreen) made it.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
