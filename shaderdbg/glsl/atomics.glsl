// The atomic memory functions for members of storage blocks that shaderdbg holds: the block is a
// plain global then (each fragment its own copy, at the value the scene gives), which the built-ins
// refuse. Each does what the built-in does for a fragment that is alone: it changes the member and
// returns the value it had.
#define SDBG_ATOMICS(T) \
    T _sdbg_atomicAdd(inout T m, T v) { T was = m; m += v; return was; } \
    T _sdbg_atomicMin(inout T m, T v) { T was = m; m = min(m, v); return was; } \
    T _sdbg_atomicMax(inout T m, T v) { T was = m; m = max(m, v); return was; } \
    T _sdbg_atomicAnd(inout T m, T v) { T was = m; m &= v; return was; } \
    T _sdbg_atomicOr(inout T m, T v) { T was = m; m |= v; return was; } \
    T _sdbg_atomicXor(inout T m, T v) { T was = m; m ^= v; return was; } \
    T _sdbg_atomicExchange(inout T m, T v) { T was = m; m = v; return was; } \
    T _sdbg_atomicCompSwap(inout T m, T compare, T v) { T was = m; if (m == compare) m = v; return was; }
SDBG_ATOMICS(int)
SDBG_ATOMICS(uint)
#undef SDBG_ATOMICS
