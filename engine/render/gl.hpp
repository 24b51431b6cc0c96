#pragma once
// The one way Tactus includes OpenGL: core-profile prototypes from <GL/glcorearb.h>, resolved by
// libOpenGL (GLVND), which serves both the GLFW window and the EGL surfaceless context.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
