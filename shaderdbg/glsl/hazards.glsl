// shaderdbg hazard map: the built-ins whose results GLSL leaves undefined (or that make
// NaN or Inf) are called through wrappers, and the variables the user's code assigns are
// checked for NaN and Inf. Each (site, condition) has a number k; its bit is set at the
// pixels where the condition held: k < 128 in target 6, the rest in target 7 (RGBA32UI),
// bit k & 31 of channel (k >> 5) & 3. The wrappers are in hazards_*.glsl.
layout(location = 6) out uvec4 _sdbg_hz_out0;
layout(location = 7) out uvec4 _sdbg_hz_out1;

uvec4 _sdbg_hz[2] = uvec4[2](uvec4(0u), uvec4(0u));

void _sdbg_hz_fire(uint k, bool fired) {
    // after a discard the fragment is gone: what the instrumented code runs on to do is not a hazard
    if (fired && !_sdbg_discarded) _sdbg_hz[k >> 7u][(k >> 5u) & 3u] |= 1u << (k & 31u);
}

void _sdbg_hz_emit() {
    _sdbg_hz_out0 = _sdbg_hz[0];
    _sdbg_hz_out1 = _sdbg_hz[1];
}

// Any genType widened to 4 components by repeating its own, so that any() reads the same.
vec4 _sdbg_v4(float x) { return vec4(x); }
vec4 _sdbg_v4(vec2 x) { return x.xyxy; }
vec4 _sdbg_v4(vec3 x) { return x.xyzx; }
vec4 _sdbg_v4(vec4 x) { return x; }
ivec4 _sdbg_v4(int x) { return ivec4(x); }
ivec4 _sdbg_v4(ivec2 x) { return x.xyxy; }
ivec4 _sdbg_v4(ivec3 x) { return x.xyzx; }
ivec4 _sdbg_v4(ivec4 x) { return x; }
uvec4 _sdbg_v4(uint x) { return uvec4(x); }
uvec4 _sdbg_v4(uvec2 x) { return x.xyxy; }
uvec4 _sdbg_v4(uvec3 x) { return x.xyzx; }
uvec4 _sdbg_v4(uvec4 x) { return x; }

// Both conditions in one same component.
bool _sdbg_both(bvec4 a, bvec4 b) { return any(bvec4(a.x && b.x, a.y && b.y, a.z && b.z, a.w && b.w)); }

// NaN and Inf told from the bit patterns, so that no float compare can hide them.
bool _sdbg_nan4(vec4 v) {
    uvec4 b = floatBitsToUint(v);
    return _sdbg_both(equal(b & 0x7F800000u, uvec4(0x7F800000u)), notEqual(b & 0x007FFFFFu, uvec4(0u)));
}
bool _sdbg_inf4(vec4 v) { return any(equal(floatBitsToUint(v) & 0x7FFFFFFFu, uvec4(0x7F800000u))); }
