// Value targets of the float encodings (float32, half, rgba8): components 4i..4i+3 in
// target 1+i. Floats as they are; ints, uints and bools converted to float first, except
// where the encoding splits integers (float32): then component i is two exact floats, its
// high and low 16 bits, at 2i and 2i+1 (an ivec4 takes targets 1 and 2).
// The encoding's _sdbg_map says what the target is given for a value.
layout(location = 1) out vec4 _sdbg_out0;
layout(location = 2) out vec4 _sdbg_out1;
layout(location = 3) out vec4 _sdbg_out2;
layout(location = 4) out vec4 _sdbg_out3;

vec4 _sdbg_map(vec4 v);   // defined by the encoding
bool _sdbg_split_integers();   // defined by the encoding

vec4 _sdbg_halves(uint a, uint b) {
    return vec4(float(a >> 16u), float(a & 0xFFFFu), float(b >> 16u), float(b & 0xFFFFu));
}

vec4 _sdbg_encode(uvec4 bits) {
    uint kind = _sdbg_kind();
    if (kind == 0u) return _sdbg_map(uintBitsToFloat(bits));
    if (kind == 1u) return _sdbg_map(vec4(ivec4(bits)));
    return _sdbg_map(vec4(bits));
}

void _sdbg_emit() {
    uint kind = _sdbg_kind();
    if (_sdbg_split_integers() && (kind == 1u || kind == 2u)) {
        _sdbg_out0 = _sdbg_halves(_sdbg_c[0], _sdbg_c[1]);
        _sdbg_out1 = _sdbg_halves(_sdbg_c[2], _sdbg_c[3]);
        _sdbg_out2 = vec4(0.0);
        _sdbg_out3 = vec4(0.0);
        _sdbg_emit_flags();
        return;
    }
    _sdbg_out0 = _sdbg_encode(_sdbg_slot(0));
    _sdbg_out1 = _sdbg_encode(_sdbg_slot(1));
    _sdbg_out2 = _sdbg_encode(_sdbg_slot(2));
    _sdbg_out3 = _sdbg_encode(_sdbg_slot(3));
    _sdbg_emit_flags();
}
