// The pixel a fragment lands on, counted from the bottom-left as shaderdbg's frames are, whatever
// origin or pixel centre the shader's own redeclaration of gl_FragCoord chose (SDBG_ORIGIN_UPPER_LEFT,
// SDBG_PIXEL_CENTER_INTEGER are defined before this file when it did).
#ifdef SDBG_ORIGIN_UPPER_LEFT
uniform float _sdbg_frame_height;             // set on every draw: the target's height
#ifdef SDBG_PIXEL_CENTER_INTEGER
#define SDBG_PIXEL ivec2(gl_FragCoord.x, _sdbg_frame_height - gl_FragCoord.y - 0.5)
#else
#define SDBG_PIXEL ivec2(gl_FragCoord.x, _sdbg_frame_height - gl_FragCoord.y)
#endif
#else
#define SDBG_PIXEL ivec2(gl_FragCoord.xy)
#endif
