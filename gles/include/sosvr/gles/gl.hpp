#pragma once
// The one place GLES headers are included: GLES 3.0 core plus the extension enums the optional paths use.
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>
