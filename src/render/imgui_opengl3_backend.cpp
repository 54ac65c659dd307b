// Dear ImGui's OpenGL 3 renderer backend (MIT; Debian's libimgui-dev ships it as a source file),
// compiled here against glad (IMGUI_IMPL_OPENGL_LOADER_CUSTOM) instead of its own loader, which
// looks GL functions up through GLX and so fails under OSMesa. The same object then serves the
// window and the headless renderer. IMGUI_OPENGL3_BACKEND_SOURCE is set by CMake.
#include <glad/gl.h>

#include IMGUI_OPENGL3_BACKEND_SOURCE
