#version 330 core
// a student's bump mapping: own names, the normal map's sampler renamed, every step right
in vec2 texCoord;
in vec3 lightTS;
in vec3 eyeTS;
in vec4 passColor;

uniform sampler2D normalMap;
uniform vec3 specColor;
uniform float shininess;

out vec4 outColor;

void main() {
    vec3 c = texture(normalMap, texCoord).rgb;
    vec3 bumped = (c - 0.5) * 2.0;
    vec3 N = normalize(bumped);
    vec3 L = normalize(lightTS);
    vec3 E = normalize(eyeTS);
    vec3 H = normalize(L + E);
    float kd = max(dot(L, N), 0.0);
    float nh = max(dot(N, H), 0.0);
    float ks = kd > 0.0 ? pow(nh, shininess) : 0.0;
    vec3 col = kd * passColor.rgb + ks * specColor;
    outColor = vec4(col, passColor.a);
}
