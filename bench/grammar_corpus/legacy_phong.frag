#version 120
// Legacy per-pixel Phong lighting: varying, texture2D, gl_FragColor.

varying vec3 vEyePos;
varying vec3 vEyeNormal;
varying vec2 vTexCoord;

uniform sampler2D uTexture;
uniform vec3 uLightPos;
uniform vec4 uSpecular;
uniform float uShininess;

void main()
{
    vec3 N = normalize(vEyeNormal);
    vec3 L = normalize(uLightPos - vEyePos);
    vec3 E = normalize(-vEyePos);
    vec3 R = reflect(-L, N);

    vec4 base = texture2D(uTexture, vTexCoord);
    float lambert = max(dot(N, L), 0.0);
    float spec = 0.0, rim;
    if (lambert > 0.0)
        spec = pow(max(dot(R, E), 0.0), uShininess);
    rim = 1.0 - max(dot(N, E), 0.0);

    gl_FragColor = vec4(base.rgb * (0.15 + lambert) + uSpecular.rgb * spec + vec3(rim * rim * 0.2), base.a);
}
