#version 450
// Integer hashing, bit manipulation and a switch over a material id.

layout(location = 0) flat in uint vId;
layout(location = 1) in vec2 vUv;
layout(location = 0) out vec4 oColor;

uniform uint uFrame;
uniform int uMode;

uint pcgHash(uint v)
{
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

float toUnit(uint h)
{
    return float(h & 0x00FFFFFFu) / float(0x01000000u);
}

vec3 idColor(uint id)
{
    uint h = pcgHash(id);
    uint r = h & 0xFFu, g = (h >> 8) & 0xFFu, b = (h >> 16) & 0xFFu;
    return vec3(r, g, b) / 255.0;
}

void main()
{
    uvec2 pix = uvec2(gl_FragCoord.xy);
    uint seed = pix.x | (pix.y << 16u);
    seed ^= ~uFrame;
    seed = pcgHash(seed) % 1024u;
    int bits = bitCount(vId) + findMSB(vId | 1u);

    vec3 color;
    switch (uMode) {
    case 0:
        color = idColor(vId);
        break;
    case 1:
        color = vec3(toUnit(pcgHash(seed)));
        break;
    case 2:
    case 3:
        color = vec3(float(bits) / 64.0, vUv);
        break;
    default:
        color = vec3(1.0, 0.0, 1.0);
        break;
    }
    oColor = vec4(color, 1.0);
}
