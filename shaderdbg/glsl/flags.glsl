// shaderdbg flags side channel: the shader knows each component's true value, so it
// says, per component, how the chosen encoding will break its promise.
// Codes (shaderdbg.encodings.Flag): 1-7 are verdicts; 8-10 are questions the decode
// answers by looking at what came back (the shader cannot know what the target does).
// Written to target 5 (RGBA16UI): component 4i+j in channel i, bits 4j..4j+3; the meta
// target's last channel gets bit 1 when any component of the pixel has a code.
layout(location = 5) out uvec4 _sdbg_flags_out;

const uint _SDBG_CLAMPED_LOW = 1u;
const uint _SDBG_CLAMPED_HIGH = 2u;
const uint _SDBG_SATURATED = 3u;
const uint _SDBG_NAN_LOST = 4u;
const uint _SDBG_INF_LOST = 5u;
const uint _SDBG_FLUSHED = 6u;
const uint _SDBG_ROUNDED = 7u;
const uint _SDBG_CHECK_ZERO = 8u;   // nonzero, but the target may flush it
const uint _SDBG_CHECK_INF = 9u;    // an infinity: must come back as one
const uint _SDBG_CHECK_NAN = 10u;   // a NaN: must come back as one

// Classes read from the bit patterns, 1 where it holds (component-wise), so that no float
// compare (or flush) gets in the way.
uvec4 _sdbg_is_nan4(uvec4 b) {
    return uvec4(equal(b & 0x7F800000u, uvec4(0x7F800000u))) * uvec4(notEqual(b & 0x007FFFFFu, uvec4(0u)));
}
uvec4 _sdbg_is_inf4(uvec4 b) { return uvec4(equal(b & 0x7FFFFFFFu, uvec4(0x7F800000u))); }
uvec4 _sdbg_is_subnormal4(uvec4 b) {
    return uvec4(equal(b & 0x7F800000u, uvec4(0u))) * uvec4(notEqual(b & 0x007FFFFFu, uvec4(0u)));
}

// The components as floats, whatever their kind (0 float, 1 int, 2 uint, 3 bool).
vec4 _sdbg_float4(uvec4 b, uint kind) {
    if (kind == 0u) return uintBitsToFloat(b);
    if (kind == 1u) return vec4(ivec4(b));
    if (kind == 3u) return vec4(notEqual(b, uvec4(0u)));
    return vec4(b);
}

uvec4 _sdbg_flags4(uvec4 bits, uint kind);   // defined by the encoding: a code per component

// How many components the captured type has (type codes as in capture.glsl).
uint _sdbg_count() {
    if (_sdbg_type == 0u) return 0u;
    if (_sdbg_type <= 16u) return ((_sdbg_type - 1u) & 3u) + 1u;
    uint m = _sdbg_type - 17u;              // mat2, mat2x3, mat2x4, mat3x2, ... mat4
    return (2u + m / 3u) * (2u + m % 3u);
}

void _sdbg_emit_flags() {
    uint n = _sdbg_captured ? _sdbg_count() : 0u;
    uint kind = _sdbg_kind();
    uvec4 codes = uvec4(0u);
    for (int s = 0; s < 4; s++) {           // constant slots: no dynamic indexing once unrolled
        if (uint(4 * s) >= n) break;
        uvec4 used = uvec4(lessThan(uvec4(uint(4 * s)) + uvec4(0u, 1u, 2u, 3u), uvec4(n)));
        uvec4 c = _sdbg_flags4(_sdbg_slot(s), kind) * used;
        codes[s] = c.x | (c.y << 4u) | (c.z << 8u) | (c.w << 12u);
    }
    _sdbg_flags_out = codes;
    if (any(notEqual(codes, uvec4(0u)))) _sdbg_meta.w |= 2u;
}
