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

// Classes read from the bit pattern, so no float compare (or flush) gets in the way.
bool _sdbg_is_nan(uint b) { return (b & 0x7F800000u) == 0x7F800000u && (b & 0x007FFFFFu) != 0u; }
bool _sdbg_is_inf(uint b) { return (b & 0x7FFFFFFFu) == 0x7F800000u; }
bool _sdbg_is_subnormal(uint b) { return (b & 0x7F800000u) == 0u && (b & 0x007FFFFFu) != 0u; }

// The component as a float, whatever its kind (0 float, 1 int, 2 uint, 3 bool).
float _sdbg_as_float(uint b, uint kind) {
    if (kind == 0u) return uintBitsToFloat(b);
    if (kind == 1u) return float(int(b));
    if (kind == 3u) return b != 0u ? 1.0 : 0.0;
    return float(b);
}

uint _sdbg_flag(uint bits, uint kind);   // defined by the encoding

// How many components the captured type has (type codes as in capture.glsl).
uint _sdbg_count() {
    if (_sdbg_type == 0u) return 0u;
    if (_sdbg_type <= 16u) return ((_sdbg_type - 1u) & 3u) + 1u;
    uint m = _sdbg_type - 17u;              // mat2, mat2x3, mat2x4, mat3x2, ... mat4
    return (2u + m / 3u) * (2u + m % 3u);
}

void _sdbg_emit_flags() {
    uvec4 codes = uvec4(0u);
    uint n = _sdbg_captured ? _sdbg_count() : 0u;
    uint kind = _sdbg_kind();
    for (uint i = 0u; i < n; i++)
        codes[i >> 2u] |= _sdbg_flag(_sdbg_c[i], kind) << (4u * (i & 3u));
    _sdbg_flags_out = codes;
    if (any(notEqual(codes, uvec4(0u)))) _sdbg_meta.w |= 2u;
}
