#version 450
// Array constructors, const arrays and an arrays-of-arrays lookup.

layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 fragColor;

const float kWeights[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);
const vec3 kPalette[3] = vec3[3](vec3(1.0, 0.2, 0.2), vec3(0.2, 1.0, 0.2), vec3(0.2, 0.2, 1.0));
const int kBayer[4][4] = int[4][4](
    int[4](0, 8, 2, 10),
    int[4](12, 4, 14, 6),
    int[4](3, 11, 1, 9),
    int[4](15, 7, 13, 5)
);

uniform sampler2D uImage;

float weightSum()
{
    float sum = kWeights[0];
    for (int i = 1; i < kWeights.length(); ++i)
        sum += 2.0 * kWeights[i];
    return sum;
}

void main()
{
    float offsets[3] = float[3](1.0, 2.0, 3.0);
    vec2 texel = 1.0 / vec2(textureSize(uImage, 0));
    vec3 acc = texture(uImage, vUv).rgb * kWeights[0];
    for (int i = 1; i < 5; i++) {
        float o = offsets[min(i - 1, 2)] * texel.x;
        acc += texture(uImage, vUv + vec2(o, 0.0)).rgb * kWeights[i];
        acc += texture(uImage, vUv - vec2(o, 0.0)).rgb * kWeights[i];
    }
    ivec2 p = ivec2(gl_FragCoord.xy) & 3;
    float threshold = (float(kBayer[p.y][p.x]) + 0.5) / 16.0;
    int idx = int(floor(threshold * 3.0));
    fragColor = vec4(acc / weightSum() * kPalette[idx], 1.0);
}
