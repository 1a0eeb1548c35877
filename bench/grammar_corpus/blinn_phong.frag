#version 330 core
// Multi-light Blinn-Phong shading with a struct-array uniform.

#define MAX_LIGHTS 4
#define PI 3.14159265

struct Light {
    vec3 position;
    vec3 color;
    float intensity;
    float radius;
};

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;

layout(location = 0) out vec4 fragColor;

uniform Light uLights[MAX_LIGHTS];
uniform int uLightCount;
uniform vec3 uCameraPos;
uniform sampler2D uAlbedo;
uniform float uShininess = 32.0;

float attenuate(float dist, float radius)
{
    float x = clamp(1.0 - pow(dist / radius, 4.0), 0.0, 1.0);
    return x * x / (dist * dist + 1.0);
}

vec3 shadeLight(Light light, vec3 N, vec3 V, vec3 albedo)
{
    vec3 toLight = light.position - vWorldPos;
    float dist = length(toLight), atten;
    vec3 L = toLight / dist;
    vec3 H = normalize(L + V);

    atten = attenuate(dist, light.radius);
    float NdotL = max(dot(N, L), 0.0);
    float spec = NdotL > 0.0 ? pow(max(dot(N, H), 0.0), uShininess) : 0.0;
    float norm = (uShininess + 8.0) / (8.0 * PI);

    vec3 diffuse = albedo * NdotL;
    vec3 specular = vec3(norm * spec);
    return (diffuse + specular) * light.color * light.intensity * atten;
}

void main()
{
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 albedo = texture(uAlbedo, vUv).rgb;
    vec3 color = vec3(0.03) * albedo;

    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= uLightCount)
            break;
        if (uLights[i].intensity <= 0.0)
            continue;
        color += shadeLight(uLights[i], N, V, albedo);
    }

    fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
