#version 330 core
// Tone mapping operators selected by a switch; out parameters and matrices.

in vec2 vUv;
layout(location = 0) out vec4 fragColor;

uniform sampler2D uHdr;
uniform int uOperator;
uniform float uExposure;

const mat3 ACES_IN = mat3(
    0.59719, 0.07600, 0.02840,
    0.35458, 0.90834, 0.13383,
    0.04823, 0.01566, 0.83777);
const mat3 ACES_OUT = mat3(
     1.60475, -0.10208, -0.00327,
    -0.53108,  1.10813, -0.07276,
    -0.07367, -0.00605,  1.07602);

vec3 rrtOdtFit(vec3 v)
{
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return a / b;
}

void luminanceStats(vec3 c, out float luma, out float maxChannel)
{
    luma = dot(c, vec3(0.2126, 0.7152, 0.0722));
    maxChannel = max(c.r, max(c.g, c.b));
}

vec3 tonemap(vec3 c)
{
    float luma, peak;
    luminanceStats(c, luma, peak);
    switch (uOperator) {
    case 0:
        return c / (1.0 + c);
    case 1:
        return c * (1.0 + luma / 16.0) / (1.0 + luma);
    case 2: {
        vec3 v = ACES_IN * c;
        v = rrtOdtFit(v);
        return clamp(ACES_OUT * v, 0.0, 1.0);
    }
    default:
        return peak > 1.0 ? c / peak : c;
    }
}

void main()
{
    vec3 hdr = texture(uHdr, vUv).rgb * uExposure;
    vec3 ldr = tonemap(hdr);
    mat2 rot = mat2(cos(0.1), sin(0.1), -sin(0.1), cos(0.1));
    vec2 vignette = rot * (vUv - 0.5);
    ldr *= 1.0 - dot(vignette, vignette);
    fragColor = vec4(pow(ldr, vec3(1.0 / 2.2)), 1.0);
}
