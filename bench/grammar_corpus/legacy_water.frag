#version 120
// Legacy water surface: scrolling normal maps, cube reflection, float[] constructor.

varying vec2 vTexCoord;
varying vec3 vEyeDir;

uniform sampler2D uNormalMap;
uniform samplerCube uSky;
uniform float uTime;

const float waveSpeeds[3] = float[3](0.03, -0.02, 0.05);

vec3 fetchNormal(vec2 uv)
{
    vec3 n = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        vec2 scroll = vec2(waveSpeeds[i] * uTime, waveSpeeds[2 - i] * uTime);
        n += texture2D(uNormalMap, uv * float(i + 1) + scroll).rgb * 2.0 - 1.0;
    }
    return normalize(n.xzy);
}

void main()
{
    vec3 n = fetchNormal(vTexCoord);
    vec3 e = normalize(vEyeDir);
    vec3 refl = reflect(e, n);
    float fresnel = pow(1.0 - clamp(dot(-e, n), 0.0, 1.0), 5.0);
    vec4 sky = textureCube(uSky, refl);
    vec3 deep = vec3(0.0, 0.12, 0.2);
    gl_FragColor = vec4(mix(deep, sky.rgb, 0.02 + 0.98 * fresnel), 1.0);
}
