// Encoding float32: each component as a 32-bit float in RGBA32F targets (float_targets.glsl).
// Floats are written as they are; ints, uints and bools converted (exact below 2^24).
vec4 _sdbg_map(vec4 v) { return v; }

// An integer magnitude that a float32 holds exactly: at most 24 significant bits
// (trailing zeros shifted out; no findMSB in GLSL 3.30).
bool _sdbg_fits_float(uint m) {
    for (int i = 0; i < 8 && m >= (1u << 24) && (m & 1u) == 0u; i++) m >>= 1u;
    return m < (1u << 24);
}

uint _sdbg_rounded(uint bits, uint kind) {
    uint magnitude = (kind == 1u && int(bits) < 0) ? ~bits + 1u : bits;   // |INT_MIN| = 2^31 fits
    return _sdbg_fits_float(magnitude) ? 0u : _SDBG_ROUNDED;
}

// A float the target may lose is a question (flushed? dropped?); an integer beyond 2^24 is rounded.
uvec4 _sdbg_flags4(uvec4 b, uint kind) {
    if (kind == 0u)
        return _sdbg_is_nan4(b) * _SDBG_CHECK_NAN + _sdbg_is_inf4(b) * _SDBG_CHECK_INF
             + _sdbg_is_subnormal4(b) * _SDBG_CHECK_ZERO;
    if (kind == 3u) return uvec4(0u);
    return uvec4(_sdbg_rounded(b.x, kind), _sdbg_rounded(b.y, kind), _sdbg_rounded(b.z, kind),
                 _sdbg_rounded(b.w, kind));
}
