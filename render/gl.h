// The one include for OpenGL in the renderer: the glad 3.3 core loader.
#pragma once

#include <glad/gl.h>
