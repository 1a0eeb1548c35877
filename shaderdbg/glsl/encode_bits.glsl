// Encoding bits: each component's raw 32-bit pattern in RGBA32UI targets.
// Bit-exact for every type: NaN payloads, -0.0 and subnormals survive.
#ifdef SDBG_VERTEX
flat out uvec4 _sdbg_out0;   // a vertex stage's capture leaves by transform feedback
flat out uvec4 _sdbg_out1;
flat out uvec4 _sdbg_out2;
flat out uvec4 _sdbg_out3;
#else
layout(location = 1) out uvec4 _sdbg_out0;
layout(location = 2) out uvec4 _sdbg_out1;
layout(location = 3) out uvec4 _sdbg_out2;
layout(location = 4) out uvec4 _sdbg_out3;
#endif

void _sdbg_emit() {
    _sdbg_out0 = _sdbg_slot(0);
    _sdbg_out1 = _sdbg_slot(1);
    _sdbg_out2 = _sdbg_slot(2);
    _sdbg_out3 = _sdbg_slot(3);
}
