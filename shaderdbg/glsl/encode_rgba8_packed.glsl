// Encoding rgba8-packed: each component's 32-bit pattern in the 4 bytes (R lowest) of one
// RGBA8 UNORM texel, so values come back bit-exact without float attachments.
// 4 components per draw, one per target; _sdbg_group picks components 4g..4g+3.
layout(location = 1) out vec4 _sdbg_out0;
layout(location = 2) out vec4 _sdbg_out1;
layout(location = 3) out vec4 _sdbg_out2;
layout(location = 4) out vec4 _sdbg_out3;

uniform uint _sdbg_group;

// k/255 converts back to exactly k: the UNORM rounding is far wider than the float error.
vec4 _sdbg_bytes(uint b) { return vec4((uvec4(b) >> uvec4(0u, 8u, 16u, 24u)) & 0xFFu) / 255.0; }

void _sdbg_emit() {
    int first = 4 * int(_sdbg_group);
    _sdbg_out0 = _sdbg_bytes(_sdbg_c[first]);
    _sdbg_out1 = _sdbg_bytes(_sdbg_c[first + 1]);
    _sdbg_out2 = _sdbg_bytes(_sdbg_c[first + 2]);
    _sdbg_out3 = _sdbg_bytes(_sdbg_c[first + 3]);
}
