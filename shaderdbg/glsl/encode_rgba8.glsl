// Encoding rgba8: the lab's colour. [LO, HI] onto the 0..255 of RGBA8 UNORM targets
// (float_targets.glsl); the target clamps to [0, 1] and rounds to 1/255.
uniform vec2 _sdbg_range;   // (LO, HI)

bool _sdbg_split_integers() { return false; }
vec4 _sdbg_map(vec4 v) { return (v - _sdbg_range.x) / (_sdbg_range.y - _sdbg_range.x); }

uvec4 _sdbg_flags4(uvec4 b, uint kind) {
    vec4 v = _sdbg_float4(b, kind);
    uvec4 nan = kind == 0u ? _sdbg_is_nan4(b) : uvec4(0u);
    uvec4 inf = kind == 0u ? _sdbg_is_inf4(b) : uvec4(0u);
    uvec4 finite = uvec4(1u) - nan - inf;
    uvec4 low = uvec4(lessThan(v, vec4(_sdbg_range.x))) * finite;
    uvec4 high = uvec4(greaterThan(v, vec4(_sdbg_range.y))) * finite;
    return nan * _SDBG_NAN_LOST + inf * _SDBG_INF_LOST + low * _SDBG_CLAMPED_LOW + high * _SDBG_CLAMPED_HIGH;
}
