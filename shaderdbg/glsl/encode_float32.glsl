// Encoding float32: each component as a 32-bit float in RGBA32F targets.
// Floats are written as they are; ints, uints and bools converted (exact below 2^24).
layout(location = 1) out vec4 _sdbg_out0;
layout(location = 2) out vec4 _sdbg_out1;
layout(location = 3) out vec4 _sdbg_out2;
layout(location = 4) out vec4 _sdbg_out3;

vec4 _sdbg_encode(uvec4 bits) {
    uint kind = _sdbg_kind();
    if (kind == 0u) return uintBitsToFloat(bits);
    if (kind == 1u) return vec4(ivec4(bits));
    return vec4(bits);
}

void _sdbg_emit() {
    _sdbg_out0 = _sdbg_encode(_sdbg_slot(0));
    _sdbg_out1 = _sdbg_encode(_sdbg_slot(1));
    _sdbg_out2 = _sdbg_encode(_sdbg_slot(2));
    _sdbg_out3 = _sdbg_encode(_sdbg_slot(3));
}
