// interpolateAt*() for fragment inputs that shaderdbg holds or sweeps: the input is a plain global
// then, which the built-ins refuse. The frame has one sample per pixel, at its centre, so the
// centroid and every sample are the centre; an offset moves along the input's screen derivatives,
// as a linear interpolation does.
#define SDBG_AT(T) \
    T _sdbg_at_centroid(T v) { return v; } \
    T _sdbg_at_sample(T v, int s) { return v; } \
    T _sdbg_at_offset(T v, vec2 o) { return v + dFdx(v) * o.x + dFdy(v) * o.y; }
SDBG_AT(float)
SDBG_AT(vec2)
SDBG_AT(vec3)
SDBG_AT(vec4)
#undef SDBG_AT
