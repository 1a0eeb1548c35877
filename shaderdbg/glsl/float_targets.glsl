// Value targets of the float encodings (float32, half, rgba8): components 4i..4i+3 in
// target 1+i. Floats as they are; ints, uints and bools converted to float first.
// The encoding's _sdbg_map says what the target is given for a value.
layout(location = 1) out vec4 _sdbg_out0;
layout(location = 2) out vec4 _sdbg_out1;
layout(location = 3) out vec4 _sdbg_out2;
layout(location = 4) out vec4 _sdbg_out3;

vec4 _sdbg_map(vec4 v);   // defined by the encoding

vec4 _sdbg_encode(uvec4 bits) {
    uint kind = _sdbg_kind();
    if (kind == 0u) return _sdbg_map(uintBitsToFloat(bits));
    if (kind == 1u) return _sdbg_map(vec4(ivec4(bits)));
    return _sdbg_map(vec4(bits));
}

void _sdbg_emit() {
    _sdbg_out0 = _sdbg_encode(_sdbg_slot(0));
    _sdbg_out1 = _sdbg_encode(_sdbg_slot(1));
    _sdbg_out2 = _sdbg_encode(_sdbg_slot(2));
    _sdbg_out3 = _sdbg_encode(_sdbg_slot(3));
    _sdbg_emit_flags();
}
