// gl.hpp — the OpenGL function loader (GLEW, Debian libglew-dev). Included only by the viewer's
// .cpp files, so no GL header leaks into the public ones.
#pragma once

#include <GL/glew.h>
